#include "factorgraph/engine/JunctionTree.h"

#include "RandomModels.h"
#include "factorgraph/engine/ExactInference.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <atomic>

#include <cmath>
#include <random>

namespace {

using Tables = std::vector<std::vector<double>>;

void expectNear(const Tables& a, const Tables& b, double tol, const char* what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].size(), b[i].size()) << what << " " << i;
        for (std::size_t k = 0; k < a[i].size(); ++k) EXPECT_NEAR(a[i][k], b[i][k], tol) << what << " " << i << "/" << k;
    }
}

// Densely loopy: every factor on 1..4 random variables, some zero entries.
DiscreteModel randomDense(unsigned seed, int variables, int factors, double zeroFraction) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> states(2, 3), degree(1, 4);
    DiscreteModel m;
    for (int v = 0; v < variables; ++v) m.variables.push_back({"v" + std::to_string(v), states(rng)});
    for (int k = 0; k < factors; ++k) {
        std::vector<int> all(static_cast<std::size_t>(variables));
        for (int v = 0; v < variables; ++v) all[static_cast<std::size_t>(v)] = v;
        std::shuffle(all.begin(), all.end(), rng);
        all.resize(static_cast<std::size_t>(std::min(degree(rng), variables)));
        DiscreteFactor f;
        f.variables = all;
        f.table = testmodels::randomTable(rng, m.tableSize(f), zeroFraction);
        m.factors.push_back(std::move(f));
    }
    return m;
}

Evidence someEvidence(const DiscreteModel& m, unsigned seed) {
    std::mt19937 rng(seed);
    Evidence ev(m.variables.size());
    for (std::size_t v = 0; v < ev.size(); v += 3) {
        const auto n = static_cast<std::size_t>(m.variables[v].states);
        if (v % 2) {
            ev[v] = testmodels::randomTable(rng, n);  // soft (a population code)
        } else {
            ev[v].assign(n, 0.0);  // clamped
            ev[v][rng() % n] = 1.0;
        }
    }
    return ev;
}

// Returns false when the model (with evidence) has probability zero.
bool expectEqualsEnumeration(const DiscreteModel& m, const Evidence& ev, double tolerance = 1e-10) {
    const JunctionTree jt(m);
    ExactResult want;
    try {
        want = ExactInference::run(m, ev);
    } catch (const FWError&) {
        // Every joint state has probability zero: both modes must say so.
        EXPECT_THROW(jt.run(ev, JunctionTree::Mode::SumProduct), FWError);
        EXPECT_THROW(jt.run(ev, JunctionTree::Mode::MaxProduct), FWError);
        return false;
    }
    const ExactResult sum = jt.run(ev, JunctionTree::Mode::SumProduct);
    EXPECT_NEAR(sum.logZ, want.logZ, tolerance * std::max(1.0, std::fabs(want.logZ)));
    expectNear(sum.marginals, want.marginals, tolerance, "marginal");
    expectNear(sum.factorBeliefs, want.factorBeliefs, tolerance, "factor belief");
    const ExactResult mx = jt.run(ev, JunctionTree::Mode::MaxProduct);
    expectNear(mx.maxMarginals, want.maxMarginals, tolerance, "max-marginal");
    // Ties are possible: compare the score of the assignment, not the states.
    EXPECT_NEAR(mx.mapLogScore, want.mapLogScore, tolerance * std::max(1.0, std::fabs(want.mapLogScore)));
    EXPECT_NEAR(ExactInference::logScore(m, ev, mx.map), mx.mapLogScore, 1e-12);
    return true;
}

TEST(JunctionTree, EqualsEnumerationOnRandomLoopyGraphs) {
    int compared = 0;
    for (unsigned seed = 1; seed <= 25; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const DiscreteModel m = randomDense(seed, 9, 14, seed % 3 == 0 ? 0.3 : 0.0);
        compared += expectEqualsEnumeration(m, {});
        compared += expectEqualsEnumeration(m, someEvidence(m, seed));
    }
    EXPECT_GE(compared, 40);  // most cases have a non-zero joint
}

TEST(JunctionTree, EqualsEnumerationOnTreesAndSparseLoopyGraphs) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        expectEqualsEnumeration(testmodels::randomTree(seed, 7), {});
        const DiscreteModel loopy = testmodels::randomLoopy(seed, 9, 4);
        expectEqualsEnumeration(loopy, someEvidence(loopy, seed + 100));
    }
}

// DBN_11's shape: a root clique over every "slice" variable and one leaf
// clique per further variable, each joined to all slice variables, so each
// leaf's separator is the root's whole table. That is the path where the
// root's table is used as its own separator marginal; the leaves' many
// factors per clique take the grouped, fused potential (binary and
// ternary axes, factors over one to three variables).
DiscreteModel starOfCliques(unsigned seed) {
    std::mt19937 rng(seed);
    // Leaves first: the elimination order breaks ties by lower index, and
    // the last leaf must go before the slice variables.
    const int leaves = 7, slice = 4;
    DiscreteModel m;
    for (int v = 0; v < leaves + slice; ++v) m.variables.push_back({"v" + std::to_string(v), v % 4 == 1 ? 3 : 2});
    for (int a = leaves; a < leaves + slice; ++a)
        for (int b = a + 1; b < leaves + slice; ++b) testmodels::addFactor(m, rng, {a, b});
    for (int l = 0; l < leaves; ++l) {
        testmodels::addFactor(m, rng, {l});
        for (int a = leaves; a < leaves + slice; ++a) testmodels::addFactor(m, rng, {l, a});
        testmodels::addFactor(m, rng, {l, leaves + l % slice, leaves + (l + 1) % slice});
    }
    return m;
}

TEST(JunctionTree, StarOfCliquesWithWholeCliqueSeparatorsEqualsEnumeration) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const DiscreteModel m = starOfCliques(seed);
        const JunctionTree jt(m);
        ASSERT_EQ(jt.cliqueCount(), 8);  // the root and one leaf per further variable
        ASSERT_EQ(jt.width(), 4);
        for (const Evidence& ev : {Evidence{}, someEvidence(m, seed)}) EXPECT_TRUE(expectEqualsEnumeration(m, ev, 1e-12));
    }
}

TEST(JunctionTree, HandlesDisconnectedPartsIsolatedVariablesAndConstantFactors) {
    DiscreteModel m = randomDense(4, 6, 5, 0.0);
    m.variables.push_back({"alone", 3});     // in no factor
    m.factors.push_back({{}, {2.5}, false});  // a constant
    expectEqualsEnumeration(m, {});
    const ExactResult r = JunctionTree(m).run({}, JunctionTree::Mode::SumProduct);
    for (double p : r.marginals.back()) EXPECT_NEAR(p, 1.0 / 3.0, 1e-15);
    EXPECT_DOUBLE_EQ(r.factorBeliefs.back()[0], 1.0);
}

TEST(JunctionTree, TiesInTheMaxMarginalsStillDecodeConsistently) {
    // Two variables that must differ, equal weights: both (0,1) and (1,0)
    // are MAP; independent argmaxes would pick (0,0), of probability zero.
    DiscreteModel m;
    m.variables = {{"a", 2}, {"b", 2}, {"c", 2}};
    m.factors.push_back({{0, 1}, {0, 1, 1, 0}, false});
    m.factors.push_back({{1, 2}, {0, 1, 1, 0}, false});
    m.factors.push_back({{0, 2}, {1, 1, 1, 1}, false});
    const ExactResult r = JunctionTree(m).run({}, JunctionTree::Mode::MaxProduct);
    EXPECT_NEAR(r.mapLogScore, 0.0, 1e-15);
    EXPECT_NE(r.map[0], r.map[1]);
    EXPECT_NE(r.map[1], r.map[2]);
}

TEST(JunctionTree, LongChainDoesNotUnderflow) {
    // 10^4 binary variables, pairwise factors of scale 1e-3: Z ~ 1e-30000.
    DiscreteModel m;
    const int n = 10000;
    for (int v = 0; v < n; ++v) m.variables.push_back({"x" + std::to_string(v), 2});
    for (int v = 0; v + 1 < n; ++v) m.factors.push_back({{v, v + 1}, {1e-3, 2e-3, 2e-3, 1e-3}, false});
    const JunctionTree jt(m);
    EXPECT_EQ(jt.width(), 1);
    const ExactResult r = jt.run({}, JunctionTree::Mode::SumProduct);
    // Z = 2 * (3e-3)^(n-1) (sum over the first variable, then each factor sums to 3e-3 per state).
    EXPECT_NEAR(r.logZ, std::log(2.0) + (n - 1) * std::log(3e-3), 1e-8 * std::fabs(r.logZ));
    for (const auto& p : r.marginals) EXPECT_NEAR(p[0], 0.5, 1e-12);
    const ExactResult mx = jt.run({}, JunctionTree::Mode::MaxProduct);
    EXPECT_NEAR(mx.mapLogScore, (n - 1) * std::log(2e-3), 1e-8 * std::fabs(mx.mapLogScore));
}

TEST(JunctionTree, ZeroProbabilityAndBadEvidenceGiveClearErrors) {
    DiscreteModel m = randomDense(2, 5, 6, 0.0);
    m.factors[0].table.assign(m.factors[0].table.size(), 0.0);
    const JunctionTree zero(m);
    try {
        zero.run({}, JunctionTree::Mode::SumProduct);
        FAIL() << "an all-zero table was accepted";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("probability zero"), std::string::npos) << e.what();
    }
    const DiscreteModel ok = randomDense(2, 5, 6, 0.0);
    const JunctionTree jt(ok);
    EXPECT_THROW(jt.run(Evidence(2), JunctionTree::Mode::SumProduct), FWError);  // wrong count
    Evidence wrongStates(ok.variables.size());
    wrongStates[0].assign(7, 1.0);
    EXPECT_THROW(jt.run(wrongStates, JunctionTree::Mode::SumProduct), FWError);
    Evidence negative(ok.variables.size());
    negative[1].assign(static_cast<std::size_t>(ok.variables[1].states), -1.0);
    EXPECT_THROW(jt.run(negative, JunctionTree::Mode::SumProduct), FWError);
    Evidence impossible(ok.variables.size());
    impossible[1].assign(static_cast<std::size_t>(ok.variables[1].states), 0.0);
    EXPECT_THROW(jt.run(impossible, JunctionTree::Mode::MaxProduct), FWError);
}

TEST(JunctionTree, RefusesTreesAboveTheSizeLimit) {
    // A complete graph on n binary variables needs a clique of 2^n entries.
    auto complete = [](int n) {
        DiscreteModel m;
        for (int v = 0; v < n; ++v) m.variables.push_back({"x" + std::to_string(v), 2});
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b) m.factors.push_back({{a, b}, {1, 2, 2, 1}, false});
        return m;
    };
    // 2^40 doubles are 8 TiB: more than half of any machine this runs on.
    try {
        JunctionTree jt(complete(40));
        FAIL() << "a 2^40-entry clique was accepted with the default limit";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("exact inference refused"), std::string::npos) << e.what();
    }
    // An explicit limit below the tree's size refuses it, and the counts are
    // printed as integers.
    try {
        JunctionTree jt(complete(20), 1000000);
        FAIL() << "a 2^20-entry clique was accepted under a limit of 10^6";
    } catch (const FWError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("limit 1000000;"), std::string::npos) << m;
        EXPECT_EQ(m.find(".000000"), std::string::npos) << m;
        EXPECT_EQ(m.find("e+"), std::string::npos) << m;
    }
    EXPECT_NO_THROW(JunctionTree(complete(20), 4e6));
    EXPECT_GE(JunctionTree::defaultMaxTableEntries(), 1e6);
    // The same with a limit that fits works, and the width is the clique size - 1.
    DiscreteModel small;
    for (int v = 0; v < 6; ++v) small.variables.push_back({"x" + std::to_string(v), 2});
    for (int a = 0; a < 6; ++a)
        for (int b = a + 1; b < 6; ++b) small.factors.push_back({{a, b}, {1, 2, 2, 1}, false});
    const JunctionTree jt(small, 1000);
    EXPECT_EQ(jt.width(), 5);
    expectEqualsEnumeration(small, {});
}

// A rows x cols grid of binary variables, the same pairwise table along
// each row and another along each column.
DiscreteModel binaryGrid(int rows, int cols, const std::vector<double>& alongRow,
                         const std::vector<double>& alongColumn) {
    DiscreteModel m;
    for (int i = 0; i < rows * cols; ++i) m.variables.push_back({"g" + std::to_string(i), 2});
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int v = r * cols + c;
            if (c + 1 < cols) m.factors.push_back({{v, v + 1}, alongRow, false});
            if (r + 1 < rows) m.factors.push_back({{v, v + cols}, alongColumn, false});
        }
    return m;
}

TEST(JunctionTree, GridHasTheWidthOfItsShortSide) {
    // Min-fill on a 5 x 12 grid finds width 5 (one row of the short side, plus one).
    const DiscreteModel m = binaryGrid(5, 12, {1, 2, 3, 4}, {4, 3, 2, 1});
    const JunctionTree jt(m);
    EXPECT_LE(jt.width(), 6);
    EXPECT_GE(jt.width(), 5);
}

TEST(JunctionTree, AStopFlagCancelsTheRun) {
    // A 10 x 10 grid: many cliques, each pass checks the flag.
    const DiscreteModel m = binaryGrid(10, 10, {2, 1, 1, 2}, {2, 1, 1, 2});
    const JunctionTree jt(m);
    std::atomic<bool> stop{false};
    // Not set: the same result as without a flag.
    const ExactResult a = jt.run({}, JunctionTree::Mode::SumProduct, false, &stop);
    const ExactResult b = jt.run({}, JunctionTree::Mode::SumProduct, false);
    EXPECT_EQ(a.marginals, b.marginals);
    EXPECT_EQ(a.logZ, b.logZ);
    // Set (as by the GUI's Cancel from another thread): a clear error.
    stop = true;
    for (JunctionTree::Mode mode : {JunctionTree::Mode::SumProduct, JunctionTree::Mode::MaxProduct}) {
        try {
            jt.run({}, mode, true, &stop);
            ADD_FAILURE() << "a cancelled run returned";
        } catch (const FWError& e) {
            EXPECT_NE(std::string(e.what()).find("exact inference cancelled"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
