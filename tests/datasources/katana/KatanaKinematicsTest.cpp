// KNI's direct kinematics of the 6M180, the encoder conversion and the
// collision filter, checked against poses whose answer follows from the
// geometry alone.
#include "datasources/katana/KatanaKinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {
constexpr double pi = 3.14159265358979323846;

TEST(KatanaKinematics, StraightUpReachesTheSumOfTheSegments) {
    // θ2 = 90°, θ3 = θ4 = 180°: every segment vertical.
    const katana::Point tip = katana::tipPosition({1.0, pi / 2, pi, pi});
    EXPECT_NEAR(tip.x, 0, 1e-9);
    EXPECT_NEAR(tip.y, 0, 1e-9);
    EXPECT_NEAR(tip.z, 190 + 139 + 302.8, 1e-9);
}

TEST(KatanaKinematics, AHorizontalArmPointsAlongTheBaseAngle) {
    // θ2 = 180° tilts the upper arm by a2 = 90° (horizontal); the rest in line.
    const double theta1 = 0.7;
    const katana::ArmPoints p = katana::armPoints({theta1, pi, pi, pi});
    EXPECT_NEAR(p.elbow.z, 0, 1e-9);
    EXPECT_NEAR(std::hypot(p.elbow.x, p.elbow.y), 190, 1e-9);
    EXPECT_NEAR(std::atan2(p.tcp.y, p.tcp.x), theta1, 1e-12);
    EXPECT_NEAR(std::hypot(p.tcp.x, p.tcp.y), katana::reach, 1e-9);
}

TEST(KatanaKinematics, TheTcpStaysWithinReachAndTheSegmentsKeepTheirLengths) {
    std::mt19937_64 random(3);
    for (int k = 0; k < 1000; ++k) {
        katana::JointAngles q{};
        for (int j = 0; j < katana::jointCount; ++j) {
            const katana::JointSpec& s = katana::joints()[j];
            q[j] = std::uniform_real_distribution<double>(s.minimum, s.maximum)(random);
        }
        const katana::ArmPoints p = katana::armPoints(q);
        EXPECT_NEAR(katana::distance(p.shoulder, p.elbow), katana::upperArmLength, 1e-9);
        EXPECT_NEAR(katana::distance(p.elbow, p.wrist), katana::forearmLength, 1e-9);
        EXPECT_NEAR(katana::distance(p.wrist, p.tcp), katana::wristToTcpLength, 1e-9);
        EXPECT_LE(katana::distance(p.shoulder, p.tcp), katana::reach + 1e-9);
    }
}

TEST(KatanaKinematics, EncodersRoundTripAndResolveOneCount) {
    for (int j = 0; j < katana::jointCount; ++j) {
        const katana::JointSpec& s = katana::joints()[j];
        EXPECT_EQ(katana::encoderOf(j, s.angleOffset), s.encoderOffset) << s.name;
        for (double a : {s.minimum, (s.minimum + s.maximum) / 2, s.maximum}) {
            const int e = katana::encoderOf(j, a);
            EXPECT_LE(std::abs(katana::angleOfEncoder(j, e) - a), pi / s.encodersPerCycle + 1e-12) << s.name;
            // Every encoder value of the range fits the 16 bits of the wire.
            EXPECT_GE(e, -32768) << s.name;
            EXPECT_LE(e, 32767) << s.name;
        }
        // One count is 2π / encodersPerCycle.
        EXPECT_NEAR(std::abs(katana::angleOfEncoder(j, 1) - katana::angleOfEncoder(j, 0)),
                    2 * pi / s.encodersPerCycle, 1e-12);
    }
}

TEST(KatanaKinematics, TheFilterStopsTheTableTheBaseAndFolding) {
    const katana::CollisionLimits limits;
    EXPECT_TRUE(katana::isSafe(katana::homePose(), limits)) << katana::collisionOf(katana::homePose(), limits);
    EXPECT_TRUE(katana::isSafe({1.0, pi / 2, pi, pi}, limits));
    // Upper arm and forearm horizontal (backwards), the gripper pointing
    // down: the TCP ends 300 mm below the shoulder, 100 mm into the table.
    const katana::JointAngles intoTable{1.0, 0.0, pi, 4.57};
    const std::string why = katana::collisionOf(intoTable, limits);
    EXPECT_NE(why.find("above the table"), std::string::npos) << why;
    // Upper arm up, forearm forward and down, the gripper turned back
    // through the upper arm.
    const katana::JointAngles folded{1.0, pi / 2, 5.19, 1.2};
    EXPECT_FALSE(katana::isSafe(folded, limits)) << katana::collisionOf(folded, limits);
}

TEST(KatanaKinematics, ThePathIsSafeUpToTheFirstCollision) {
    const katana::CollisionLimits limits;
    const katana::JointAngles up{1.0, pi / 2, pi, pi};
    const katana::JointAngles down{1.0, 0.0, pi, 4.57};
    const double t = katana::safeFractionOfPath(up, down, limits);
    EXPECT_GT(t, 0);
    EXPECT_LT(t, 1);
    EXPECT_TRUE(katana::isSafe(katana::interpolate(up, down, t), limits));
    EXPECT_FALSE(katana::isSafe(katana::interpolate(up, down, std::min(1.0, t + 0.01)), limits));
    EXPECT_EQ(katana::safeFractionOfPath(up, up, limits), 1);
    // From inside the table the arm may rise out of it, but not go deeper.
    EXPECT_GT(katana::collisionDepth(down, limits), 50);
    EXPECT_EQ(katana::collisionDepth(up, limits), 0);
    EXPECT_EQ(katana::safeFractionOfPath(down, up, limits), 1);
    const katana::JointAngles deeper{1.0, 0.0, pi - 0.5, 4.21};  // wrist and gripper lower still
    EXPECT_GT(katana::collisionDepth(deeper, limits), katana::collisionDepth(down, limits));
    EXPECT_EQ(katana::safeFractionOfPath(down, deeper, limits), 0);
}

TEST(KatanaKinematics, AnArmJustPastTheBoundaryIsNotTrappedThere) {
    // The last safe sample of a path into the table, then a step past it
    // (what the encoders' rounding can do): moves that lead back out are
    // allowed, so the arm cannot be stuck where every move is refused.
    const katana::CollisionLimits limits;
    const katana::JointAngles up{1.0, pi / 2, pi, pi};
    const katana::JointAngles down{1.0, 0.0, pi, 4.57};
    const double t = katana::safeFractionOfPath(up, down, limits);
    double u = t;
    while (u < 1 && katana::collisionDepth(katana::interpolate(up, down, u), limits) == 0) u += 1e-4;
    const katana::JointAngles past = katana::interpolate(up, down, u);
    ASSERT_GT(katana::collisionDepth(past, limits), 0);
    EXPECT_GT(katana::safeFractionOfPath(past, up, limits), 0.99);
    EXPECT_EQ(katana::safeFractionOfPath(past, down, limits), 0);
}

TEST(KatanaKinematics, LinearMovesAreLimitedByTheSlowestJoint) {
    katana::JointAngles from = katana::homePose(), to = from;
    to[1] += 1.0;  // A2: 1.191 rad/s
    to[0] += 1.0;  // A1: 2.209 rad/s
    const double expected = 1.0 / katana::joints()[1].maximumSpeed;
    EXPECT_NEAR(katana::linearMoveSeconds(from, to), expected, 1e-12);
    EXPECT_NEAR(katana::linearMoveSeconds(from, to, 0.5), 2 * expected, 1e-12);
    EXPECT_NEAR(katana::joints()[1].maximumSpeed, 1.191, 1e-3);
    EXPECT_NEAR(katana::joints()[0].maximumSpeed, 2.209, 1e-3);
}

}  // namespace
