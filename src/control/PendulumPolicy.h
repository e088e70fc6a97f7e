#pragma once

#include "datasources/pendulum/PendulumBaseModel.h"

// Anything that chooses a motor command for a pendulum every data step:
// the factor-graph controller and the PID baseline, so that the evaluation
// protocol runs both the same way.
class PendulumPolicy {
public:
    virtual ~PendulumPolicy() = default;
    // The motor command in [-1, 1] for the current observation and target.
    virtual double chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) = 0;
    // Forgets internal state (integrators, filters) before a new run.
    virtual void resetPolicy() {}
};

// The signed difference a - b of two angles in degrees, in (-180, 180].
double angleDifferenceDegrees(double a, double b);
