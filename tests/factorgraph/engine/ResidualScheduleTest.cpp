// Residual BP, the schedule added through the schedule seam alone.
#include "factorgraph/engine/BeliefPropagation.h"

#include "RandomModels.h"
#include "factorgraph/engine/ExactInference.h"
#include "factorgraph/engine/bp/LoopySchedule.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

BPOptions residual(bool loopyOnTrees = true) {
    BPOptions o;
    o.schedule = "residual";
    o.exactOnTrees = !loopyOnTrees;
    o.tolerance = 1e-12;
    return o;
}

double largestDifference(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t k = 0; k < a[i].size(); ++k) d = std::max(d, std::fabs(a[i][k] - b[i][k]));
    return d;
}

TEST(ResidualSchedule, IsListedWithItsAlias) {
    ASSERT_NE(findLoopySchedule("residual"), nullptr);
    EXPECT_EQ(findLoopySchedule("rbp"), findLoopySchedule("residual"));
    EXPECT_EQ(findLoopySchedule("sideways"), nullptr);
}

TEST(ResidualSchedule, OnTreesItReachesTheExactMarginals) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const DiscreteModel m = testmodels::randomTree(seed, 12);
        const CompiledGraph g(m);
        BeliefPropagation bp(g, residual());
        const InferenceResult r = bp.run();
        EXPECT_TRUE(r.converged) << seed;
        EXPECT_FALSE(r.exact);
        EXPECT_LT(largestDifference(r.marginals, ExactInference::run(m).marginals), 1e-10) << seed;
    }
}

TEST(ResidualSchedule, ReachesTheFixedPointOfTheSequentialSchedule) {
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const DiscreteModel m = testmodels::randomLoopy(seed, 10, 5);
        const CompiledGraph g(m);
        BPOptions seq = residual();
        seq.schedule = "seq";
        const InferenceResult a = BeliefPropagation(g, seq).run();
        BeliefPropagation rbp(g, residual());
        const InferenceResult b = rbp.run();
        if (!a.converged) continue;
        EXPECT_TRUE(b.converged) << seed;
        EXPECT_LT(largestDifference(a.marginals, b.marginals), 1e-8) << seed;
        EXPECT_NEAR(a.logZ, b.logZ, 1e-8) << seed;
    }
}

TEST(ResidualSchedule, IsDeterministicAndRunsAgainFromScratch) {
    const DiscreteModel m = testmodels::randomLoopy(3, 12, 8);
    const CompiledGraph g(m);
    BPOptions o = residual();
    o.maxProduct = true;
    o.damping = 0.3;
    BeliefPropagation bp(g, o);
    const InferenceResult first = bp.run();
    const InferenceResult second = bp.run();
    EXPECT_EQ(first.marginals, second.marginals);
    EXPECT_EQ(first.map, second.map);
    EXPECT_EQ(first.iterations, second.iterations);
    BeliefPropagation other(g, o);
    EXPECT_EQ(other.run().marginals, first.marginals);
}

}  // namespace
