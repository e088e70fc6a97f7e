#include "datasources/pendulum/PendulumDeviceWatch.h"

#include "datasources/pendulum/PendulumBaseModel.h"
#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <utility>

PendulumDeviceWatch::PendulumDeviceWatch(PendulumBaseModel& pendulum, std::string phase)
    : pendulum_(pendulum), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {
    const double step = pendulum_.stepSeconds();
    if (step > 0 && std::isfinite(step))
        startupSteps_ = std::max(1, static_cast<int>(std::ceil(startupGraceSeconds / step - 1e-9)));
    if (!pendulum_.isOperational())
        throw FWError(phase_ + " cannot start: " + pendulum_.status().toStdString(), pendulum_.errorLocation());
}

bool PendulumDeviceWatch::afterStep(int done, int total, const char* unit) {
    ++steps_;
    if (!pendulum_.isOperational()) fail(done, total, unit);
    if (pendulum_.lastStepObserved()) {
        observedOnce_ = true;
        unobservedInARow_ = 0;
        return true;
    }
    ++unobservedInARow_;
    if (observedOnce_ ? unobservedInARow_ > toleratedUnobservedSteps : unobservedInARow_ >= startupSteps_)
        fail(done, total, unit);
    return false;
}

void PendulumDeviceWatch::fail(int done, int total, const char* unit) {
    // The run ends here: no torque may stay applied by a device that might
    // come back.
    pendulum_.setMotorCommand(0);
    // Tenths of a second, written without the locale (printf's %f would
    // follow the user's decimal separator).
    const long tenths =
        std::lround(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() * 10);
    const std::string elapsed = std::to_string(tenths / 10) + "." + std::to_string(tenths % 10);
    std::string where = phase_ + " stopped at step ";
    if (unit && *unit)
        where += std::to_string(steps_) + " (" + std::to_string(done) + " of " + std::to_string(total) + " " + unit + ")";
    else
        where += std::to_string(done) + " of " + std::to_string(total);
    throw FWError(where + ", " + elapsed + " s into the phase: " + pendulum_.status().toStdString(),
                  pendulum_.errorLocation());
}
