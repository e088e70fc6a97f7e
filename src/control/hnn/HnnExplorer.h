#pragma once

#include "datasources/worlds/NavigationGraph.h"
#include "factorgraph/hnn/HnnNetwork.h"

#include <vector>

class PortableRandom;

// The exploration controller of §4.5.2: a few random actions, then a goal
// among the positions visited so far (favouring those visited less), actions
// drawn in proportion to A's message until the goal is reached or a step
// limit passes; then again. Its stream of (position, action, next position)
// trains the network online.
class HnnExplorer {
public:
    struct Settings {
        int randomActions = 3;      // before each new goal
        int stepsPerGoal = 72;      // give up on a goal after this many actions
    };

    HnnExplorer(const NavigationGraph& world, Settings settings, int start);

    int position() const { return position_; }
    // The goal being pursued, or -1 during the random actions.
    int goal() const { return goal_; }

    // The action to take now (drawn with `random`).
    int chooseAction(const HnnNetwork& network, PortableRandom& random);
    // The world moved the agent (after noise) to `next`.
    void moved(int next, PortableRandom& random);

private:
    void pickGoal(PortableRandom& random);

    const NavigationGraph& world_;
    Settings settings_;
    int position_;
    int goal_ = -1;
    int randomLeft_;
    int goalSteps_ = 0;
    std::vector<long> visits_;
    std::vector<double> weights_;
    HnnNetwork::Messages messages_;
};
