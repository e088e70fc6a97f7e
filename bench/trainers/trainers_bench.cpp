// Training speed: one EM round over 10^4 data points on the
// pendulum model (e) — the factorisation of Fig. 3.9, F(A, A+1, H) G(H, S, M)
// with A, A+1: 36 states, M: 21, S: 11, H: 11 — and, for comparison, one
// counting round on the single-factor model (a) of Fig. 3.2.
//
// The data are synthetic but plausible: a damped pendulum under gravity
// driven by a motor whose command changes with probability 10% every 50 ms
// step (the exploration of §3.2.2, without its bias), integrated with a
// small step; A+1 is the angle 200 ms (4 steps) later.

#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWRoot.h"
#include "trainers/CountingTrainer.h"
#include "trainers/EMTrainer.h"
#include "trainers/GraphTrainer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

namespace {

constexpr int kDataPoints = 10000;
constexpr int kFutureSteps = 4;  // A+1 = the angle 200 ms later
constexpr double kPi = 3.14159265358979323846;

void recordPendulum(RecordedDataModel& model, int steps, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double angle = 0.0, speed = 0.0, motor = 0.0;  // degrees, degrees/s, [-1, 1]
    const double dt = 0.05, substeps = 25;
    for (int t = 0; t < steps; ++t) {
        if (unit(random) < 0.1) motor = std::round(unit(random) * 20.0) / 10.0 - 1.0;
        model.appendDataPoint({angle, speed, motor});
        for (int k = 0; k < substeps; ++k) {
            const double h = dt / substeps;
            const double acceleration = -400.0 * std::sin(angle * kPi / 180.0) - 1.5 * speed + 900.0 * motor;
            speed += h * acceleration;
            angle += h * speed;
        }
        angle = std::fmod(angle, 360.0);
        if (angle < 0) angle += 360.0;
        speed = std::clamp(speed, -400.0, 400.0);
    }
}

VariableNode* observe(FactorGraph& graph, DataModel& model, const QString& name, const QString& quantity, int states,
                      double minimum, double maximum, bool circular, int shift = 0) {
    DataVariable* dv = model.addVariable(name, quantity, states, minimum, maximum, circular, shift);
    VariableNode* node = graph.addVariable(name, states);
    node->setObserved(true);
    node->setEvidenceSource(dv);
    return node;
}

struct PendulumSetup {
    std::unique_ptr<FWRoot> root = std::make_unique<FWRoot>();
    RecordedDataModel* model = nullptr;
    FactorGraph* graph = nullptr;
    GraphTrainer* trainer = nullptr;
    VariableNode *a = nullptr, *a1 = nullptr, *s = nullptr, *m = nullptr;

    PendulumSetup(int angleStates, int speedStates, int motorStates) {
        model = new RecordedDataModel("pendulum trace", root.get());
        model->setQuantities({"angle", "speed", "motor"});
        recordPendulum(*model, kDataPoints + kFutureSteps, 1);
        graph = new FactorGraph("pendulum graph", root.get());
        a = observe(*graph, *model, "A", "angle", angleStates, 0, 360, true);
        a1 = observe(*graph, *model, "A+1", "angle", angleStates, 0, 360, true, kFutureSteps);
        s = observe(*graph, *model, "S", "speed", speedStates, -400, 400, false);
        m = observe(*graph, *model, "M", "motor", motorStates, -1.05, 1.05, false);
        trainer = new GraphTrainer("trainer", root.get());
        trainer->setGraph(graph);
        trainer->setDataModel(model);
    }
};

// Model (e): Fig. 3.9 with H: 11 states, EM on both factors in turn.
// Argument 1: the trainer's fast paths (grouped one-hot evidence, messages
// into leaves at their evidence); 0: every point on its own, as before them.
void BM_EmRound_ModelE(benchmark::State& state) {
    PendulumSetup setup(36, 11, 21);
    setup.trainer->setFastPaths(state.range(0) != 0);
    VariableNode* h = setup.graph->addVariable("H", 11);
    FactorNode* f1 = setup.graph->addFactor("F", {setup.a, setup.a1, h});
    FactorNode* f2 = setup.graph->addFactor("G", {h, setup.s, setup.m});
    f1->fillRandom(1);
    f2->fillRandom(2);
    for (FactorNode* f : {f1, f2}) (new EMTrainer("EM " + f->name(), setup.trainer))->setFactor(f);
    for (auto _ : state) {
        const GraphTrainer::RoundReport report = setup.trainer->trainRound();
        benchmark::DoNotOptimize(report.logLikelihood);
        state.counters["points"] = report.points;
        state.counters["LL"] = report.logLikelihood;
    }
    state.SetItemsProcessed(state.iterations() * kDataPoints);  // data points per second
}
BENCHMARK(BM_EmRound_ModelE)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Model (a): one factor over A, A+1 (12), S (9), M (13), counting.
void BM_CountingRound_ModelA(benchmark::State& state) {
    PendulumSetup setup(12, 9, 13);
    FactorNode* f = setup.graph->addFactor("JPD", {setup.a, setup.a1, setup.s, setup.m});
    (new CountingTrainer("count", setup.trainer))->setFactor(f);
    for (auto _ : state) benchmark::DoNotOptimize(setup.trainer->trainRound().logLikelihood);
    state.SetItemsProcessed(state.iterations() * kDataPoints);
}
BENCHMARK(BM_CountingRound_ModelA)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
