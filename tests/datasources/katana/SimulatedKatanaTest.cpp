// The simulated arm: linear moves at the speed limits, encoder rounding,
// the collision filter on every move, recording and the reaching-movement
// generator, validation of recorded traces, saving and loading.
#include "datasources/DataVariable.h"
#include "datasources/katana/SimulatedKatana.h"
#include "framework/FWParameterTree.h"
#include "framework/FWRoot.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
constexpr double pi = 3.14159265358979323846;

TEST(SimulatedKatana, MovesLinearlyAndArrivesTogether) {
    SimulatedKatana arm;
    arm.setSimulateEncoderResolution(false);
    const katana::JointAngles from = arm.jointAngles();
    katana::JointAngles to = from;
    to[0] += 0.4;
    to[1] += 0.2;
    ASSERT_TRUE(arm.moveTo(to));
    const double seconds = katana::linearMoveSeconds(from, to);
    arm.step();  // 40 ms
    const katana::JointAngles mid = arm.jointAngles();
    // Both joints covered the same fraction of their way.
    const double f0 = (mid[0] - from[0]) / 0.4, f1 = (mid[1] - from[1]) / 0.2;
    EXPECT_NEAR(f0, f1, 1e-12);
    EXPECT_NEAR(f0, 0.04 / seconds, 1e-12);
    while (arm.isMoving()) arm.step();
    EXPECT_LE(katana::largestChange(arm.jointAngles(), to), 1e-12);
    EXPECT_NEAR(arm.elapsedSeconds(), std::ceil(seconds / 0.04) * 0.04, 1e-9);
}

TEST(SimulatedKatana, ObservesThroughTheEncoders) {
    SimulatedKatana arm;
    katana::JointAngles q = katana::homePose();
    q[2] += 1e-5;  // a fraction of a count
    arm.setPose(q);
    for (int j = 0; j < katana::jointCount; ++j)
        EXPECT_EQ(arm.jointAngles()[j], katana::quantised(j, arm.trueAngles()[j]));
    EXPECT_NE(arm.jointAngles()[2], arm.trueAngles()[2]);
}

TEST(SimulatedKatana, TheFilterShortensAMoveIntoTheTable) {
    SimulatedKatana arm;
    arm.setPose({1.0, pi / 2, pi, pi});
    EXPECT_FALSE(arm.moveTo({1.0, 0.0, pi, 4.57}));
    EXPECT_TRUE(arm.lastMoveStopped());
    EXPECT_TRUE(arm.lastStopReason().contains("table")) << arm.lastStopReason().toStdString();
    for (int k = 0; k < 200 && arm.isMoving(); ++k) arm.step();
    EXPECT_FALSE(arm.isMoving());
    EXPECT_TRUE(arm.isSafe(arm.trueAngles()));
    // The next, harmless move clears the mark.
    EXPECT_TRUE(arm.moveTo(katana::homePose()));
    EXPECT_FALSE(arm.lastMoveStopped());
}

TEST(SimulatedKatana, TargetsAreClampedIntoTheJointRanges) {
    SimulatedKatana arm;
    katana::JointAngles wild = katana::homePose();
    wild[0] = 100;
    arm.moveTo(wild);
    EXPECT_EQ(arm.targetAngles()[0], katana::joints()[0].maximum);
    wild[1] = std::nan("");
    EXPECT_NE(messageOf([&] { arm.moveTo(wild); }).find("A2 is not a number"), std::string::npos);
}

TEST(SimulatedKatana, RecordsReachingMovementsFromASeed) {
    SimulatedKatana a, b;
    EXPECT_EQ(a.recordReachingMovements(2000, 7), 2000);
    EXPECT_EQ(b.recordReachingMovements(2000, 7), 2000);
    EXPECT_EQ(a.trace(), b.trace());
    EXPECT_FALSE(a.isRecording());
    a.validateTrace();
    // Every recorded configuration is collision-free and its X, Y, Z are
    // KNI's formulas of its angles; the arm really moves.
    double travelled = 0;
    for (int k = 0; k < a.recordedSteps(); ++k) {
        const katana::JointAngles q = a.recordedAngles(k);
        EXPECT_TRUE(a.isSafe(q)) << "step " << k;
        const katana::Point tip = katana::tipPosition(q), recorded = a.recordedTip(k);
        EXPECT_NEAR(katana::distance(tip, recorded), 0, 1e-9);
        if (k > 0) travelled += katana::distance(recorded, a.recordedTip(k - 1));
    }
    // One move covers at most about π · reach (2 m) of tip path: 10 m are
    // many moves, not one.
    EXPECT_GT(travelled, 10.0 * 1000);
    SimulatedKatana c;
    c.recordReachingMovements(2000, 8);
    EXPECT_NE(a.trace(), c.trace());
}

TEST(SimulatedKatana, ATraceWithAnAngleOutsideItsRangeIsRefusedNamingTheStep) {
    SimulatedKatana arm;
    arm.setRecording(true);
    arm.step();
    arm.step();
    std::vector<double> row(arm.trace().begin(), arm.trace().begin() + 11);
    row[1] = 3.0;  // A2 beyond 2.169
    arm.appendDataPoint(row);
    const std::string m = messageOf([&] { arm.validateTrace(); });
    EXPECT_NE(m.find("recorded step 2: angle A2 = 3 rad lies outside"), std::string::npos) << m;
    row[1] = std::nan("");
    EXPECT_NE(messageOf([&] { arm.appendDataPoint(row); }), "(no error)");
}

TEST(SimulatedKatana, StandardVariablesCoverTheWorkspaceAndTheJointRanges) {
    SimulatedKatana arm;
    const auto vars = arm.createStandardVariables(10);
    ASSERT_EQ(vars.size(), 7u);
    EXPECT_EQ(vars[0]->name(), "X");
    EXPECT_EQ(vars[2]->minimum(), -katana::basePlateDepth + arm.collisionLimits().tableMargin);
    EXPECT_EQ(vars[3]->minimum(), katana::joints()[0].minimum);
    EXPECT_EQ(vars[6]->maximum(), katana::joints()[3].maximum);
    for (DataVariable* v : vars) EXPECT_EQ(v->states(), 10);
    EXPECT_NE(messageOf([&] { arm.createStandardVariables(1); }), "(no error)");
}

TEST(SimulatedKatana, AParameterEditDoesNotStopAMove) {
    FWRoot root;
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    katana::JointAngles to = arm->jointAngles();
    to[0] += 0.5;
    arm->moveTo(to);
    arm->step();
    ASSERT_TRUE(arm->isMoving());
    // What the properties window does: load one changed parameter.
    FWTreeLoadingArchive edit(QStringLiteral("KatanaBaseModel"), QStringLiteral("recording"), true);
    arm->serializeParameters(edit);
    EXPECT_TRUE(arm->isRecording());
    EXPECT_TRUE(arm->isMoving());
}

TEST(SimulatedKatana, SavesAndLoadsItsPoseParametersAndTrace) {
    FWRoot root;
    auto* arm = new SimulatedKatana(QStringLiteral("arm"), &root);
    arm->setSpeedFraction(0.5);
    arm->setTableMargin(40);
    arm->recordReachingMovements(50, 1);
    auto loaded = roundTrip(root);
    auto* back = dynamic_cast<SimulatedKatana*>(loaded->findByName(QStringLiteral("arm")));
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(back->speedFraction(), 0.5);
    EXPECT_EQ(back->collisionLimits().tableMargin, 40);
    EXPECT_EQ(back->trace(), arm->trace());
    EXPECT_LE(katana::largestChange(back->trueAngles(), arm->trueAngles()), 1e-9);
    EXPECT_NE(messageOf([&] { arm->setSpeedFraction(0); }).find("speedFraction"), std::string::npos);
    EXPECT_NE(messageOf([&] { arm->setTableMargin(-1); }).find("tableMargin"), std::string::npos);
}

}  // namespace
