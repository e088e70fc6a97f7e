// The random graphs of §4.6 (randomNavigationGraph) and the portable random
// numbers they are drawn with.
#include "datasources/worlds/WorldGenerators.h"
#include "framework/FWError.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace {

constexpr int kSeeds = 300;

// Edges i -> j counted per ordered pair of distinct positions.
std::vector<int> edgeCounts(const NavigationGraph& g) {
    std::vector<int> count(static_cast<std::size_t>(g.positions * g.positions), 0);
    for (int i = 0; i < g.positions; ++i)
        for (int k = 0; k < g.actions; ++k) {
            const int j = g.nextOf(i, k);
            if (j != i) ++count[static_cast<std::size_t>(i * g.positions + j)];
        }
    return count;
}

// FNV-1a over the table: a fingerprint that must not change between
// machines, compilers or standard libraries.
std::uint64_t fingerprint(const NavigationGraph& g) {
    std::uint64_t h = 1469598103934665603ull;
    for (const int x : g.next) {
        h ^= static_cast<std::uint64_t>(x);
        h *= 1099511628211ull;
    }
    return h;
}

std::string parameterOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const FWError& e) {
        return e.where().parameter;
    }
    return "(no error)";
}

TEST(PortableRandom, DrawsAreInRangeAndTheSameEverywhere) {
    RandomEngine random(42);
    std::vector<std::uint64_t> first;
    for (int i = 0; i < 5; ++i) first.push_back(randomBelow(random, 1000));
    // The raw mt19937_64 output is fixed by the standard; so is this.
    EXPECT_EQ(first, (std::vector<std::uint64_t>{406, 824, 450, 662, 381}));
    int counts[7] = {};
    for (int i = 0; i < 70000; ++i) {
        const std::uint64_t x = randomBelow(random, 7);
        ASSERT_LT(x, 7u);
        ++counts[x];
    }
    for (const int c : counts) EXPECT_NEAR(c, 10000, 500);
    for (int i = 0; i < 10000; ++i) {
        const double u = randomUnit(random);
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
    }
    std::vector<int> items{0, 1, 2, 3, 4, 5, 6, 7};
    randomShuffle(items, random);
    EXPECT_EQ(std::set<int>(items.begin(), items.end()).size(), 8u);
}

TEST(RandomGraph, SelfEdgeCountRoundsToAnEvenNumberOfEdgeEnds) {
    RandomGraphSpec spec;  // 36 x 4 x 0.4 = 57.6
    EXPECT_EQ(selfEdgeSlots(spec), 58);
    spec.positions = 5;
    spec.actions = 3;  // 15 slots: the self count must be odd
    spec.selfEdgeFraction = 0.4;  // 6: 5 and 7 are as near, the lower wins
    EXPECT_EQ(selfEdgeSlots(spec), 5);
    spec.selfEdgeFraction = 0.5;  // 7.5
    EXPECT_EQ(selfEdgeSlots(spec), 7);
    spec.selfEdgeFraction = 0;  // 15 ends cannot pair up
    EXPECT_EQ(selfEdgeSlots(spec), 1);
}

TEST(RandomGraph, EverySeedGivesAGraphOfTheSpec) {
    const RandomGraphSpec spec;
    std::set<std::vector<int>> distinct;
    std::vector<int> selfPerAction(4, 0);
    for (int seed = 1; seed <= kSeeds; ++seed) {
        RandomGraphStats stats;
        const NavigationGraph g = randomNavigationGraph(spec, static_cast<std::uint64_t>(seed), &stats);
        ASSERT_EQ(g.problem(), "");
        ASSERT_EQ(g.positions, 36);
        ASSERT_EQ(g.actions, 4);
        ASSERT_EQ(g.selfEdgeCount(), 58) << seed;
        const std::vector<int> count = edgeCounts(g);
        for (int i = 0; i < 36; ++i)
            for (int j = 0; j < 36; ++j) {
                const int c = count[static_cast<std::size_t>(i * 36 + j)];
                ASSERT_LE(c, 1) << "seed " << seed << ": two edges " << i << " - " << j;
                ASSERT_EQ(c, count[static_cast<std::size_t>(j * 36 + i)]) << "seed " << seed << ": " << i << " - " << j;
            }
        ASSERT_TRUE(g.isStronglyConnected()) << seed;
        ASSERT_EQ(g.diameter(), 16) << seed;
        distinct.insert(g.next);
        for (int i = 0; i < 36; ++i)
            for (int k = 0; k < 4; ++k) selfPerAction[static_cast<std::size_t>(k)] += g.nextOf(i, k) == i;
        EXPECT_GE(stats.proposedMoves, stats.acceptedMoves);
        EXPECT_GE(stats.proposedMoves, stats.searchProposed);
        EXPECT_GE(stats.searchProposed, stats.searchAccepted);
        EXPECT_GT(stats.acceptedMoves, stats.searchAccepted) << "the mixing moves changed nothing";
    }
    EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kSeeds));
    // The slots are shuffled: self-edges are no more frequent under one
    // action than under another (58 / 144 of each on average).
    for (const int c : selfPerAction) EXPECT_NEAR(c / (36.0 * kSeeds), 58.0 / 144, 0.03);
}

TEST(RandomGraph, TheSameSeedGivesTheSameGraphOnEveryMachine) {
    const RandomGraphSpec spec;
    const NavigationGraph a = randomNavigationGraph(spec, 1);
    EXPECT_EQ(a.next, randomNavigationGraph(spec, 1).next);
    EXPECT_NE(a.next, randomNavigationGraph(spec, 2).next);
    // Recorded once; a change means the graphs of every saved seed changed.
    EXPECT_EQ(fingerprint(a), 13055249457032678327ull);
}

TEST(RandomGraph, AnyDiameterAndOtherSizes) {
    RandomGraphSpec spec;
    spec.diameter = 0;
    for (int seed = 1; seed <= 20; ++seed) {
        const NavigationGraph g = randomNavigationGraph(spec, static_cast<std::uint64_t>(seed));
        EXPECT_TRUE(g.isStronglyConnected());
        EXPECT_EQ(g.selfEdgeCount(), 58);
    }
    spec = RandomGraphSpec();
    spec.positions = 20;
    spec.actions = 3;
    spec.selfEdgeFraction = 0.2;  // 12 self slots, 24 edges
    spec.diameter = 7;
    for (int seed = 1; seed <= 20; ++seed) {
        const NavigationGraph g = randomNavigationGraph(spec, static_cast<std::uint64_t>(seed));
        EXPECT_EQ(g.diameter(), 7);
        EXPECT_EQ(g.selfEdgeCount(), 12);
    }
    spec = RandomGraphSpec();
    spec.positions = 1;
    spec.selfEdgeFraction = 0.9;  // all 4 slots
    spec.diameter = 0;
    EXPECT_EQ(randomNavigationGraph(spec, 1).next, std::vector<int>(4, 0));
}

TEST(RandomGraph, ImpossibleSpecsAreRefusedNamingTheParameter) {
    auto with = [](auto change) {
        RandomGraphSpec spec;
        change(spec);
        return parameterOf([&] { randomNavigationGraph(spec, 1); });
    };
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.positions = 0; }), "positions");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.positions = maximumRandomGraphPositions + 1; }), "positions");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.actions = maximumRandomGraphActions + 1; }), "actions");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.actions = 0; }), "actions");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.selfEdgeFraction = 1; }), "selfEdgeFraction");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.selfEdgeFraction = -0.1; }), "selfEdgeFraction");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.selfEdgeFraction = std::nan(""); }), "selfEdgeFraction");
    // 130 of 144 slots: 7 edges cannot connect 36 positions.
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.selfEdgeFraction = 0.9; }), "selfEdgeFraction");
    // 4 positions with 4 actions and no self-edges: 8 edges, the complete
    // graph has 6.
    EXPECT_EQ(with([](RandomGraphSpec& s) {
                  s.positions = 4;
                  s.selfEdgeFraction = 0;
                  s.diameter = 1;
              }),
              "selfEdgeFraction");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.diameter = 36; }), "diameter");
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.diameter = -1; }), "diameter");
    // With 4 actions, diameter 2 reaches at most 1 + 4 + 12 = 17 positions.
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.diameter = 2; }), "diameter");
    // A shortest path of 34 edges leaves one position off it, which adds at
    // most 3 edges: 37 < 43.
    EXPECT_EQ(with([](RandomGraphSpec& s) { s.diameter = 34; }), "diameter");
    EXPECT_EQ(randomGraphSpecProblem(RandomGraphSpec()), "");
    const std::string m = messageOf([] {
        RandomGraphSpec s;
        s.diameter = 40;
        randomNavigationGraph(s, 1);
    });
    EXPECT_NE(m.find("parameter 'diameter': must lie in [0, 35], not 40"), std::string::npos) << m;
}

TEST(RandomGraph, ASearchThatCannotFinishGivesUpAtItsLimit) {
    RandomGraphSpec spec;
    spec.diameter = 3;  // allowed by the Moore bound, out of reach with 43 edges
    spec.moveLimit = 5000;
    const std::string m = messageOf([&] { randomNavigationGraph(spec, 1); });
    EXPECT_NE(m.find("within 5000 moves"), std::string::npos) << m;
}

}  // namespace
