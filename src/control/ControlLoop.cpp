#include "control/ControlLoop.h"

#include "control/PendulumPolicy.h"
#include "datasources/pendulum/PendulumBaseModel.h"
#include "framework/FWError.h"

ControlLoop::ControlLoop(PendulumPolicy& policy, PendulumBaseModel& pendulum) : policy_(&policy), pendulum_(pendulum) {}

ControlLoop::ControlLoop(PendulumBaseModel& pendulum) : policy_(nullptr), pendulum_(pendulum) {}

ControlLoop::~ControlLoop() { stop(); }

void ControlLoop::start(std::chrono::microseconds period) {
    if (running_.load()) return;
    if (thread_.joinable()) thread_.join();  // a loop that ended on an error
    stopRequested_.store(false);
    running_.store(true);
    {
        const std::lock_guard<std::mutex> lock(stateMutex_);
        state_.running = true;
        state_.error.clear();
    }
    thread_ = std::thread([this, period] { run(period); });
}

void ControlLoop::stop() {
    stopRequested_.store(true);
    if (thread_.joinable()) thread_.join();
    running_.store(false);
    const std::lock_guard<std::mutex> lock(stateMutex_);
    state_.running = false;
}

void ControlLoop::run(std::chrono::microseconds period) {
    using Clock = std::chrono::steady_clock;
    Clock::time_point due = Clock::now();
    long long done = 0;
    while (!stopRequested_.load() && (stepLimit_ <= 0 || done < stepLimit_)) {
        try {
            step();
            ++done;
        } catch (const std::exception& e) {  // FWError included
            const std::lock_guard<std::mutex> lock(stateMutex_);
            state_.error = e.what();
            state_.running = false;
            running_.store(false);
            return;
        }
        // The loop's own clock: one step per period. A step that overran
        // (a slow inference) is not made up for by a burst of steps.
        if (period.count() <= 0) {
            std::this_thread::yield();  // unpaced: let the GUI thread take the model lock
            continue;
        }
        due += period;
        const Clock::time_point now = Clock::now();
        if (due < now) due = now;
        std::this_thread::sleep_until(due);
    }
    const std::lock_guard<std::mutex> lock(stateMutex_);
    state_.running = false;
    running_.store(false);
}

void ControlLoop::stepOnce() { step(); }

void ControlLoop::step() {
    PendulumBaseModel::Observation after;
    double command = 0;
    {
        const std::lock_guard<std::mutex> model(FWModelLock::mutex());
        const FWDeferredChanges::Scope defer(changes_);
        if (policy_) {
            command = policy_->chooseCommand(pendulum_.currentObservation(), target_.load());
            pendulum_.setMotorCommand(command);
            pendulum_.step();
        } else {
            pendulum_.explore(1);
            command = pendulum_.motorCommand();
        }
        pendulum_.contentsChanged();  // its recording grew: views follow (deferred to the GUI thread)
        after = pendulum_.currentObservation();
    }
    const std::lock_guard<std::mutex> lock(stateMutex_);
    state_.angleDegrees = after.angleDegrees;
    state_.speedDegreesPerSecond = after.speedDegreesPerSecond;
    state_.motorCommand = command;
    ++state_.steps;
}

ControlLoop::State ControlLoop::state() const {
    const std::lock_guard<std::mutex> lock(stateMutex_);
    return state_;
}
