#pragma once

#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/DiscreteModel.h"
#include "factorgraph/engine/InferenceResult.h"
#include "factorgraph/engine/InferenceSettings.h"

#include <atomic>
#include <functional>
#include <string>

// How a caller follows and stops a run.
struct InferenceControl {
    // Iterative methods: called on the calling thread after every sweep with
    // the sweeps done and the largest belief change of the last one.
    // Returning false stops the run (InferenceResult::stopped).
    std::function<bool(int iterations, double maxDiff)> onSweep;
    // Another thread may set it. Iterative methods stop after the sweep
    // (stopped result); exact methods poll it between cliques and throw
    // FWError "exact inference cancelled".
    const std::atomic<bool>* stop = nullptr;
    // Copy the factor beliefs into the result (they cost a pass per factor
    // for exact methods and memory for large graphs).
    bool factorBeliefs = false;
};

// One inference algorithm on one compiled graph (libDAI's InfAlg is the
// model): created by the registry from its settings, it can run many times
// (with other evidence, or after CompiledGraph::setFactorTable).
class InferenceAlgorithm {
public:
    virtual ~InferenceAlgorithm() = default;

    // The registry name ("bp", "exact", ...) and the full settings it runs
    // with, every key present.
    virtual std::string name() const = 0;
    virtual InferenceSettings settings() const = 0;

    // Throws FWError for malformed evidence, evidence of probability zero,
    // and limits the method cannot meet.
    virtual InferenceResult run(const Evidence& evidence, const InferenceControl& control = {}) = 0;

    // Message-passing methods keep the final messages of the last run (for
    // display); the others return empty views.
    virtual bool hasMessages() const { return false; }
    virtual MessageView factorToVariable(int /*edge*/) const { return {}; }
    virtual MessageView variableToFactor(int /*edge*/) const { return {}; }
};
