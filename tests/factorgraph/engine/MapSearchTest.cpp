#include "factorgraph/engine/MapSearch.h"

#include "RandomModels.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/ExactInference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

// Flat per-state arrays in the layout MapSearch reads.
struct Flat {
    std::vector<std::size_t> offset;
    std::vector<double> evidence, preference;
};

Flat flatten(const DiscreteModel& m, const Evidence& ev, std::mt19937& rng) {
    Flat f;
    f.offset.push_back(0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t v = 0; v < m.variables.size(); ++v) {
        for (int s = 0; s < m.variables[v].states; ++s) {
            f.evidence.push_back(ev.empty() || ev[v].empty() ? 1.0 : ev[v][static_cast<std::size_t>(s)]);
            f.preference.push_back(u(rng));
        }
        f.offset.push_back(f.evidence.size());
    }
    return f;
}

// Whether some joint state has positive probability (by enumeration).
bool hasPositiveAssignment(const DiscreteModel& m, const Evidence& ev) {
    try {
        return std::isfinite(ExactInference::run(m, ev).mapLogScore);
    } catch (const std::exception&) {  // "every joint state has probability zero"
        return false;
    }
}

TEST(MapSearch, FindsAPositiveAssignmentExactlyWhenOneExists) {
    int found = 0, none = 0;
    for (unsigned seed = 1; seed <= 100; ++seed) {
        std::mt19937 rng(seed);
        DiscreteModel m = testmodels::randomLoopy(seed, 8, 6);
        for (DiscreteFactor& f : m.factors) f.table = testmodels::randomTable(rng, f.table.size(), seed % 2 ? 0.3 : 0.55);
        Evidence ev(m.variables.size());
        ev[0].assign(static_cast<std::size_t>(m.variables[0].states), 1.0);
        ev[0][0] = 0.0;  // a state ruled out by the evidence must not be used
        const CompiledGraph g(m);
        const Flat flat = flatten(m, ev, rng);
        std::vector<int> x(m.variables.size(), 0);
        const bool ok = MapSearch::findPositiveAssignment(
            {g, flat.evidence.data(), flat.preference.data(), flat.offset}, x, 100'000'000);
        ASSERT_EQ(ok, hasPositiveAssignment(m, ev)) << "seed " << seed;
        if (ok) {
            ++found;
            EXPECT_TRUE(std::isfinite(ExactInference::logScore(m, ev, x))) << "seed " << seed;
        } else {
            ++none;
            EXPECT_EQ(x, std::vector<int>(m.variables.size(), 0)) << "x changed on failure, seed " << seed;
        }
    }
    // Both outcomes occur, so both branches above were exercised.
    std::printf("[ search ] %d with a positive assignment, %d without\n", found, none);
    EXPECT_GT(found, 10);
    EXPECT_GT(none, 10);
}

TEST(MapSearch, PrefersTheStatesWithTheHigherPreference) {
    // No zeros anywhere: the first descent succeeds, so every variable gets
    // its most preferred state.
    std::mt19937 rng(4);
    const DiscreteModel m = testmodels::randomLoopy(4, 12, 8);
    const CompiledGraph g(m);
    const Flat flat = flatten(m, {}, rng);
    std::vector<int> x(m.variables.size(), 0);
    ASSERT_TRUE(MapSearch::findPositiveAssignment({g, flat.evidence.data(), flat.preference.data(), flat.offset}, x,
                                                  1'000'000));
    for (std::size_t v = 0; v < x.size(); ++v) {
        const auto* p = flat.preference.data() + flat.offset[v];
        EXPECT_EQ(x[v], std::max_element(p, p + m.variables[v].states) - p) << "variable " << v;
    }
}

TEST(MapSearch, GivesUpWithoutChangingTheAssignmentWhenTheBudgetRunsOut) {
    // A ring of "not equal" constraints over 2 states with an odd length has
    // no solution; with a budget too small even to establish that, the
    // search stops and leaves x as it was.
    DiscreteModel m;
    const int n = 7;
    for (int v = 0; v < n; ++v) m.variables.push_back({"r" + std::to_string(v), 3});
    for (int v = 0; v < n; ++v) {
        DiscreteFactor f;
        f.variables = {v, (v + 1) % n};
        f.table.assign(9, 1.0);
        for (int s = 0; s < 3; ++s) f.table[static_cast<std::size_t>(s * 4)] = 0.0;  // equal states forbidden
        m.factors.push_back(f);
    }
    const CompiledGraph g(m);
    std::mt19937 rng(1);
    const Flat flat = flatten(m, {}, rng);
    std::vector<int> x(static_cast<std::size_t>(n), 2);
    EXPECT_FALSE(MapSearch::findPositiveAssignment({g, flat.evidence.data(), flat.preference.data(), flat.offset}, x, 5));
    EXPECT_EQ(x, std::vector<int>(static_cast<std::size_t>(n), 2));
    // With a budget it colours the ring with 3 colours.
    ASSERT_TRUE(MapSearch::findPositiveAssignment({g, flat.evidence.data(), flat.preference.data(), flat.offset}, x,
                                                  1'000'000));
    for (int v = 0; v < n; ++v) EXPECT_NE(x[static_cast<std::size_t>(v)], x[static_cast<std::size_t>((v + 1) % n)]);
}

}  // namespace
