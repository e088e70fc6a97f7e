#pragma once

#include "control/PendulumPolicy.h"
#include "framework/FWConnectorClass.h"

// The baseline a user would compare with: a PID controller on the angle
// error (wrapped to (-180, 180] degrees), output clamped to [-1, 1], with
// the integrator clamped too (anti-windup). Gains are per degree.
class PidController : public FWConnectorClass, public PendulumPolicy {
public:
    explicit PidController(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("PidController"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    double proportionalGain = 0.02;
    double integralGain = 0.01;
    double derivativeGain = 0.002;
    double stepSeconds = 0.05;

    double chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) override;
    void resetPolicy() override;

private:
    double integral_ = 0;
};
