// Exact inference (JunctionTree) on the nine UAI 2014 instances of
// tests/data/uai, with their evidence: building the tree, and one
// sum-product and one max-product run. Compare with libDAI's JTREE times in
// tests/data/uai/README.md (docs/performance.md has the figures).
#include "factorgraph/engine/JunctionTree.h"
#include "factorgraph/io/UaiFormat.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

struct Instance {
    DiscreteModel model;
    Evidence evidence;
};

Instance load(const std::string& name) {
    const std::string path = std::string(FGC_UAI_DIR) + "/" + name + ".uai";
    Instance in;
    in.model = readUaiFile(path);
    in.evidence = evidenceFromStates(readUaiEvidFile(path + ".evid", in.model), in.model);
    return in;
}

void buildTree(benchmark::State& state, const std::string& name) {
    const Instance in = load(name);
    for (auto _ : state) {
        JunctionTree tree(in.model);
        benchmark::DoNotOptimize(tree.tableEntries());
    }
    const JunctionTree tree(in.model);
    state.counters["width"] = tree.width();
    state.counters["entries"] = tree.tableEntries();
}

void solve(benchmark::State& state, const std::string& name, JunctionTree::Mode mode) {
    const Instance in = load(name);
    const JunctionTree tree(in.model);
    for (auto _ : state) {
        ExactResult r = tree.run(in.evidence, mode, false);
        benchmark::DoNotOptimize(r.logZ);
    }
}

const int registered = [] {
    for (const char* name : {"Alchemy_11", "CSP_12", "DBN_11", "Grids_11", "Grids_12", "Pedigree_11", "Promedus_15",
                             "Promedus_24", "Segmentation_11"}) {
        const std::string n = name;
        benchmark::RegisterBenchmark(("exact/" + n + "/build").c_str(), buildTree, n)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("exact/" + n + "/sum").c_str(), solve, n, JunctionTree::Mode::SumProduct)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("exact/" + n + "/max").c_str(), solve, n, JunctionTree::Mode::MaxProduct)
            ->Unit(benchmark::kMillisecond);
    }
    return 0;
}();

}  // namespace

BENCHMARK_MAIN();
