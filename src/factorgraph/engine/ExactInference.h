#pragma once

#include "factorgraph/engine/DiscreteModel.h"

#include <vector>

struct ExactResult {
    std::vector<std::vector<double>> marginals;      // normalised
    std::vector<std::vector<double>> factorBeliefs;  // normalised, table memory order
    std::vector<std::vector<double>> maxMarginals;   // max over the rest, normalised
    double logZ = 0.0;                                // log sum_X prod f prod e (eq. A.10 with evidence)
    std::vector<int> map;                             // first maximiser in enumeration order
    double mapLogScore = 0.0;
};

// Inference by enumerating every joint state (variable 0 fastest): the
// reference the tests compare BP with. Refuses (FWError) models with more
// than maxJointStates joint states, and evidence of probability zero.
class ExactInference {
public:
    static constexpr double kDefaultMaxJointStates = 2e7;

    static ExactResult run(const DiscreteModel& model, const Evidence& evidence = {},
                           double maxJointStates = kDefaultMaxJointStates);

    // Throws FWError unless evidence is empty or has one entry per
    // variable, each empty or with one value per state.
    static void checkEvidence(const DiscreteModel& model, const Evidence& evidence);

    // log prod_a f_a(x_a) + log prod_i e_i(x_i) (-inf if any term is 0).
    static double logScore(const DiscreteModel& model, const Evidence& evidence, const std::vector<int>& x);
};
