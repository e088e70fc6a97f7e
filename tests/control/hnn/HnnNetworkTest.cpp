// The compiled HNN's messages (eqs. 4.1-4.7) and its learning rules
// (eqs. 4.9-4.14 and G's), on networks small enough to follow by hand.
#include "datasources/worlds/PortableRandom.h"
#include "factorgraph/hnn/HnnNetwork.h"
#include "framework/FWError.h"
#include "trainers/hnn/HnnLearner.h"
#include "trainers/hnn/HnnLearningRules.h"

#include <gtest/gtest.h>

#include <numeric>

namespace {
HnnNetwork randomNetwork(int positions, std::vector<int> levels, int actions, std::uint64_t seed) {
    HnnNetwork net(HnnShape{positions, std::move(levels), actions});
    PortableRandom random(seed);
    auto fill = [&](std::vector<double>& v) {
        for (double& x : v) x = random.uniform();
    };
    for (int h = -1; h + 1 < net.levelCount(); ++h) {
        fill(net.positionMap(h).weights);
        fill(net.destinationMap(h).weights);
    }
    for (int h = 0; h + 1 < net.levelCount(); ++h) fill(net.instructor(h));
    fill(net.actionInstructor());
    return net;
}

double sum(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0); }
}  // namespace

TEST(HnnNetwork, TheMessagesFollowEquations41To47) {
    const HnnNetwork net = randomNetwork(5, {4, 3, 2}, 3, 11);
    HnnNetwork::Messages m;
    net.propagate(1, 3, m);
    // Eq. 4.1: p(0) is V(-1)'s column of the position, p(1) = V(0) p(0).
    for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(m.p[0][static_cast<std::size_t>(i)], net.positionMap(-1).column(1)[i]);
    for (int i = 0; i < 3; ++i) {
        double expected = 0;
        for (int j = 0; j < 4; ++j) expected += net.positionMap(0).column(j)[i] * m.p[0][static_cast<std::size_t>(j)];
        EXPECT_NEAR(m.p[1][static_cast<std::size_t>(i)], expected, 1e-12);
    }
    // The top subgoal is the normalised destination.
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(m.s[2][static_cast<std::size_t>(j)], m.d[2][static_cast<std::size_t>(j)] / sum(m.d[2]), 1e-12);
    // Eq. 4.3 at level 1 and eq. 4.5 with alpha = 0.9.
    for (int k = 0; k < 3; ++k) {
        double g = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 2; ++j)
                g += net.instructor(1)[static_cast<std::size_t>((j * 3 + i) * 3 + k)] * m.p[1][static_cast<std::size_t>(i)] *
                     m.s[2][static_cast<std::size_t>(j)];
        EXPECT_NEAR(m.g[1][static_cast<std::size_t>(k)], g, 1e-12);
    }
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(m.s[1][static_cast<std::size_t>(k)],
                    0.9 * m.d[1][static_cast<std::size_t>(k)] / sum(m.d[1]) + 0.1 * m.g[1][static_cast<std::size_t>(k)] / sum(m.g[1]),
                    1e-12);
    EXPECT_NEAR(sum(m.s[0]), 1.0, 1e-12);
    ASSERT_EQ(m.a.size(), 3u);
}

TEST(HnnNetwork, AllPairsAgreeWithOnePassAtATime) {
    const HnnNetwork net = randomNetwork(6, {5, 3, 2}, 4, 3);
    std::vector<double> all;
    net.actionMessagesForAllPairs(all);
    HnnNetwork::Messages m;
    for (int destination = 0; destination < 6; ++destination)
        for (int position = 0; position < 6; ++position) {
            net.propagate(position, destination, m);
            for (int k = 0; k < 4; ++k)
                EXPECT_NEAR(all[static_cast<std::size_t>((destination * 6 + position) * 4 + k)], m.a[static_cast<std::size_t>(k)],
                            1e-12 * (1 + m.a[static_cast<std::size_t>(k)]));
        }
}

TEST(HnnNetwork, AnUntrainedInstructorProposesEverySubgoalAlike) {
    HnnNetwork net(HnnShape{4, {4, 2}, 2});
    HnnNetwork::Messages m;
    net.propagate(0, 3, m);
    // F is zero: s(0) = 0.9 d(0) normalised + 0.1 uniform.
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(m.s[0][static_cast<std::size_t>(k)], 0.9 * 0.25 + 0.1 * 0.25, 1e-12);
    // G is zero: nothing proposed.
    EXPECT_EQ(m.a, std::vector<double>(2, 0.0));
}

TEST(HnnNetwork, ANetworkTooLargeIsRefusedBeforeAnyAllocation) {
    const HnnShape huge{64, {64, 4000, 12}, 4};
    EXPECT_GT(huge.parameterCount(), HnnShape::maximumParameters);
    EXPECT_NE(huge.problem().find("more than the 67108864 allowed"), std::string::npos) << huge.problem();
    EXPECT_THROW(HnnNetwork{huge}, FWError);
    EXPECT_THROW(HnnNetwork(HnnShape{4, {4, 0}, 2}), FWError);
    // §4.6's network: 36 positions, 36/18/6 states, 4 actions.
    EXPECT_EQ(HnnShape({36, {36, 18, 6}, 4}).problem(), "");
}

TEST(ClusterRule, TheWinnerGainsTheTraceAndColumnsStayNormalised) {
    HnnMap map(3, 2);
    ClusterRule rule(3, 2);
    PortableRandom random(1);
    const ClusterRule::Rates rates{0.5, 0.5, 0.1};
    std::vector<double> in{0, 1, 0}, out;
    map.apply(in, out, HnnNetwork::defaultRelativeCutoff);
    rule.learn(map, in, out, rates, random);
    EXPECT_EQ(rule.lastInputWinner(), 1);
    const int winner = rule.lastOutputWinner();
    // Column 1 got +0.1 at the winning row, then was normalised: (0.5 + 0.1) / 1.1.
    EXPECT_NEAR(map.column(1)[winner], 0.6 / 1.1, 1e-12);
    EXPECT_NEAR(map.column(1)[1 - winner], 0.5 / 1.1, 1e-12);
    // Columns never in the trace are untouched.
    EXPECT_DOUBLE_EQ(map.column(0)[0], 0.5);
    // The next input: the trace of 1 has decayed to 0.05 and is added too.
    in = {0, 0, 1};
    map.apply(in, out, HnnNetwork::defaultRelativeCutoff);
    rule.learn(map, in, out, rates, random);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(map.column(j)[0] + map.column(j)[1], 1.0, 1e-12);
}

TEST(HnnNetwork, TermsBelowTheRelativeCutoffAreDropped) {
    std::vector<int> kept;
    significantEntries({1.0, 2e-3, 5e-4, 0.0, 1e-13}, kept, 1e-3);
    EXPECT_EQ(kept, (std::vector<int>{0, 1}));
    significantEntries({1.0, 2e-3, 5e-4, 0.0, 1e-13}, kept, 0.0);
    EXPECT_EQ(kept, (std::vector<int>{0, 1, 2}));  // 1e-13 counts as zero

    HnnNetwork net(HnnShape{2, {2}, 2});
    EXPECT_EQ(net.relativeCutoff(), HnnNetwork::defaultRelativeCutoff);
    EXPECT_THROW(net.setRelativeCutoff(1.0), FWError);
    EXPECT_THROW(net.setRelativeCutoff(-1e-3), FWError);
    net.setRelativeCutoff(0.0);
    EXPECT_EQ(net.relativeCutoff(), 0.0);
    // A position code with one tiny entry: the default drops its term, 0 keeps it.
    net.positionMap(-1).column(0)[0] = 1.0;
    net.positionMap(-1).column(0)[1] = 1e-4;
    net.actionInstructor().assign(net.actionInstructor().size(), 1.0);
    HnnNetwork::Messages exact, cut;
    net.propagate(0, 1, exact);
    net.setRelativeCutoff(HnnNetwork::defaultRelativeCutoff);
    net.propagate(0, 1, cut);
    EXPECT_NEAR(exact.a[0] / cut.a[0], 1.0001, 1e-12);
}

TEST(InstructorRule, IncrementsFollowEquations413And414) {
    // Level 0 (tau = 1, tau above = 2), 2 states, 1 state above.
    InstructorRule rule(0, 2, 1);
    std::vector<double> f(2 * 2, 0.0);
    const std::vector<double> p0{1, 0}, p1{0, 1}, d0{0, 1}, d1{1, 0};
    rule.learn(f, p0, d0, {0.2}, 1.0, HnnNetwork::defaultRelativeCutoff);  // t = 0: history only
    rule.learn(f, p1, d1, {0.3}, 1.0, HnnNetwork::defaultRelativeCutoff);  // t = 1: still short of tau above
    EXPECT_EQ(f, std::vector<double>(4, 0.0));
    rule.learn(f, p0, d0, {0.7}, 1.0, HnnNetwork::defaultRelativeCutoff);  // t = 2: Delta S = 0.7 - 0.2 = 0.5
    // trace = p(1) d(1) + p(2) d(2) = e1 e0^T + e0 e1^T: f[i][k] += 0.5 at (1,0) and (0,1).
    EXPECT_NEAR(f[0 * 2 + 1], 0.5, 1e-12);
    EXPECT_NEAR(f[1 * 2 + 0], 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(f[0 * 2 + 0], 0.0);
    // A decrease lowers them, but never below zero.
    rule.learn(f, p1, d1, {0.0}, 1.0, HnnNetwork::defaultRelativeCutoff);  // Delta S = 0.0 - 0.3
    rule.learn(f, p0, d0, {-1.0}, 1.0, HnnNetwork::defaultRelativeCutoff);  // Delta S = -1.0 - 0.7
    for (const double x : f) EXPECT_GE(x, 0.0);
}

TEST(ActionInstructorRule, LearnsWhichActionLedWhere) {
    ActionInstructorRule rule;
    std::vector<double> g(3 * 3 * 2, 0.0);
    const std::vector<double> p{0.1, 0.8, 0.1}, s{0.05, 0.05, 0.9};
    for (int t = 0; t < 200; ++t) rule.learn(g, 3, 2, p, s, 1, 0.05);
    // Pair (i = 1, j = 2) learned action 1; nothing else changed.
    EXPECT_NEAR(g[(2 * 3 + 1) * 2 + 1], 1.0, 1e-4);
    EXPECT_NEAR(g[(2 * 3 + 1) * 2 + 0], 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(std::accumulate(g.begin(), g.end(), 0.0) - g[(2 * 3 + 1) * 2 + 1], 0.0);
}

TEST(HnnLearner, SwitchesToPhaseTwoAtTheGivenStep) {
    HnnNetwork net(HnnShape{4, {4, 2}, 2});
    HnnLearningSettings settings = HnnLearningSettings::dissertation();
    settings.phaseTwoStart = 3;
    HnnLearner learner(net, settings);
    PortableRandom random(2);
    for (int t = 0; t < 3; ++t) {
        EXPECT_EQ(learner.phase(), 1);
        learner.learn(net, t % 4, 0, (t + 1) % 4, random);
    }
    EXPECT_EQ(learner.phase(), 2);
    EXPECT_EQ(learner.steps(), 3);
}
