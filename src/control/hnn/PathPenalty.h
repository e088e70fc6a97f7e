#pragma once

#include "datasources/worlds/NavigationGraph.h"
#include "factorgraph/hnn/HnnNetwork.h"

#include <string>
#include <vector>

// The evaluation of §4.6.1: expected path lengths of the evaluation
// controller (eq. 4.15) against the shortest ones.

// The goal-distance groups of Figs. 4.8/4.9 (plus one for longer distances,
// which only mazes have).
struct DistanceGroup {
    int shortest, longest;
    const char* key;
};
const std::vector<DistanceGroup>& distanceGroups();
// The group of a distance >= 1.
int distanceGroupOf(int distance);

// The evaluation controller (§4.5.3): from every position towards every
// destination, action k with probability proportional to the square of A's
// k-th entry (uniform when the message is all zero).
// Result: [(destination * N + position) * K + k].
std::vector<double> evaluationPolicy(const HnnNetwork& network);

struct PathPenalties {
    int positions = 0;
    // penalty[from * N + to] = expected path length / shortest distance;
    // +infinity where the policy does not reach `to` with certainty; 0 on
    // the diagonal.
    std::vector<double> penalty;
    // Mean over all pairs from != to (+infinity if any is).
    double mean = 0;
    // Per distance group, the mean penalty of its pairs (NaN where the world
    // has no pair of that distance).
    std::vector<double> groupMean;
    // Every pair is reached.
    bool allReached = true;
};

// Solves xi_j = Gamma xi_j + u (eq. 4.15) for every destination j, with the
// world's known outcomes: the intended action is executed with probability
// 1 - noise, else a uniformly random one. Positions that do not reach j with
// certainty get +infinity, never a NaN: they are found first on the support
// of Gamma (transitions below 1e-12 count as impossible), and the linear
// system is solved on the others only; a solution below one step (precision
// lost in a nearly singular system) is +infinity too.
PathPenalties evaluatePathPenalties(const NavigationGraph& world, const std::vector<double>& policy, double noise,
                                    const std::vector<int>& shortestDistances);
