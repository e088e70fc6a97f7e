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

    int targetCount = 500;
    double intervalSeconds = 2.5;
    double finalWindowSeconds = 1.0;
    qint64 targetSeed = 2012;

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
};
