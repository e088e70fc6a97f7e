#pragma once

#include "datasources/pendulum/PendulumBaseModel.h"

// The simulator the dissertation used (Fig. 2.4), under its own type name
// and with its parameters and defaults. The dissertation lists the
// parameters but not the equations; ours are a reading of the names, checked
// against the state Fig. 2.4 shows (derivation and assumptions in
// docs/models.md):
//
//   s* = motorCoefficient / speedCoefficient · v(u) − gravityCoefficient · sin θ
//   s  → s* with the time constant speedResponseSeconds, |s| ≤ speedBoundary
//   θ += speedToAngleCoefficient · timeConstant · s      per update
//   v(u) = maximumSpeedAtMc1500 · u                       (u ∈ [-1, 1], mc = 1500 u)
//
// s is the blade's speed in the simulator's own units, θ the angle in
// degrees (0 = hanging down); a data step is updatesPerStep updates. The
// fixed point s* reproduces Fig. 2.4's speed from its angle and command to
// 0.14 units; how fast the speed gets there is not in Fig. 2.4's list, so
// it is our one added parameter, speedResponseSeconds (0.011 s, estimated
// from the same state). Observations are in the units every pendulum
// reports (degrees, degrees per second, command in [-1, 1]): one speed unit
// is speedToAngleCoefficient · updatesPerStep · timeConstant / stepSeconds
// degrees per second (3.03 with the defaults).
//
// Fig. 2.4's last parameter, the speed sufficient to reach the top, is
// derived here (speedSufficientToReachTop(), read-only): the smallest speed
// at the bottom that carries the unpowered blade over the top.
class EnergyCodingSimulatedPendulumModel : public PendulumBaseModel {
public:
    explicit EnergyCodingSimulatedPendulumModel(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("EnergyCodingSimulatedPendulumModel"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Fig. 2.4's parameters
    /// The setters throw FWError naming this object and the parameter for a
    /// negative value (and for a zero where the model needs a positive one:
    /// the speed and speed-to-angle coefficients, the time constant, the
    /// speed boundary, updatesPerStep in [1, maximumUpdatesPerStep]); the
    /// pendulum stays as it was.
    /// @{
    double gravityCoefficient() const { return gravityCoefficient_; }
    void setGravityCoefficient(double value);
    double speedCoefficient() const { return speedCoefficient_; }
    void setSpeedCoefficient(double value);
    double motorCoefficient() const { return motorCoefficient_; }
    void setMotorCoefficient(double value);
    double speedToAngleCoefficient() const { return speedToAngleCoefficient_; }
    void setSpeedToAngleCoefficient(double value);
    double timeConstant() const { return timeConstant_; }
    void setTimeConstant(double value);
    int updatesPerStep() const { return updatesPerStep_; }
    void setUpdatesPerStep(int updates);
    double maximumSpeedAtMc1500() const { return maximumSpeedAtMc1500_; }
    void setMaximumSpeedAtMc1500(double value);
    double speedBoundary() const { return speedBoundary_; }
    void setSpeedBoundary(double value);
    // Not in Fig. 2.4: the time constant (s) of the speed's approach to s*;
    // 0 = at once. Must not be negative.
    double speedResponseSeconds() const { return speedResponseSeconds_; }
    void setSpeedResponseSeconds(double seconds);
    // Derived (see above), in the simulator's speed units; +infinity when
    // no speed within the speed boundary makes it.
    double speedSufficientToReachTop() const;
    /// @}

    static constexpr double maximumParameter = 1e9;
    static constexpr int maximumUpdatesPerStep = 100000;

    /// @name PendulumBaseModel
    /// @{
    void setMotorCommand(double command) override;
    double motorCommand() const override { return command_; }
    void step() override;
    Observation currentObservation() const override;
    bool restartAtRest() override;
    /// @}

    /// @name The state
    /// @{
    double angleDegrees() const { return theta_; }  // [0, 360)
    double speedUnits() const { return speed_; }     // the simulator's own units
    // Degrees per second per speed unit at the current data step.
    double degreesPerSecondPerSpeedUnit() const;
    // Sets the state (speed in the simulator's units, clamped to the speed
    // boundary); throws FWError for a value that is not finite.
    void setState(double angleDegrees, double speedUnits);
    /// @}

private:
    void update(double responseFactor);
    // The fraction of s − s* an update keeps: exp(−update / response time).
    double responseFactor() const;
    void setCoefficient(double& member, const char* parameter, const std::string& what, double value,
                        double lowest);

    double gravityCoefficient_ = 20;
    double speedCoefficient_ = 10.1;
    double motorCoefficient_ = 10.01;
    double speedToAngleCoefficient_ = 20.178;
    double timeConstant_ = 0.0003;
    int updatesPerStep_ = 25;
    double maximumSpeedAtMc1500_ = 100;
    double speedBoundary_ = 100;
    double speedResponseSeconds_ = 0.011;
    double theta_ = 0;  // degrees, [0, 360)
    double speed_ = 0;  // speed units
    double command_ = 0;
};
