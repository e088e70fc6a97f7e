#pragma once

#include "datasources/DataModel.h"
#include "datasources/ExplorableSource.h"

#include <QString>
#include <QStringList>

#include <random>
#include <vector>

// The common part of every pendulum data source (§3.2.1, Fig. 2.4): a
// DataModel whose data points hold the blade angle, its speed and the motor
// command, one per data step (50 ms by default, DataModel::stepSeconds).
//
// Units and conventions (docs/models.md):
//  - "angle": degrees in [0, 360), circular; 0 = hanging straight down,
//    180 = upright, growing in the direction a positive motor command turns.
//  - "speed": degrees per second.
//  - "motor": the normalised motor command in [-1, 1], the fraction of the
//    maximum motor torque (negative turns the other way).
//  - Row k of the trace holds the observation at step k and the motor
//    command that was applied from step k to step k + 1, so a data point
//    (A, S, M, A+1) says "in state A, S, command M led to A+1" (§3.2.4).
//
// The exploration function of §3.2.2 generates training data: every step it
// changes the motor command with probability explorationChangeProbability;
// a new command is one of explorationMotorBins evenly spaced values in
// [-1, 1], drawn with probability proportional to 1 / (1 + n), where n
// counts how often that command was applied in the current (angle bin,
// speed bin) so far; less explored torques in similar states are preferred.
class PendulumBaseModel : public DataModel, public ExplorableSource {
public:
    struct Observation {
        double angleDegrees = 0;
        double speedDegreesPerSecond = 0;
        double motorCommand = 0;
    };

    enum Column { AngleColumn = 0, SpeedColumn = 1, MotorColumn = 2 };

    explicit PendulumBaseModel(const QString& name = QString(), FWSerializable* parent = nullptr);

    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    QStringList quantities() const override;

    /// @name The pendulum interface
    /// @{
    // The command is clamped to [-1, 1]; NaN is treated as 0.
    virtual void setMotorCommand(double command) = 0;
    virtual double motorCommand() const = 0;
    // Advances one data step (stepSeconds()): records the current
    // observation and the current motor command as one data point when
    // recording is on and the observation is valid, then moves on to the
    // observation of the next step.
    virtual void step() = 0;
    virtual Observation currentObservation() const = 0;
    // Whether the last step() produced a new, valid observation (a serial
    // pendulum cannot while its data stalls or after it disconnected).
    virtual bool lastStepObserved() const { return true; }
    // Whether steps can produce observations at all (a serial pendulum that
    // is not connected cannot).
    virtual bool isOperational() const { return true; }
    // A one-line human-readable state: "ok", "no data for 250 ms", ...
    virtual QString status() const;
    // Pendulums on a device (the serial one) must be connected before they
    // can run: the GUI shows Connect / Disconnect for them, and experiments
    // and the live controller connect on demand. connectDevice() throws
    // FWError (naming the device) when it cannot; both are no-ops when
    // already in that state, and for pendulums without a device.
    virtual bool needsConnection() const { return false; }
    virtual void connectDevice() {}
    virtual void disconnectDevice() {}
    // A simulation restarts hanging still with the motor off, its clock
    // and noise sequences from the start, and returns true: every
    // evaluation starts so, and runs the same whatever ran before. A real
    // pendulum cannot and returns false.
    virtual bool restartAtRest() { return false; }
    /// @}

    /// @name Recording
    /// @{
    bool isRecording() const { return recording_; }
    void setRecording(bool on) { recording_ = on; }
    /// @}

    /// @name Standard variables
    /// @{
    // Δt of the future angle A+1 in seconds (§3.2.4; default 0.2 s).
    double futureShiftSeconds() const { return futureShiftSeconds_; }
    // Also updates the time shift of an existing "A+1" variable.
    void setFutureShiftSeconds(double seconds);
    // round(Δt / stepSeconds), at least 1.
    int futureTimeShift() const;
    // The speed range of the standard variable S and of the exploration
    // histogram: [-maximumSpeed, maximumSpeed] degrees per second.
    double maximumSpeed() const { return maximumSpeed_; }
    void setMaximumSpeed(double degreesPerSecond);
    // Creates (or, when present, reconfigures) the DataVariables A (angle,
    // 0..360 circular), S (speed, +-maximumSpeed), M (motor, range chosen so
    // that the state centres are the evenly spaced commands -1 ... 1, which
    // the exploration applies) and A+1 (angle, futureTimeShift() steps
    // later), with the given numbers of states. Throws FWError for fewer than
    // 2 states. Returns them in that order.
    std::vector<DataVariable*> createStandardVariables(int angleStates, int speedStates, int motorStates);
    // The command of motor bin `bin` of `bins`: -1 + 2 bin / (bins - 1).
    static double motorCommandOfBin(int bin, int bins);
    static int motorBinOf(double command, int bins);
    /// @}

    // How many of the recorded steps a trainer should use (0 = all; Fig. 2.4).
    // The setter throws FWError for a negative number.
    int timeStepsUsedForTraining() const { return timeStepsUsedForTraining_; }
    void setTimeStepsUsedForTraining(int steps);

    /// @name Exploration (§3.2.2)
    /// The setters throw FWError naming this object and the parameter for a
    /// value outside the range given; the model stays as it was.
    /// @{
    // The probability that a step changes the motor command, in [0, 1].
    double explorationChangeProbability() const { return explorationChangeProbability_; }
    void setExplorationChangeProbability(double probability);
    // The bins of the visit histogram: angle [1, maximumExplorationAngleBins],
    // speed [1, maximumExplorationBins], motor [2, maximumExplorationBins]
    // (the motor bins are also the commands the exploration applies).
    // Changing one forgets the histogram.
    int explorationAngleBins() const { return explorationAngleBins_; }
    void setExplorationAngleBins(int bins);
    int explorationSpeedBins() const { return explorationSpeedBins_; }
    void setExplorationSpeedBins(int bins);
    int explorationMotorBins() const { return explorationMotorBins_; }
    void setExplorationMotorBins(int bins);
    static constexpr int maximumExplorationAngleBins = 3600;
    static constexpr int maximumExplorationBins = 1000;
    qint64 explorationSeed() const { return explorationSeed_; }
    // Restarts the random sequence and clears the visit histogram.
    void setExplorationSeed(qint64 seed);
    // Runs the exploration function until `steps` data points have been
    // recorded (recording is on meanwhile, whatever isRecording() says);
    // returns the number recorded. A dead device (not operational, or
    // stalled or garbled for longer than PendulumDeviceWatch tolerates)
    // throws FWError naming the step and the device's status; the points
    // recorded until then are kept.
    int explore(int steps);
    // ExplorableSource: explore(points); the seed is explorationSeed().
    QString explorationVerb() const override { return QStringLiteral("exploring"); }
    bool explorationUsesSeed() const override { return false; }
    void prepareExploration() override;
    int explorePoints(int points, qint64) override { return explore(points); }
    QString explorationStatus() const override { return status(); }
    // Forgets the visit histogram and restarts the random sequence.
    void resetExploration();
    // How often motor bin `motorBin` was applied in the state bin of
    // (angleDegrees, speedDegreesPerSecond) during exploration.
    int explorationVisits(double angleDegrees, double speedDegreesPerSecond, int motorBin) const;
    /// @}

protected:
    // Appends `observation` with its motor command as one data point when
    // recording is on. For subclasses' step().
    void recordObservation(const Observation& observation);

private:
    std::size_t histogramIndex(double angleDegrees, double speedDegreesPerSecond, int motorBin) const;
    void setExplorationBin(int& member, int bins);

    int timeStepsUsedForTraining_ = 0;
    double explorationChangeProbability_ = 0.1;
    int explorationAngleBins_ = 12;
    int explorationSpeedBins_ = 9;
    int explorationMotorBins_ = 13;
    double futureShiftSeconds_ = 0.2;
    double maximumSpeed_ = 600;
    bool recording_ = false;
    qint64 explorationSeed_ = 1;
    std::mt19937_64 explorationRandom_{1};
    std::vector<int> visits_;  // [angle bin][speed bin][motor bin]
};
