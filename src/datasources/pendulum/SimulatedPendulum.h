#pragma once

#include "datasources/pendulum/PendulumBaseModel.h"

#include <deque>
#include <random>
#include <utility>

// The simulated pendulum, the dissertation's EnergyCodingSimulatedPendulumModel
// (Fig. 2.4), as a rigid blade on a motor shaft (docs/models.md):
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
    /// @{
    double gravity = 9.81;               // m/s^2 ("gravity coefficient")
    double bladeMass = 0.1;              // kg
    double centreOfMassDistance = 0.1;   // m, shaft to the blade's centre of mass
    double inertia = 0.003;              // kg m^2 about the shaft, blade and rotor
    double motorTorque = 0.15;           // N m at command 1 ("motor coefficient")
    double motorTimeConstant = 0.01;     // s, torque lag behind the command ("time constant")
    double viscousFriction = 0.008;      // N m s/rad (bearing and motor back-EMF)
    double coulombFriction = 0.003;      // N m (brushes, gear)
    int updatesPerStep = 50;             // RK4 sub-steps per data step
    /// @}

    /// @name Imperfections of the real pendulum (§3.2.1)
    /// @{
    bool simulateLatency = false;
    double latencyMinimumSeconds = 0.02;
    double latencyMaximumSeconds = 0.08;
    bool simulateReadoutJitter = false;
    double readoutJitterSeconds = 0.005;  // observations at nominal time ± this
    bool simulateAngleResolution = false;
    double angleResolutionDegrees = 0.07;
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
    double gravityTorque() const { return bladeMass * gravity * centreOfMassDistance; }
    // ½ I θ'² + m g l (1 − cos θ), zero at rest at the bottom (J).
    double mechanicalEnergy() const;
    /// @}

    // Integrates `seconds` of motion (sub-steps of at most
    // stepSeconds() / updatesPerStep) without observing or recording: the
    // real-time emulator drives the simulation in 1 ms slices with it.
    // Throws FWError when a parameter is physically meaningless.
    void advance(double seconds);

    // Throws FWError naming the parameter when one is out of range.
    void validate() const;

private:
    void integrate(double h);
    double angularAcceleration(double thetaDegrees, double omegaDegrees) const;
    void applyDueCommands();
    void observe();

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
