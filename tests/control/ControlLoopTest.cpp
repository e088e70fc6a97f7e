// The headless live loop: its steps, its thread, its deferred notifications
// and how it stops.
#include "control/ControlLoop.h"

#include "control/PendulumPolicy.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSerializableObserver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace {

// Pushes one way, then the other; remembers the thread it was asked on.
class AlternatingPolicy : public PendulumPolicy {
public:
    double chooseCommand(const PendulumBaseModel::Observation&, double) override {
        thread = std::this_thread::get_id();
        if (failAfter >= 0 && calls >= failAfter) throw FWError("the policy has no answer");
        return (calls++ % 2 == 0) ? 0.5 : -0.25;
    }
    std::atomic<int> calls{0};
    int failAfter = -1;
    std::thread::id thread;
};

class ThreadRecorder : public FWSerializableObserver {
public:
    void serializableChanged(FWSerializable*) override { threads.push_back(std::this_thread::get_id()); }
    std::vector<std::thread::id> threads;
};

// Waits (bounded) for a condition another thread makes true.
template <class Condition>
bool eventually(Condition condition) {
    for (int i = 0; i < 5000 && !condition(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return condition();
}

TEST(ControlLoop, AStepAppliesThePolicysCommandAndStepsThePendulum) {
    FWRoot root;
    auto* driven = new SimulatedPendulum(QStringLiteral("driven"), &root);
    auto* manual = new SimulatedPendulum(QStringLiteral("manual"), &root);
    AlternatingPolicy policy;
    ControlLoop loop(policy, *driven);
    for (int k = 0; k < 5; ++k) {
        loop.stepOnce();
        manual->setMotorCommand(k % 2 == 0 ? 0.5 : -0.25);
        manual->step();
    }
    EXPECT_EQ(driven->angleDegrees(), manual->angleDegrees());
    EXPECT_EQ(loop.state().steps, 5);
    EXPECT_EQ(loop.state().motorCommand, 0.5);
    EXPECT_EQ(loop.state().angleDegrees, driven->currentObservation().angleDegrees);
}

TEST(ControlLoop, RunsOnItsOwnThreadAndDefersNotifications) {
    FWRoot root;
    auto* pendulum = new SimulatedPendulum(QStringLiteral("p"), &root);
    pendulum->setRecording(true);
    ThreadRecorder recorder;
    pendulum->addObserver(&recorder);
    AlternatingPolicy policy;
    ControlLoop loop(policy, *pendulum);
    loop.start(std::chrono::microseconds(1000));
    EXPECT_TRUE(loop.isRunning());
    ASSERT_TRUE(eventually([&] { return loop.state().steps >= 5; }));
    loop.stop();
    EXPECT_FALSE(loop.isRunning());
    EXPECT_NE(policy.thread, std::this_thread::get_id());
    // No observer heard of the loop's changes on the loop thread ...
    for (std::thread::id t : recorder.threads) EXPECT_EQ(t, std::this_thread::get_id());
    // ... they wait for the GUI thread, once per object.
    const std::vector<FWSerializable*> changed = loop.changes().take();
    ASSERT_FALSE(changed.empty());
    EXPECT_NE(std::find(changed.begin(), changed.end(), pendulum), changed.end());
    EXPECT_TRUE(loop.changes().take().empty());
    EXPECT_EQ(pendulum->recordedSteps(), static_cast<int>(loop.state().steps));
    pendulum->removeObserver(&recorder);
}

TEST(ControlLoop, ARequestedStopReturnsAtOnceAndTheLoopEndsAfterItsStep) {
    FWRoot root;
    auto* pendulum = new SimulatedPendulum(QStringLiteral("p"), &root);
    AlternatingPolicy policy;
    ControlLoop loop(policy, *pendulum);
    loop.start(std::chrono::microseconds(1000));
    ASSERT_TRUE(eventually([&] { return loop.state().steps >= 2; }));
    loop.requestStop();
    ASSERT_TRUE(eventually([&] { return !loop.state().running; }));
    EXPECT_FALSE(loop.isRunning());
    const long long steps = loop.state().steps;
    loop.stop();  // joins an ended thread
    EXPECT_EQ(loop.state().steps, steps);
    EXPECT_TRUE(loop.state().error.empty());
}

TEST(ControlLoop, AnErrorStopsTheLoopAndIsKept) {
    FWRoot root;
    auto* pendulum = new SimulatedPendulum(QStringLiteral("p"), &root);
    AlternatingPolicy policy;
    policy.failAfter = 3;
    ControlLoop loop(policy, *pendulum);
    loop.start(std::chrono::microseconds(1000));
    ASSERT_TRUE(eventually([&] { return !loop.isRunning(); }));
    const ControlLoop::State s = loop.state();
    EXPECT_FALSE(s.running);
    EXPECT_EQ(s.steps, 3);
    EXPECT_NE(s.error.find("the policy has no answer"), std::string::npos) << s.error;
    loop.stop();  // joins the finished thread; a second stop is harmless
    loop.stop();
}

}  // namespace
