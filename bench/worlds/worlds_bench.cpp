// The random graphs of §4.6 (36 positions, 4 actions, 40 % self-edges,
// diameter 16): time per graph over consecutive seeds, with the move
// chain's acceptance rate and its moves per graph as counters.
//   fgbench_worlds --benchmark_filter=RandomGraph
// And, for comparison, the mazes of the same size.

#include "datasources/worlds/WorldGenerators.h"

#include <benchmark/benchmark.h>

#include <cstdint>

namespace {

void RandomGraph(benchmark::State& state) {
    RandomGraphSpec spec;
    spec.diameter = static_cast<int>(state.range(0));
    std::uint64_t seed = 1;
    double proposed = 0, accepted = 0, searchProposed = 0, searchAccepted = 0, graphs = 0;
    for (auto _ : state) {
        RandomGraphStats stats;
        benchmark::DoNotOptimize(randomNavigationGraph(spec, seed++, &stats));
        proposed += static_cast<double>(stats.proposedMoves);
        accepted += static_cast<double>(stats.acceptedMoves);
        searchProposed += static_cast<double>(stats.searchProposed);
        searchAccepted += static_cast<double>(stats.searchAccepted);
        ++graphs;
    }
    state.counters["accepted"] = accepted / proposed;
    state.counters["moves"] = proposed / graphs;
    state.counters["searchAccepted"] = searchAccepted / searchProposed;
    state.counters["searchMoves"] = searchProposed / graphs;
    state.counters["mixingAccepted"] = (accepted - searchAccepted) / (proposed - searchProposed);
}
BENCHMARK(RandomGraph)->Arg(16)->Arg(0)->Iterations(1000)->Unit(benchmark::kMillisecond);

void Maze6x6(benchmark::State& state) {
    std::uint64_t seed = 1;
    for (auto _ : state) benchmark::DoNotOptimize(mazeNavigationGraph(generateMaze(6, 6, 0.2, seed++)));
}
BENCHMARK(Maze6x6)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
