#pragma once

#include <vector>

// What any inference algorithm returns (InferenceAlgorithm.h); the fields
// an algorithm does not compute stay empty / zero.
struct InferenceResult {
    // Per variable, normalised. MAP methods: normalised max-marginals.
    std::vector<std::vector<double>> marginals;
    // Per factor p(X_a), normalised, same memory order as the table (empty
    // unless asked for).
    std::vector<std::vector<double>> factorBeliefs;
    // Sum-product: log Z(evidence) = log sum_X prod_a f_a(X_a) prod_i e_i(X_i)
    // (exact methods and BP on forests: exact; loopy BP: the Bethe
    // approximation, libDAI's definition). MAP methods: the log score of the
    // decoded assignment, log prod_a f_a(x*) prod_i e_i(x*).
    double logZ = 0.0;
    bool converged = false;
    bool exact = false;  // exact by construction (junction tree, BP's forest pass)
    int iterations = 0;  // sweeps; 1 for one-pass methods
    double maxDiff = 0.0;
    bool stopped = false;  // asked to stop (progress callback) before convergence
    // MAP methods only: the decoded assignment, one state per variable.
    std::vector<int> map;
};
