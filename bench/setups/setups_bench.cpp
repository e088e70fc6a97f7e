// A large setup through its whole life: open (XML + .data), infer, close.
// Closing used to take time quadratic in the number of objects (every
// destructor scanned every link); the figures are in docs/performance.md.
//
//   build/bench/setups/fgbench_setups --benchmark_filter='setup/'
#include "factorgraph/FactorGraph.h"
#include "factorgraph/engine/BeliefPropagation.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

namespace {

// A chain of binary variables with `factors` pairwise factors and random
// tables, saved to memory as a setup.
struct SavedChain {
    QByteArray xml, data;
};

const SavedChain& savedChain(int factors) {
    static std::map<int, SavedChain> cache;
    auto it = cache.find(factors);
    if (it != cache.end()) return it->second;
    DiscreteModel model;
    for (int v = 0; v <= factors; ++v) model.variables.push_back({std::to_string(v), 2});
    std::mt19937 random(7);
    std::uniform_real_distribution<double> entry(0.1, 1.0);
    for (int f = 0; f < factors; ++f)
        model.factors.push_back({{f, f + 1}, {entry(random), entry(random), entry(random), entry(random)}, false});
    FWRoot root;
    auto* graph = new FactorGraph(QStringLiteral("chain"), &root);
    graph->appendModel(model);
    SavedChain& saved = cache[factors];
    saved.xml = FWSetupFile::toXml(root);
    saved.data = FWSetupFile::toData(root);
    return saved;
}

std::unique_ptr<FWRoot> open(const SavedChain& saved) {
    std::unique_ptr<FWRoot> root = FWSetupFile::fromXml(saved.xml, QStringLiteral("chain.xml"));
    FWSetupFile::dataFromBytes(*root, saved.data, QStringLiteral("chain.data"));
    return root;
}

void infer(FWRoot& root) {
    auto* graph = dynamic_cast<FactorGraph*>(root.children().front());
    const CompiledGraph compiled(graph->toDiscreteModel());
    BPOptions options;
    BeliefPropagation bp(compiled, options);
    benchmark::DoNotOptimize(bp.run(Evidence()));
}

void setupOpen(benchmark::State& state) {
    const SavedChain& saved = savedChain(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        std::unique_ptr<FWRoot> root = open(saved);
        state.PauseTiming();
        root.reset();
        state.ResumeTiming();
    }
}

void setupInfer(benchmark::State& state) {
    std::unique_ptr<FWRoot> root = open(savedChain(static_cast<int>(state.range(0))));
    for (auto _ : state) infer(*root);
}

void setupClose(benchmark::State& state) {
    const SavedChain& saved = savedChain(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        state.PauseTiming();
        std::unique_ptr<FWRoot> root = open(saved);
        state.ResumeTiming();
        root.reset();
    }
}

// Open, infer and close in one go: what a user waits for.
void setupWholeLife(benchmark::State& state) {
    const SavedChain& saved = savedChain(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        std::unique_ptr<FWRoot> root = open(saved);
        infer(*root);
        root.reset();
    }
}

}  // namespace

BENCHMARK(setupOpen)->Name("setup/open")->Arg(16000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(setupInfer)->Name("setup/infer")->Arg(16000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(setupClose)->Name("setup/close")->Arg(16000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(setupWholeLife)->Name("setup/open+infer+close")->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
