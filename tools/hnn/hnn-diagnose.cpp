// fgc-hnn-diagnose: trains one HNN on one random graph of §4.6 (as one
// world of hnn-random) and prints what the network learned, level by level:
// how many output states of each map ever win (eq. 4.9) and how many are
// the strongest for some input, how the evaluation policy spreads its mass
// (shortest-path actions, self-edges), and how good F(0)'s subgoal
// proposals are. The figures of docs/results-hnn.md, "Where it goes wrong".
//
//   fgc-hnn-diagnose [GRAPH_SEED [RUN_SEED [STEPS]]]     (defaults 1003 7 70000)
#include "control/hnn/HnnExplorer.h"
#include "control/hnn/HnnWorldRun.h"
#include "control/hnn/PathPenalty.h"
#include "datasources/worlds/PortableRandom.h"
#include "datasources/worlds/WorldGenerators.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace {
std::size_t sz(int n) { return static_cast<std::size_t>(n); }

int argmax(const double* x, int n) { return static_cast<int>(std::max_element(x, x + n) - x); }

void describeMap(const char* name, int h, const HnnMap& m, const std::vector<long>& wins) {
    std::set<int> strongest;
    double top = 0;
    for (int j = 0; j < m.inputs; ++j) {
        const int b = argmax(m.column(j), m.outputs);
        strongest.insert(b);
        top += m.column(j)[b];
    }
    const long winners = std::count_if(wins.begin(), wins.end(), [](long w) { return w > 0; });
    std::printf("%s(%d): %ld of %d outputs ever won; %zu are the strongest for some input; mean largest weight %.3f\n",
                name, h, winners, m.outputs, strongest.size(), top / m.inputs);
}
}  // namespace

int main(int argc, char** argv) {
    const std::uint64_t graphSeed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1003;
    const std::uint64_t runSeed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 7;
    const long steps = argc > 3 ? std::atol(argv[3]) : 70000;
    const NavigationGraph world = randomNavigationGraph(RandomGraphSpec{}, graphSeed);
    HnnRunSettings settings;
    HnnNetwork network(HnnShape{world.positions, settings.levels, world.actions});
    HnnLearner learner(network, settings.learning);
    PortableRandom random(runSeed);
    HnnExplorer explorer(world, settings.exploration, 0);
    std::vector<std::vector<long>> positionWins;
    for (int h = -1; h + 1 < network.levelCount(); ++h) positionWins.emplace_back(sz(network.positionMap(h).outputs), 0);
    long goalSteps = 0;
    for (long step = 0; step < steps; ++step) {
        const int from = explorer.position();
        const int action = explorer.chooseAction(network, random);
        goalSteps += explorer.goal() >= 0 ? 1 : 0;
        const int to = world.nextOf(from, action);
        learner.learn(network, from, action, to, random);
        explorer.moved(to, random);
        for (int h = -1; h + 1 < network.levelCount(); ++h)
            ++positionWins[sz(h + 1)][sz(learner.positionRule(h).lastOutputWinner())];
    }
    std::printf("world seed %llu, run seed %llu, %ld steps; %.0f %% of them towards a goal\n",
                static_cast<unsigned long long>(graphSeed), static_cast<unsigned long long>(runSeed), steps,
                100.0 * static_cast<double>(goalSteps) / static_cast<double>(steps));
    for (int h = -1; h + 1 < network.levelCount(); ++h) describeMap("V", h, network.positionMap(h), positionWins[sz(h + 1)]);

    const int n = world.positions, k = world.actions;
    const std::vector<int> distance = world.allDistances();
    const std::vector<double> policy = evaluationPolicy(network);
    double nearMass = 0, farMass = 0, selfMass = 0;
    long near = 0, far = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int d = distance[sz(i * n + j)];
            if (d < 1) continue;
            double good = 0, self = 0;
            for (int a = 0; a < k; ++a) {
                const double p = policy[sz((j * n + i) * k + a)];
                const int next = world.nextOf(i, a);
                if (distance[sz(next * n + j)] == d - 1) good += p;
                if (next == i) self += p;
            }
            if (d == 1) {
                nearMass += good;
                ++near;
            } else {
                farMass += good;
                selfMass += self;
                ++far;
            }
        }
    std::printf("evaluation policy: %.3f of its mass on shortest-path actions at distance 1, %.3f farther; "
                "%.3f on self-edges (farther; the world has %.3f self-edges)\n",
                nearMass / static_cast<double>(near), farMass / static_cast<double>(far),
                selfMass / static_cast<double>(far),
                static_cast<double>(world.selfEdgeCount()) / static_cast<double>(n * k));

    // F(0)'s proposals, read through W(-1): which position each D(0) state stands for.
    const HnnMap& w = network.destinationMap(-1);
    std::vector<int> positionOf(sz(w.outputs), 0);
    std::vector<double> best(sz(w.outputs), -1);
    for (int x = 0; x < n; ++x)
        for (int s = 0; s < w.outputs; ++s)
            if (w.column(x)[s] > best[sz(s)]) {
                best[sz(s)] = w.column(x)[s];
                positionOf[sz(s)] = x;
            }
    double closer = 0, same = 0, farther = 0, stay = 0;
    long pairs = 0;
    HnnNetwork::Messages m;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int d = distance[sz(i * n + j)];
            if (d < 2) continue;
            network.propagate(i, j, m);
            double sum = 0;
            for (const double x : m.g[0]) sum += x;
            if (!(sum > 0)) continue;
            ++pairs;
            for (int s = 0; s < w.outputs; ++s) {
                const double share = m.g[0][sz(s)] / sum;
                const int x = positionOf[sz(s)];
                const int dx = distance[sz(x * n + j)];
                if (x == i) stay += share;
                else if (dx < d) closer += share;
                else if (dx == d) same += share;
                else farther += share;
            }
        }
    std::printf("F(0)'s proposals (distance >= 2): %.3f closer to the destination, %.3f as far, %.3f farther, "
                "%.3f the current position\n",
                closer / static_cast<double>(pairs), same / static_cast<double>(pairs),
                farther / static_cast<double>(pairs), stay / static_cast<double>(pairs));
    const PathPenalties penalties = evaluatePathPenalties(world, policy, 0.0, distance);
    std::printf("mean path penalty %.4g\n", penalties.mean);
    return 0;
}
