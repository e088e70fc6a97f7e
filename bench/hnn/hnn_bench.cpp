// The HNN of §4.6 on one core: a whole world (70,000 training steps with
// the 35 evaluations of eq. 4.15), one evaluation alone, and training steps
// alone, on the random graph of seed 1.
//   fgbench_hnn                      (all)
//   fgbench_hnn --benchmark_filter=World
#include "control/hnn/HnnExplorer.h"
#include "control/hnn/HnnWorldRun.h"
#include "control/hnn/PathPenalty.h"
#include "datasources/worlds/PortableRandom.h"
#include "datasources/worlds/WorldGenerators.h"

#include <benchmark/benchmark.h>

namespace {

const NavigationGraph& world() {
    static const NavigationGraph g = randomNavigationGraph(RandomGraphSpec{}, 1);
    return g;
}

// 70,000 steps and an evaluation every 2000 (what one world of hnn-random costs).
void World(benchmark::State& state) {
    HnnRunSettings settings;
    for (auto _ : state) benchmark::DoNotOptimize(runHnnWorld(world(), settings, 7).final.mean);
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(settings.trainingSteps),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}

// A trained network's policy for all 36 x 36 pairs and eq. 4.15's 36 solves.
void Evaluation(benchmark::State& state) {
    HnnRunSettings settings;
    settings.evaluationInterval = 0;
    HnnNetwork network(HnnShape{world().positions, settings.levels, world().actions});
    runHnnTraining(network, world(), settings, 7);
    const std::vector<int> distances = world().allDistances();
    for (auto _ : state) {
        const std::vector<double> policy = evaluationPolicy(network);
        benchmark::DoNotOptimize(evaluatePathPenalties(world(), policy, 0.0, distances).mean);
    }
}

// Exploration and learning only (no evaluation), per step.
void TrainingSteps(benchmark::State& state) {
    HnnRunSettings settings;
    HnnNetwork network(HnnShape{world().positions, settings.levels, world().actions});
    HnnLearner learner(network, settings.learning);
    PortableRandom random(7);
    HnnExplorer explorer(world(), settings.exploration, 0);
    for (auto _ : state) {
        const int from = explorer.position();
        const int action = explorer.chooseAction(network, random);
        const int to = world().nextOf(from, action);
        learner.learn(network, from, action, to, random);
        explorer.moved(to, random);
    }
}

}  // namespace

BENCHMARK(World)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(Evaluation)->Unit(benchmark::kMillisecond);
BENCHMARK(TrainingSteps)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
