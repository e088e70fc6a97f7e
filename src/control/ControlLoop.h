#pragma once

#include "framework/FWDeferredChanges.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>

class PendulumBaseModel;
class PendulumPolicy;

// The live closed loop, headless: every data step the policy (the factor-
// graph PendulumController, or PID) chooses a command for the pendulum's
// current observation and the target, the command is applied and the
// pendulum steps. It runs on its own thread with its own clock (a
// steady-clock deadline per step), so a serial pendulum's wait for its next
// frame never blocks the GUI thread.
//
// While it runs the loop thread owns the pendulum, the policy and what the
// policy uses (the caller marks them busy so that the editor cannot change
// or delete them): each step runs under FWModelLock, and their change
// notifications are deferred (FWDeferredChanges) until the GUI thread takes
// them (takeChanges). Views show state(), a copy made after every step.
class ControlLoop {
public:
    struct State {
        double angleDegrees = 0;
        double speedDegreesPerSecond = 0;
        double motorCommand = 0;
        long long steps = 0;  // done by this loop
        bool running = false;
        std::string error;  // why the loop stopped (empty: it did not fail)
    };

    ControlLoop(PendulumPolicy& policy, PendulumBaseModel& pendulum);
    // The exploration of §3.2.2 instead of a policy: every step records one
    // data point with the pendulum's exploration function
    // (PendulumBaseModel::explore), whatever its recording switch says.
    explicit ControlLoop(PendulumBaseModel& pendulum);
    ~ControlLoop();  // stops and joins
    ControlLoop(const ControlLoop&) = delete;
    ControlLoop& operator=(const ControlLoop&) = delete;

    bool isExploring() const { return policy_ == nullptr; }
    // The loop ends by itself after this many steps (0, the default: runs
    // until stopped). Set before start().
    void setStepLimit(long long steps) { stepLimit_ = steps; }
    long long stepLimit() const { return stepLimit_; }

    void setTargetDegrees(double degrees) { target_.store(degrees); }
    double targetDegrees() const { return target_.load(); }

    // Starts the thread; one step per `period` (the pendulum's data step;
    // zero: as fast as the steps go, for a simulation).
    void start(std::chrono::microseconds period);
    // Asks the thread to stop after its step and joins it.
    void stop();
    // Asks the thread to stop after its step and returns at once;
    // state().running turns false when it has.
    void requestStop() { stopRequested_.store(true); }
    bool isRunning() const { return running_.load(); }

    // One step on the calling thread (no thread; tests and scripts).
    // Throws FWError as the policy or the pendulum do.
    void stepOnce();

    State state() const;
    // The objects whose notifications were deferred since the last call
    // (GUI thread: call contentsChanged on each, under FWModelLock).
    FWDeferredChanges& changes() { return changes_; }

private:
    void run(std::chrono::microseconds period);
    void step();  // under FWModelLock, deferring notifications

    PendulumPolicy* policy_;  // null: exploring
    PendulumBaseModel& pendulum_;
    std::atomic<double> target_{180.0};
    std::atomic<bool> stopRequested_{false};
    std::atomic<bool> running_{false};
    long long stepLimit_ = 0;
    std::thread thread_;
    FWDeferredChanges changes_;
    mutable std::mutex stateMutex_;
    State state_;
};
