// When a pendulum's device counts as dead during exploration (the rule of
// PendulumDeviceWatch, docs/serial-protocol.md): a scripted device, no real
// time. Documented thresholds: more than 5 unobserved steps in a row once
// data flowed, or no observation in the first 3 s of the phase (60 steps of
// 50 ms); a disconnection at once.
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWError.h"
#include "support/ScriptedPendulum.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

std::set<int> stepsFromTo(int first, int last) {
    std::set<int> steps;
    for (int k = first; k <= last; ++k) steps.insert(k);
    return steps;
}

std::string exploreMessage(PendulumBaseModel& pendulum, int steps) {
    try {
        pendulum.explore(steps);
    } catch (const FWError& e) {
        return e.what();
    }
    return "(no error)";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool traceHoldsAFrozenReading(const PendulumBaseModel& pendulum) {
    for (int i = 0; i < pendulum.recordedSteps(); ++i)
        if (pendulum.recorded(i, PendulumBaseModel::AngleColumn) == ScriptedPendulum::frozenMarker) return true;
    return false;
}

TEST(DeadDevice, ExplorationRidesOutAShortGapAndASlowStart) {
    ScriptedPendulum gap;
    gap.unobserved = stepsFromTo(20, 24);  // 5 in a row: tolerated
    EXPECT_EQ(gap.explore(100), 100);
    EXPECT_FALSE(traceHoldsAFrozenReading(gap));

    ScriptedPendulum slowStart;
    slowStart.unobserved = stepsFromTo(1, 59);  // streaming after 2.95 s
    EXPECT_EQ(slowStart.explore(100), 100);
    EXPECT_FALSE(traceHoldsAFrozenReading(slowStart));
}

TEST(DeadDevice, ExplorationStopsAfterTooManyUnobservedSteps) {
    ScriptedPendulum p;
    p.setExplorationChangeProbability(0.5);
    p.setMotorCommand(0.5);
    p.unobserved = stepsFromTo(20, 1000);
    const std::string m = exploreMessage(p, 100);
    // The 6th unobserved step in a row, step 25, ends it.
    EXPECT_TRUE(contains(m, "ScriptedPendulum")) << m;
    EXPECT_TRUE(contains(m, "exploration stopped at step 25 (")) << m;
    EXPECT_TRUE(contains(m, " of 100 data points recorded), ")) << m;
    EXPECT_TRUE(contains(m, " s into the phase: no data (scripted)")) << m;
    EXPECT_EQ(p.steps(), 25);
    // What was recorded before stays (steps 2..20 record the observations
    // of steps 1..19), no frozen reading among it; recording and the motor
    // are off again.
    EXPECT_EQ(p.recordedSteps(), 19);
    EXPECT_TRUE(contains(m, "(19 of 100")) << m;
    EXPECT_FALSE(traceHoldsAFrozenReading(p));
    EXPECT_FALSE(p.isRecording());
    EXPECT_EQ(p.motorCommand(), 0.0);
}

TEST(DeadDevice, ExplorationGivesASilentDeviceThreeSecondsToStart) {
    ScriptedPendulum p;
    p.unobserved = stepsFromTo(1, 1000);
    const std::string m = exploreMessage(p, 100);
    EXPECT_TRUE(contains(m, "exploration stopped at step 60 (0 of 100 data points recorded)")) << m;
    EXPECT_EQ(p.steps(), 60);
    EXPECT_EQ(p.recordedSteps(), 0);
}

TEST(DeadDevice, ExplorationStopsAtOnceWhenTheDeviceDisconnects) {
    ScriptedPendulum p;
    p.disconnectAt = 8;
    const std::string m = exploreMessage(p, 100);
    EXPECT_TRUE(contains(m, "exploration stopped at step 8 (")) << m;
    EXPECT_TRUE(contains(m, "disconnected (scripted)")) << m;
    EXPECT_EQ(p.recordedSteps(), 7);
    // A pendulum that is not operational does not start exploring.
    const std::string again = exploreMessage(p, 10);
    EXPECT_TRUE(contains(again, "exploration cannot start: disconnected (scripted)")) << again;
    EXPECT_EQ(p.recordedSteps(), 7);
}

TEST(DeadDevice, TheSimulatorIsNeverDead) {
    SimulatedPendulum p;
    EXPECT_EQ(p.explore(500), 500);
    EXPECT_EQ(p.recordedSteps(), 500);
}

}  // namespace
