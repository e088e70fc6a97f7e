#pragma once

#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/DiscreteModel.h"
#include "factorgraph/engine/InferenceResult.h"
#include "factorgraph/engine/bp/BPOptions.h"

#include <memory>

class BPCore;
class BetheFreeEnergy;
class ForestPass;
class LoopySchedule;

// Belief propagation on a CompiledGraph (eqs. A.7 / A.8), sum-product or
// max-product: the exact two-pass schedule on forests (ForestPass), a
// loopy schedule by name otherwise (LoopySchedule), log Z from the forest
// pass or the Bethe free energy, the MAP assignment from MapDecoder. The
// parts live in bp/; this class puts them together. The graph is held by
// reference: a trainer may call graph.setFactorTable() between runs.
class BeliefPropagation {
public:
    using Options = BPOptions;
    using Result = InferenceResult;

    explicit BeliefPropagation(const CompiledGraph& graph, Options options = {});
    ~BeliefPropagation();
    BeliefPropagation(const BeliefPropagation&) = delete;
    BeliefPropagation& operator=(const BeliefPropagation&) = delete;

    const Options& options() const { return options_; }
    // Throws FWError for bad values and unknown schedules.
    void setOptions(const Options& options);

    // Resets all messages to uniform and runs. evidence: empty, or one entry
    // per variable (empty = unobserved, else a likelihood per state). Throws
    // FWError "factor N is all zero" for an all-zero table and "evidence has
    // probability zero ..." when a message or belief becomes all zero.
    Result run(const Evidence& evidence = {});

    // The current messages (after run(): the final ones), for display.
    MessageView factorToVariable(int edge) const;
    MessageView variableToFactor(int edge) const;
    int edgeOf(int factor, int axis) const { return graph_.edge(factor, axis); }
    // The small-factor paths (see BPCore): on by default; off makes every
    // factor use the generic kernels (tests, benchmarks).
    static constexpr int kSmallStates = 8;
    void setSmallFactorPaths(bool enabled);
    bool smallFactorPaths() const;
    // Beliefs of the last run (factor beliefs only with BPOptions::factorBeliefs).
    MessageView variableBelief(int v) const;
    MessageView factorBelief(int f) const;

private:
    const CompiledGraph& graph_;
    Options options_;
    std::unique_ptr<BPCore> core_;
    std::unique_ptr<ForestPass> forest_;
    std::unique_ptr<BetheFreeEnergy> bethe_;
    std::unique_ptr<LoopySchedule> schedule_;
};
