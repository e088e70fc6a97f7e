#pragma once

#include <chrono>
#include <string>

class PendulumBaseModel;

// The one rule of when a pendulum's device is dead for a run. Exploration
// (the training-data capture) and every evaluation create one watch for
// their phase and call afterStep() after every step(); the watch throws
// FWError once the device is dead, and stops the motor first.
//
// Dead means:
//  - the pendulum is not operational (a serial pendulum that disconnected:
//    the device closed the line, an I/O error, a hang-up), at once; or
//  - more than toleratedUnobservedSteps steps in a row without an
//    observation (lastStepObserved() false: a serial pendulum marks a step
//    so only after stallTimeoutMilliseconds without a valid frame, so at the
//    defaults, 200 ms and 20 Hz steps, the run stops after about half a
//    second of silence or of nothing but garbage); or
//  - no observation at all during the first startupGraceSeconds of the
//    phase. A real board may reset when its port is opened and take a
//    second or two until its firmware streams, so the first observation of
//    a phase gets this much longer.
// A simulated pendulum observes every step and never trips the watch.
//
// The message names the phase, the step, the seconds into the phase and the
// device's status(), e.g. "evaluation of the controller stopped at step 57
// of 250, 2.9 s into the phase: no data for 401 ms from /dev/ttyACM0".
// Steps without an observation must not enter a metric: afterStep()
// returns whether the step's observation may be used.
class PendulumDeviceWatch {
public:
    static constexpr int toleratedUnobservedSteps = 5;
    static constexpr double startupGraceSeconds = 3.0;

    // `phase` as it starts a sentence: "exploration", "evaluation of the
    // controller". Throws FWError when the pendulum is not operational.
    PendulumDeviceWatch(PendulumBaseModel& pendulum, std::string phase);

    // After each step() of the phase. `done` of `total` is the phase's
    // progress in its own unit (`unit`, e.g. "data points recorded"; empty:
    // the steps themselves). Returns lastStepObserved(); throws FWError when
    // the device is dead.
    bool afterStep(int done, int total, const char* unit = "");

private:
    [[noreturn]] void fail(int done, int total, const char* unit);

    PendulumBaseModel& pendulum_;
    std::string phase_;
    std::chrono::steady_clock::time_point start_;
    int steps_ = 0;
    int unobservedInARow_ = 0;
    bool observedOnce_ = false;
    int startupSteps_ = 1;
};
