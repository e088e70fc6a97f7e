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

    /// @name Parameters
    /// The setters throw FWError naming this object and the parameter for a
    /// value outside the range given; the controller stays as it was.
    /// @{
    // Per degree (derivative: per degree per second), in [0, maximumGain].
    double proportionalGain() const { return proportionalGain_; }
    void setProportionalGain(double gain);
    double integralGain() const { return integralGain_; }
    void setIntegralGain(double gain);
    double derivativeGain() const { return derivativeGain_; }
    void setDerivativeGain(double gain);
    // The integrator's time step, in [minimumStepSeconds, maximumStepSeconds].
    double stepSeconds() const { return stepSeconds_; }
    void setStepSeconds(double seconds);
    /// @}

    static constexpr double maximumGain = 100;
    static constexpr double minimumStepSeconds = 1e-4;
    static constexpr double maximumStepSeconds = 10;

    double chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) override;
    void resetPolicy() override;

private:
    void setGain(double& member, const char* parameter, double gain);

    double proportionalGain_ = 0.02;
    double integralGain_ = 0.01;
    double derivativeGain_ = 0.002;
    double stepSeconds_ = 0.05;
    double integral_ = 0;
};
