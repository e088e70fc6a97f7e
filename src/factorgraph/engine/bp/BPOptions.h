#pragma once

#include <functional>
#include <string>

// Settings of one belief-propagation run. The textual form of the same
// settings ("bp[schedule=seq,tol=1e-09,...]") is InferenceSettings; the
// registry (InferenceRegistry.h) converts between the two.
struct BPOptions {
    // A loopy schedule by name (LoopySchedule.h lists them): "seq" (libDAI
    // SEQFIX: factors in model order, each factor's messages applied at
    // once), "parallel" (flooding: all new messages from the old ones),
    // "residual" (residual BP: always the message that would change most).
    std::string schedule = "seq";
    double damping = 0.0;       // in [0, 1): new = (1 - damping) * computed + damping * old
    double tolerance = 1e-9;    // stop when no variable belief changes by more than this (L-inf)
    int maxIterations = 10000;  // sweeps
    int threads = 1;            // worker threads for the parallel schedule (results bit-identical)
    bool maxProduct = false;    // max-product instead of sum-product
    bool exactOnTrees = true;   // forests: one leaf->root->leaf pass, exact
    bool factorBeliefs = true;  // compute the factor beliefs (once, after the last sweep)
    // libDAI's stopping rule: every factor belief after every sweep, and its
    // change counted with the variable beliefs'. That is one more pass over
    // every table per sweep, so by default only the variable beliefs decide
    // (with factorBeliefs, the factor beliefs are computed once at the end).
    bool factorBeliefsEverySweep = false;
    // Copy the factor beliefs into the result (else read them with
    // BeliefPropagation::factorBelief(f): no copy of a large graph's tables).
    bool returnFactorBeliefs = true;
    // A factor's message to a variable of degree 1 with evidence is computed
    // only at the states the evidence allows (0 at the others) where the
    // sliced kernel runs: with one-hot evidence one entry instead of all.
    // That variable's belief multiplies the other entries by the evidence's
    // zeros, and no other message or belief reads them, so beliefs, log Z
    // and every other message stay the same (to rounding) — but
    // factorToVariable() into such a variable is no longer libDAI's message.
    // For callers that never read those messages (the trainers).
    bool messagesToLeavesAtEvidence = false;
    // Called on the calling thread after every sweep of the iterative
    // schedules with the sweeps done so far and the largest belief change
    // of the last one (progress display). Returning false stops a run that
    // would otherwise go on (InferenceResult::stopped); the results are then
    // those of the last sweep. The exact forest pass, one pass, does not
    // call it.
    std::function<bool(int iterations, double maxDiff)> onSweep;
};
