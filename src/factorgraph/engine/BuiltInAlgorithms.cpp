#include "factorgraph/engine/BuiltInAlgorithms.h"

#include "factorgraph/engine/BeliefPropagation.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "factorgraph/engine/JunctionTree.h"

namespace {

class BeliefPropagationAlgorithm : public InferenceAlgorithm {
public:
    BeliefPropagationAlgorithm(const CompiledGraph& graph, const InferenceSettings& settings)
        : settings_(settings), options_(InferenceRegistry::bpOptions(settings)), bp_(graph, options_) {}

    std::string name() const override { return settings_.method(); }
    InferenceSettings settings() const override { return settings_; }

    InferenceResult run(const Evidence& evidence, const InferenceControl& control) override {
        BPOptions o = options_;
        // Factor beliefs cost a pass over every table (and their store):
        // only when the caller reads them (the CLI does not).
        o.factorBeliefs = control.factorBeliefs;
        o.returnFactorBeliefs = control.factorBeliefs;
        if (control.onSweep || control.stop)
            o.onSweep = [onSweep = control.onSweep, stop = control.stop](int iterations, double maxDiff) {
                const bool goOn = !onSweep || onSweep(iterations, maxDiff);
                return goOn && !(stop && stop->load(std::memory_order_relaxed));
            };
        bp_.setOptions(o);
        return bp_.run(evidence);
    }

    bool hasMessages() const override { return true; }
    MessageView factorToVariable(int edge) const override { return bp_.factorToVariable(edge); }
    MessageView variableToFactor(int edge) const override { return bp_.variableToFactor(edge); }

private:
    InferenceSettings settings_;
    BPOptions options_;
    BeliefPropagation bp_;
};

// The plain model of a compiled graph; its tables are refreshed before
// every run, since the graph's may have been replaced in place.
DiscreteModel modelOf(const CompiledGraph& graph) {
    DiscreteModel model;
    for (int v = 0; v < graph.variableCount(); ++v) model.variables.push_back({graph.label(v), graph.states(v)});
    for (int f = 0; f < graph.factorCount(); ++f) {
        DiscreteFactor factor;
        factor.variables.assign(graph.factorVariables(f), graph.factorVariables(f) + graph.degree(f));
        factor.table.assign(graph.table(f), graph.table(f) + graph.tableSize(f));
        factor.cpd = graph.isCpd(f);
        model.factors.push_back(std::move(factor));
    }
    return model;
}

class JunctionTreeAlgorithm : public InferenceAlgorithm {
public:
    JunctionTreeAlgorithm(const CompiledGraph& graph, const InferenceSettings& settings)
        : graph_(graph),
          settings_(settings),
          maxProduct_(settings.method() == "exact-map"),
          model_(modelOf(graph)),
          tree_(model_, InferenceRegistry::maxExactEntries(settings)) {}

    std::string name() const override { return settings_.method(); }
    InferenceSettings settings() const override { return settings_; }

    InferenceResult run(const Evidence& evidence, const InferenceControl& control) override {
        for (int f = 0; f < graph_.factorCount(); ++f)
            model_.factors[static_cast<std::size_t>(f)].table.assign(graph_.table(f),
                                                                      graph_.table(f) + graph_.tableSize(f));
        ExactResult exact = tree_.run(evidence, maxProduct_ ? JunctionTree::Mode::MaxProduct
                                                            : JunctionTree::Mode::SumProduct,
                                      control.factorBeliefs && !maxProduct_, control.stop);
        InferenceResult result;
        result.marginals = std::move(maxProduct_ ? exact.maxMarginals : exact.marginals);
        result.factorBeliefs = std::move(exact.factorBeliefs);
        result.logZ = exact.logZ;
        result.map = std::move(exact.map);
        result.converged = true;
        result.exact = true;
        result.iterations = 1;
        return result;
    }

private:
    const CompiledGraph& graph_;
    InferenceSettings settings_;
    bool maxProduct_;
    DiscreteModel model_;
    JunctionTree tree_;
};

}  // namespace

namespace BuiltInAlgorithms {

std::unique_ptr<InferenceAlgorithm> createBeliefPropagation(const CompiledGraph& graph,
                                                            const InferenceSettings& settings) {
    return std::make_unique<BeliefPropagationAlgorithm>(graph, settings);
}

std::unique_ptr<InferenceAlgorithm> createExact(const CompiledGraph& graph, const InferenceSettings& settings) {
    return std::make_unique<JunctionTreeAlgorithm>(graph, settings);
}

}  // namespace BuiltInAlgorithms
