#pragma once

#include "control/PendulumPolicy.h"
#include "framework/FWConnectorClass.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

// The evaluation protocol of §3.2.8: `targetCount` random target angles
// (500), a new one every `intervalSeconds` (2.5 s), one fixed seeded
// sequence reused for every test; the deviation from the target averaged
// over the final `finalWindowSeconds` (1 s) of each interval, then over all
// intervals, is the average angle deviation.
class PendulumEvaluation : public FWConnectorClass {
public:
    struct Result {
        double averageDeviationDegrees = 0;
        std::vector<double> intervalDeviations;  // per target
        // Per data step (for Fig. 3.7): time, angle, target, command, |deviation|.
        std::vector<double> seconds, angles, targets, commands, deviations;
        int defaultCommands = 0;  // steps where the controller fell back to its default
        double wallSeconds = 0;
        bool completed = true;
    };
    using Progress = std::function<void(int target, int targets)>;

    explicit PendulumEvaluation(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("PendulumEvaluation"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Parameters
    /// The setters throw FWError naming this object and the parameter for a
    /// value outside the range given; the protocol stays as it was.
    /// @{
    // In [1, maximumTargetCount].
    int targetCount() const { return targetCount_; }
    void setTargetCount(int targets);
    // Both in [minimumSeconds, maximumSeconds]; a window longer than the
    // interval is the whole interval.
    double intervalSeconds() const { return intervalSeconds_; }
    void setIntervalSeconds(double seconds);
    double finalWindowSeconds() const { return finalWindowSeconds_; }
    void setFinalWindowSeconds(double seconds);
    // Any value.
    qint64 targetSeed() const { return targetSeed_; }
    void setTargetSeed(qint64 seed);
    /// @}

    static constexpr int maximumTargetCount = 1000000;
    static constexpr double minimumSeconds = 0.05;
    static constexpr double maximumSeconds = 3600;

    // The target angles in degrees, [0, 360): the same for every run.
    std::vector<double> targetSequence() const;

    // Runs `policy` on `pendulum` from rest (a simulated pendulum is reset to
    // hang still; a real one starts where it is). Recording is paused.
    // A dead device (PendulumDeviceWatch: not operational, or stalled or
    // garbled for longer than it tolerates) throws FWError whose message
    // starts with `phase` and names the step and the device's status; the
    // motor is stopped. Steps without an observation enter no metric (an
    // interval whose final window saw none is left out of the average), and
    // the policy is not asked about a stale reading: the command is held.
    Result run(PendulumBaseModel& pendulum, PendulumPolicy& policy, const Progress& progress = {},
               const std::atomic<bool>* cancel = nullptr, const std::string& phase = "evaluation") const;

private:
    int targetCount_ = 500;
    double intervalSeconds_ = 2.5;
    double finalWindowSeconds_ = 1.0;
    qint64 targetSeed_ = 2012;
};
