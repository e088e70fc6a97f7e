// The Katana arm of §3.7 on one core: one controller decision (five BP
// passes on the Fig. 3.20 graph, 10 observed states; H1/H2 20/15 as in the
// text and 100/60 as in the katana-ik example), one EM round over 20,000
// recorded points, recording the points, and one KDL solve for comparison.
//   fgbench_katana
//   fgbench_katana --benchmark_filter=Decision
#include "control/katana/KatanaController.h"
#include "control/katana/KatanaGraphBuilder.h"
#include "control/katana/KdlBaseline.h"
#include "datasources/katana/SimulatedKatana.h"
#include "framework/FWRoot.h"
#include "trainers/GraphTrainer.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

namespace {

// A katana-ik setup with the given hidden sizes, recorded and trained for
// 40 rounds (a trained graph: its tables are no longer the random start),
// its controller as in the example (linear target code, decay 0.5).
struct Setup {
    FWRoot root;
    SimulatedKatana* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    KatanaGraphParts parts;
    KatanaController* controller = new KatanaController(QStringLiteral("controller"), &root);
    Setup(int hidden1, int hidden2) {
        parts = buildKatanaGraph(root, *arm, {10, hidden1, hidden2, 11});
        arm->recordReachingMovements(20000, 1);
        parts.trainer->train(40);
        controller->setGraph(parts.graph);
        controller->setArm(arm);
        controller->setTargetEncoding(KatanaController::TargetEncoding::Linear);
        controller->setAngleDecay(0.5);
    }
};

// The benchmark's arguments are H1 and H2.
Setup& setup(const benchmark::State& state) {
    static std::map<std::pair<int, int>, std::unique_ptr<Setup>> setups;
    const std::pair<int, int> key{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
    std::unique_ptr<Setup>& s = setups[key];
    if (!s) s = std::make_unique<Setup>(key.first, key.second);
    return *s;
}


std::vector<katana::Point> targets(int n) {
    std::mt19937_64 random(3);
    std::vector<katana::Point> points;
    const SimulatedKatana arm;  // the targets depend on the filter's limits only
    for (int k = 0; k < n; ++k) points.push_back(katana::tipPosition(arm.randomSafePose(random)));
    return points;
}

void Decision(benchmark::State& state) {
    const std::vector<katana::Point> goals = targets(64);
    Setup& s = setup(state);
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(s.controller->decide(goals[k], katana::homePose()));
        k = (k + 1) % goals.size();
    }
}

void EmRound(benchmark::State& state) {
    Setup& s = setup(state);
    for (auto _ : state) benchmark::DoNotOptimize(s.parts.trainer->trainRound().logLikelihood);
    state.counters["points/s"] = benchmark::Counter(20000.0, benchmark::Counter::kIsIterationInvariantRate);
}

void RecordReachingMovements(benchmark::State& state) {
    for (auto _ : state) {
        SimulatedKatana arm;
        benchmark::DoNotOptimize(arm.recordReachingMovements(20000, 1));
    }
}

void KdlSolve(benchmark::State& state) {
    const std::vector<katana::Point> goals = targets(64);
    KdlBaseline kdl;
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(kdl.decide(goals[k], katana::homePose()));
        k = (k + 1) % goals.size();
    }
}

}  // namespace

BENCHMARK(Decision)->Args({20, 15})->Args({100, 60})->Unit(benchmark::kMicrosecond);
BENCHMARK(EmRound)->Args({20, 15})->Args({100, 60})->Unit(benchmark::kMillisecond);
BENCHMARK(RecordReachingMovements)->Unit(benchmark::kMillisecond);
BENCHMARK(KdlSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
