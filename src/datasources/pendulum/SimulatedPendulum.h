#pragma once

#include "datasources/pendulum/PendulumBaseModel.h"

#include <deque>
#include <random>
#include <utility>

// The simulated pendulum as a rigid blade on a motor shaft (docs/models.md;
// the dissertation's own simulator, with its parameters, is
// EnergyCodingSimulatedPendulumModel):
//
//   I θ'' = τ_max u − m g l sin θ − b θ' − c tanh(θ' / ε)
//   τ_m u' = M_applied − u
//
// θ the blade angle from the bottom (rad), u the motor's torque fraction,
// which follows the applied command M with the motor's time constant τ_m.
// The Coulomb term's sign(θ') is smoothed by tanh with ε = 0.05 rad/s so it
// does not chatter at rest. Each data step is integrated with
// updatesPerStep classical Runge-Kutta (RK4) sub-steps; u is advanced
// exactly (exponential decay) per sub-step, so a small τ_m stays stable.
//
// The defaults make τ_max = 0.15 N m > m g l = 0.098 N m: the motor holds
// the blade at any angle (the controller of §3.2.5 reaches arbitrary
// targets), and consequently full torque also lifts it over the top from
// rest without swinging. gravity is the knob for the high-gravity variant of
// experiment (f): at 1.6 x 9.81 the motor can no longer hold it horizontal.
//
// The real pendulum's imperfections (§3.2.1) are options, each seeded by
// noiseSeed: a command takes effect 20–80 ms after setMotorCommand (uniform,
// commands never overtake each other); each observation is taken ±5 ms
// (uniform) around its nominal time; the observed angle is quantised to
// 0.07°.
class SimulatedPendulum : public PendulumBaseModel {
public:
    explicit SimulatedPendulum(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("SimulatedPendulum"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Physical parameters (SI units)
    /// The setters throw FWError naming this object and the parameter for a
    /// value that is physically meaningless (the pendulum stays as it was):
    /// mass, distance and inertia must be positive, the others must not be
    /// negative; all at most maximumParameter.
    /// @{
    double gravity() const { return gravity_; }  // m/s^2 ("gravity coefficient")
    void setGravity(double metresPerSecondSquared);
    double bladeMass() const { return bladeMass_; }  // kg
    void setBladeMass(double kilograms);
    // m, shaft to the blade's centre of mass
    double centreOfMassDistance() const { return centreOfMassDistance_; }
    void setCentreOfMassDistance(double metres);
    double inertia() const { return inertia_; }  // kg m^2 about the shaft, blade and rotor
    void setInertia(double kilogramSquareMetres);
    double motorTorque() const { return motorTorque_; }  // N m at command 1 ("motor coefficient")
    void setMotorTorque(double newtonMetres);
    // s, torque lag behind the command ("time constant"); 0 = none
    double motorTimeConstant() const { return motorTimeConstant_; }
    void setMotorTimeConstant(double seconds);
    double viscousFriction() const { return viscousFriction_; }  // N m s/rad (bearing and motor back-EMF)
    void setViscousFriction(double newtonMetreSecondsPerRadian);
    double coulombFriction() const { return coulombFriction_; }  // N m (brushes, gear)
    void setCoulombFriction(double newtonMetres);
    // RK4 sub-steps per data step, in [1, maximumUpdatesPerStep].
    int updatesPerStep() const { return updatesPerStep_; }
    void setUpdatesPerStep(int updates);
    /// @}

    static constexpr double maximumParameter = 1e12;
    static constexpr int maximumUpdatesPerStep = 100000;

    /// @name Imperfections of the real pendulum (§3.2.1)
    /// Setters as above.
    /// @{
    bool simulateLatency() const { return simulateLatency_; }
    void setSimulateLatency(bool on);
    double latencyMinimumSeconds() const { return latencyMinimumSeconds_; }
    double latencyMaximumSeconds() const { return latencyMaximumSeconds_; }
    // 0 <= minimum <= maximum.
    void setLatencyRange(double minimumSeconds, double maximumSeconds);
    bool simulateReadoutJitter() const { return simulateReadoutJitter_; }
    void setSimulateReadoutJitter(bool on);
    // Observations at nominal time ± this; in [0, half a data step).
    double readoutJitterSeconds() const { return readoutJitterSeconds_; }
    void setReadoutJitterSeconds(double seconds);
    bool simulateAngleResolution() const { return simulateAngleResolution_; }
    void setSimulateAngleResolution(bool on);
    // Positive.
    double angleResolutionDegrees() const { return angleResolutionDegrees_; }
    void setAngleResolutionDegrees(double degrees);
    qint64 noiseSeed() const { return noiseSeed_; }
    // Restarts the random sequences of latency and jitter.
    void setNoiseSeed(qint64 seed);
    /// @}

    /// @name PendulumBaseModel
    /// @{
    void setMotorCommand(double command) override;
    double motorCommand() const override { return commanded_; }
    void step() override;
    // The last observation, with the current motor command.
    Observation currentObservation() const override;
    bool restartAtRest() override;
    /// @}

    /// @name The true state (not what an observer sees)
    /// @{
    double angleDegrees() const;  // [0, 360)
    double speedDegreesPerSecond() const;
    // Sets the state and observes it at once (no jitter); drops pending
    // latency-delayed commands.
    void setState(double angleDegrees, double speedDegreesPerSecond);
    // The command the motor currently receives (after the latency).
    double appliedMotorCommand() const { return applied_; }
    // The torque fraction u the motor currently produces (after its lag).
    double motorTorqueFraction() const { return torqueFraction_; }
    double simulatedSeconds() const { return clock_; }
    // m g l, the largest gravity torque (N m).
    double gravityTorque() const { return bladeMass_ * gravity_ * centreOfMassDistance_; }
    // ½ I θ'² + m g l (1 − cos θ), zero at rest at the bottom (J).
    double mechanicalEnergy() const;
    /// @}

    // Integrates `seconds` of motion (sub-steps of at most
    // stepSeconds() / updatesPerStep) without observing or recording: the
    // real-time emulator drives the simulation in 1 ms slices with it.
    // Throws FWError as validate() does.
    void advance(double seconds);

    // The one check the setters cannot make once and for all: the readout
    // jitter must stay below half a data step, and the data step may change
    // after the jitter was set (DataModel::setStepSeconds). Throws FWError
    // naming the parameter.
    void validate() const;

private:
    void integrate(double h);
    double angularAcceleration(double thetaDegrees, double omegaDegrees) const;
    void applyDueCommands();
    void observe();
    void setParameter(double& member, double value);
    void setParameter(bool& member, bool value);

    double gravity_ = 9.81;
    double bladeMass_ = 0.1;
    double centreOfMassDistance_ = 0.1;
    double inertia_ = 0.003;
    double motorTorque_ = 0.15;
    double motorTimeConstant_ = 0.01;
    double viscousFriction_ = 0.008;
    double coulombFriction_ = 0.003;
    int updatesPerStep_ = 50;
    bool simulateLatency_ = false;
    double latencyMinimumSeconds_ = 0.02;
    double latencyMaximumSeconds_ = 0.08;
    bool simulateReadoutJitter_ = false;
    double readoutJitterSeconds_ = 0.005;
    bool simulateAngleResolution_ = false;
    double angleResolutionDegrees_ = 0.07;
    double theta_ = 0;  // degrees, wrapped to [0, 360)
    double omega_ = 0;  // degrees per second
    double commanded_ = 0;
    double applied_ = 0;
    double torqueFraction_ = 0;
    double clock_ = 0;                 // simulated seconds
    double lastNominalObservation_ = 0;  // the nominal (unjittered) time of observation_
    Observation observation_;
    std::deque<std::pair<double, double>> pendingCommands_;  // (effect time, command)
    qint64 noiseSeed_ = 1;
    std::mt19937_64 noiseRandom_{1};
};
