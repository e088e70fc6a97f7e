// The Katana arm of §3.7 on one core: one controller decision (five BP
// passes on the Fig. 3.20 graph, 10 observed states, H1 20, H2 15), one EM
// round over 20,000 recorded points, recording the points, and one KDL
// solve for comparison.
//   fgbench_katana
//   fgbench_katana --benchmark_filter=Decision
#include "control/katana/KatanaController.h"
#include "control/katana/KatanaGraphBuilder.h"
#include "control/katana/KdlBaseline.h"
#include "datasources/katana/SimulatedKatana.h"
#include "framework/FWRoot.h"
#include "trainers/GraphTrainer.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

namespace {

// The katana-ik example's setup, recorded and trained for 40 rounds (a
// trained graph: its tables are no longer the random start).
struct Setup {
    FWRoot root;
    SimulatedKatana* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    KatanaGraphParts parts = buildKatanaGraph(root, *arm, {10, 20, 15, 11});
    KatanaController* controller = new KatanaController(QStringLiteral("controller"), &root);
    Setup() {
        arm->recordReachingMovements(20000, 1);
        parts.trainer->train(40);
        controller->setGraph(parts.graph);
        controller->setArm(arm);
    }
};

Setup& setup() {
    static Setup s;
    return s;
}

std::vector<katana::Point> targets(int n) {
    std::mt19937_64 random(3);
    std::vector<katana::Point> points;
    for (int k = 0; k < n; ++k) points.push_back(katana::tipPosition(setup().arm->randomSafePose(random)));
    return points;
}

void Decision(benchmark::State& state) {
    const std::vector<katana::Point> goals = targets(64);
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(setup().controller->decide(goals[k], katana::homePose()));
        k = (k + 1) % goals.size();
    }
}

void EmRound(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(setup().parts.trainer->trainRound().logLikelihood);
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

BENCHMARK(Decision)->Unit(benchmark::kMicrosecond);
BENCHMARK(EmRound)->Unit(benchmark::kMillisecond);
BENCHMARK(RecordReachingMovements)->Unit(benchmark::kMillisecond);
BENCHMARK(KdlSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
