#include "factorgraph/engine/BeliefPropagation.h"

#include "factorgraph/engine/DiscreteModel.h"
#include "factorgraph/engine/bp/BPCore.h"
#include "factorgraph/engine/bp/BetheFreeEnergy.h"
#include "factorgraph/engine/bp/ForestPass.h"
#include "factorgraph/engine/bp/LoopySchedule.h"
#include "factorgraph/engine/bp/MapDecoder.h"
#include "framework/FWError.h"

#include <string>

static_assert(BeliefPropagation::kSmallStates == BPCore::kSmallStates, "one limit for the small-factor paths");

BeliefPropagation::BeliefPropagation(const CompiledGraph& graph, Options options)
    : graph_(graph),
      core_(std::make_unique<BPCore>(graph)),
      forest_(std::make_unique<ForestPass>(graph)),
      bethe_(std::make_unique<BetheFreeEnergy>()) {
    setOptions(options);
}

BeliefPropagation::~BeliefPropagation() = default;

void BeliefPropagation::setOptions(const Options& options) {
    if (!(options.damping >= 0.0 && options.damping < 1.0))
        throw FWError("BP damping must be in [0, 1), got " + std::to_string(options.damping));
    if (!(options.tolerance >= 0.0)) throw FWError("BP tolerance must be >= 0");
    if (options.maxIterations < 1) throw FWError("BP maxIterations must be >= 1");
    if (options.threads < 1) throw FWError("BP threads must be >= 1");
    const LoopyScheduleInfo* schedule = findLoopySchedule(options.schedule);
    if (!schedule) throw FWError("unknown BP schedule '" + options.schedule + "'");
    if (!schedule_ || findLoopySchedule(options_.schedule) != schedule) schedule_ = schedule->create();
    options_ = options;
}

void BeliefPropagation::setSmallFactorPaths(bool enabled) { core_->setSmallFactorPaths(enabled); }
bool BeliefPropagation::smallFactorPaths() const { return core_->smallFactorPaths(); }
MessageView BeliefPropagation::factorToVariable(int edge) const { return core_->factorToVariable(edge); }
MessageView BeliefPropagation::variableToFactor(int edge) const { return core_->variableToFactor(edge); }
MessageView BeliefPropagation::variableBelief(int v) const { return core_->variableBelief(v); }
MessageView BeliefPropagation::factorBelief(int f) const { return core_->factorBelief(f); }

InferenceResult BeliefPropagation::run(const Evidence& evidence) {
    BPCore& core = *core_;
    const bool forestPass = graph_.isForest() && options_.exactOnTrees;
    // The core computes factor beliefs in every beliefsAll() (every sweep of
    // a schedule) only where that is asked for or costs one call anyway
    // (the forest pass); otherwise once, after the last sweep.
    BPOptions coreOptions = options_;
    coreOptions.factorBeliefs = options_.factorBeliefs && (forestPass || options_.factorBeliefsEverySweep);
    core.setOptions(coreOptions);
    core.setEvidence(evidence);
    for (int f = 0; f < graph_.factorCount(); ++f)
        if (graph_.degree(f) == 0 && !(graph_.table(f)[0] > 0.0))
            throw FWError("factor " + std::to_string(f) + ": the table is all zero", modelFactorLocation(static_cast<std::size_t>(f)));
    graph_.refreshCpdCaches();
    core.prepare(forestPass ? 1 : schedule_->threads(options_), !forestPass && schedule_->needsParallelBuffers());
    core.resetMessages();
    Result result;
    if (forestPass) {
        forest_->run(core);
        result.exact = true;
        result.converged = true;
        result.iterations = 1;
        result.maxDiff = 0.0;
    } else {
        schedule_->run(core, result);
        if (options_.factorBeliefs && !coreOptions.factorBeliefs) core.factorBeliefsAll();
    }
    const int nv = graph_.variableCount();
    result.marginals.resize(static_cast<std::size_t>(nv));
    for (int v = 0; v < nv; ++v) {
        const MessageView b = core.variableBelief(v);
        result.marginals[static_cast<std::size_t>(v)].assign(b.begin(), b.end());
    }
    if (options_.factorBeliefs && options_.returnFactorBeliefs) {
        result.factorBeliefs.resize(static_cast<std::size_t>(graph_.factorCount()));
        for (int f = 0; f < graph_.factorCount(); ++f) {
            const MessageView b = core.factorBelief(f);
            result.factorBeliefs[static_cast<std::size_t>(f)].assign(b.begin(), b.end());
        }
    }
    if (options_.maxProduct) {
        const MapDecoder decoder(core, *forest_);
        decoder.decode(result);
        result.logZ = decoder.logScore(result.map);
    } else {
        result.logZ = result.exact ? forest_->logZ(core) : bethe_->logZ(core);
    }
    return result;
}
