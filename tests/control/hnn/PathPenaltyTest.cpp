// Eq. 4.15 on worlds small enough to solve by hand.
#include "control/hnn/PathPenalty.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
// A line 0 - 1 - 2 with actions 0 = left, 1 = right (a self-edge at the ends).
NavigationGraph line3() {
    NavigationGraph g(3, 2);
    g.setNext(0, 0, 0);
    g.setNext(0, 1, 1);
    g.setNext(1, 0, 0);
    g.setNext(1, 1, 2);
    g.setNext(2, 0, 1);
    g.setNext(2, 1, 2);
    return g;
}

// policy[(destination * N + position) * K + k]
std::vector<double> policyOf(int n, int k, const std::function<std::vector<double>(int from, int to)>& f) {
    std::vector<double> p(static_cast<std::size_t>(n * n * k));
    for (int to = 0; to < n; ++to)
        for (int from = 0; from < n; ++from) {
            const std::vector<double> row = f(from, to);
            for (int a = 0; a < k; ++a) p[static_cast<std::size_t>((to * n + from) * k + a)] = row[static_cast<std::size_t>(a)];
        }
    return p;
}
}  // namespace

TEST(PathPenalty, TheShortestPathPolicyScoresOneEverywhere) {
    const NavigationGraph g = line3();
    const auto policy = policyOf(3, 2, [](int from, int to) {
        return from < to ? std::vector<double>{0, 1} : std::vector<double>{1, 0};
    });
    const PathPenalties p = evaluatePathPenalties(g, policy, 0.0, g.allDistances());
    EXPECT_TRUE(p.allReached);
    EXPECT_DOUBLE_EQ(p.mean, 1.0);
    for (int from = 0; from < 3; ++from)
        for (int to = 0; to < 3; ++to)
            EXPECT_DOUBLE_EQ(p.penalty[static_cast<std::size_t>(from * 3 + to)], from == to ? 0.0 : 1.0);
    EXPECT_DOUBLE_EQ(p.groupMean[0], 1.0);  // distance 1
    EXPECT_DOUBLE_EQ(p.groupMean[1], 1.0);  // distance 2
    EXPECT_TRUE(std::isnan(p.groupMean[2]));  // no pair at distance 3-4
}

TEST(PathPenalty, ARandomWalkOnTheLineTakesTheExpectedNumberOfSteps) {
    // Uniform actions towards 2 from 0: xi_0 = 1 + (xi_0 + xi_1)/2,
    // xi_1 = 1 + xi_0/2  =>  xi_1 = 4, xi_0 = 6 (distances 1 and 2).
    const NavigationGraph g = line3();
    const auto policy = policyOf(3, 2, [](int, int) { return std::vector<double>{0.5, 0.5}; });
    const PathPenalties p = evaluatePathPenalties(g, policy, 0.0, g.allDistances());
    EXPECT_NEAR(p.penalty[0 * 3 + 2], 6.0 / 2.0, 1e-12);
    EXPECT_NEAR(p.penalty[1 * 3 + 2], 4.0 / 1.0, 1e-12);
}

TEST(PathPenalty, NoiseMixesInTheUniformActions) {
    // The shortest-path policy with noise e from 1 towards 2: with
    // probability 1 - e/2 the agent steps right, else left to 0, from where
    // (1 - e/2) it comes back:  xi_1 = 1 + (e/2) xi_0, xi_0 = 1 + (1 - e/2) xi_1 + (e/2) xi_0.
    const NavigationGraph g = line3();
    const auto policy = policyOf(3, 2, [](int from, int to) {
        return from < to ? std::vector<double>{0, 1} : std::vector<double>{1, 0};
    });
    const double e = 0.2, q = e / 2;
    const double xi0Coefficient = 1 - q;  // xi_0 (1 - q) = 1 + (1 - q) xi_1
    // Solve: xi_1 = 1 + q xi_0, xi_0 = (1 + (1 - q) xi_1) / xi0Coefficient.
    const double xi1 = (1 + q / xi0Coefficient) / (1 - q * (1 - q) / xi0Coefficient);
    const PathPenalties p = evaluatePathPenalties(g, policy, e, g.allDistances());
    EXPECT_NEAR(p.penalty[1 * 3 + 2], xi1, 1e-12);
    EXPECT_GT(p.mean, 1.0);
}

TEST(PathPenalty, APolicyThatNeverArrivesIsInfiniteNotNaN) {
    // Towards 2, everybody walks left: 0 and 1 never arrive.
    const NavigationGraph g = line3();
    const auto policy = policyOf(3, 2, [](int from, int to) {
        if (to == 2) return std::vector<double>{1, 0};
        return from < to ? std::vector<double>{0, 1} : std::vector<double>{1, 0};
    });
    const PathPenalties p = evaluatePathPenalties(g, policy, 0.0, g.allDistances());
    EXPECT_FALSE(p.allReached);
    EXPECT_TRUE(std::isinf(p.penalty[0 * 3 + 2]));
    EXPECT_TRUE(std::isinf(p.penalty[1 * 3 + 2]));
    EXPECT_DOUBLE_EQ(p.penalty[2 * 3 + 0], 1.0);
    EXPECT_TRUE(std::isinf(p.mean));
    for (const double x : p.penalty) EXPECT_FALSE(std::isnan(x));
}

TEST(PathPenalty, APositionThatMayFallIntoATrapIsInfiniteToo) {
    // From 1 towards 0: half left (arrives), half right to 2, where the agent
    // stays for ever. 1 reaches 0 with probability 1/2 only.
    const NavigationGraph g = line3();
    const auto policy = policyOf(3, 2, [](int from, int to) {
        if (to == 0 && from == 1) return std::vector<double>{0.5, 0.5};
        if (to == 0 && from == 2) return std::vector<double>{0, 1};
        return from < to ? std::vector<double>{0, 1} : std::vector<double>{1, 0};
    });
    const PathPenalties p = evaluatePathPenalties(g, policy, 0.0, g.allDistances());
    EXPECT_TRUE(std::isinf(p.penalty[1 * 3 + 0]));
    EXPECT_TRUE(std::isinf(p.penalty[2 * 3 + 0]));
}

TEST(PathPenalty, AnEscapeTooUnlikelyToComputeIsNoPath) {
    // From 1 towards 2 the step right has probability 1e-15, else the agent
    // walks left to 0, which returns to 1. The expected length (~1e15
    // steps) is beyond what the solve can resolve: infinite, not negative.
    const NavigationGraph g = line3();
    const auto policy = policyOf(3, 2, [](int from, int to) {
        if (to == 2 && from == 1) return std::vector<double>{1 - 1e-15, 1e-15};
        return from < to ? std::vector<double>{0, 1} : std::vector<double>{1, 0};
    });
    const PathPenalties p = evaluatePathPenalties(g, policy, 0.0, g.allDistances());
    EXPECT_TRUE(std::isinf(p.penalty[1 * 3 + 2]));
    EXPECT_TRUE(std::isinf(p.penalty[0 * 3 + 2]));
    EXPECT_FALSE(p.allReached);
    for (const double x : p.penalty) EXPECT_GE(x, 0.0);
}

TEST(PathPenalty, DistanceGroupsFollowFigure48) {
    EXPECT_EQ(distanceGroupOf(1), 0);
    EXPECT_EQ(distanceGroupOf(2), 1);
    EXPECT_EQ(distanceGroupOf(4), 2);
    EXPECT_EQ(distanceGroupOf(5), 3);
    EXPECT_EQ(distanceGroupOf(12), 4);
    EXPECT_EQ(distanceGroupOf(16), 5);
    EXPECT_EQ(distanceGroupOf(17), 6);
    EXPECT_STREQ(distanceGroups()[5].key, "13-16");
}
