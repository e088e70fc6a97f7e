#include "factorgraph/engine/ExactInference.h"

#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// p(a, b) proportional to f(a, b) g(b); a has 2 states, b has 3.
DiscreteModel smallModel() {
    DiscreteModel m;
    m.variables = {{"a", 2}, {"b", 3}};
    m.factors.push_back({{0, 1}, {1, 2, 3, 4, 5, 6}, false});  // f(a, b) = 1 + a + 2b
    m.factors.push_back({{1}, {1, 1, 2}, false});
    return m;
}

TEST(ExactInference, ComputesMarginalsLogZAndFactorBeliefsByEnumeration) {
    const ExactResult r = ExactInference::run(smallModel());
    // Joint weights: b=0: 1,2; b=1: 3,4; b=2: 10,12 -> Z = 32.
    EXPECT_NEAR(r.logZ, std::log(32.0), 1e-14);
    EXPECT_NEAR(r.marginals[0][0], 14.0 / 32.0, 1e-14);
    EXPECT_NEAR(r.marginals[1][2], 22.0 / 32.0, 1e-14);
    EXPECT_NEAR(r.factorBeliefs[0][5], 12.0 / 32.0, 1e-14);
    EXPECT_NEAR(r.factorBeliefs[1][1], 7.0 / 32.0, 1e-14);
    EXPECT_EQ(r.map, (std::vector<int>{1, 2}));
    EXPECT_NEAR(r.mapLogScore, std::log(12.0), 1e-14);
    EXPECT_NEAR(r.maxMarginals[0][0], 10.0 / 22.0, 1e-14);
}

TEST(ExactInference, EvidenceConditionsTheJoint) {
    Evidence ev(2);
    ev[1] = {0.0, 1.0, 0.0};
    const ExactResult r = ExactInference::run(smallModel(), ev);
    EXPECT_NEAR(r.logZ, std::log(7.0), 1e-14);
    EXPECT_NEAR(r.marginals[0][1], 4.0 / 7.0, 1e-14);
    EXPECT_NEAR(r.marginals[1][1], 1.0, 1e-14);
}

TEST(ExactInference, RefusesHugeJointSpacesAndZeroProbabilityEvidence) {
    DiscreteModel big;
    for (int i = 0; i < 30; ++i) big.variables.push_back({"x", 2});
    EXPECT_THROW(ExactInference::run(big), FWError);
    DiscreteModel m = smallModel();
    m.factors[1].table = {0, 0, 0};
    EXPECT_THROW(ExactInference::run(m), FWError);
}

TEST(ExactInference, LogScoreSumsLogFactorsAndEvidence) {
    Evidence ev(2);
    ev[0] = {0.5, 0.25};
    EXPECT_NEAR(ExactInference::logScore(smallModel(), ev, {1, 2}), std::log(0.25 * 6.0 * 2.0), 1e-14);
}

}  // namespace
