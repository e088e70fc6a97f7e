#include "control/PendulumEvaluation.h"

#include "control/PendulumController.h"
#include "datasources/pendulum/PendulumDeviceWatch.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <QElapsedTimer>

#include <cmath>
#include <random>

REGISTER_SERIALIZABLE(PendulumEvaluation, FWConnectorClass)

PendulumEvaluation::PendulumEvaluation(const QString& name, FWSerializable* parent) : FWConnectorClass(name, parent) {}

void PendulumEvaluation::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PendulumEvaluation")) == ARCHIVE_OK) {
        int targets = targetCount_;
        double interval = intervalSeconds_, window = finalWindowSeconds_;
        qint64 seed = targetSeed_;
        const auto seconds = FWParameterOptions::range(minimumSeconds, maximumSeconds);
        archive.synchronize(QStringLiteral("targetCount"), targets, FWParameterOptions::range(1, maximumTargetCount));
        archive.synchronize(QStringLiteral("intervalSeconds"), interval, seconds);
        archive.synchronize(QStringLiteral("finalWindowSeconds"), window, seconds);
        archive.synchronize(QStringLiteral("targetSeed"), seed);
        archive.closeSection();
        if (archive.isLoading()) {
            setTargetCount(targets);
            setIntervalSeconds(interval);
            setFinalWindowSeconds(window);
            setTargetSeed(seed);
        }
    }
}

void PendulumEvaluation::setTargetCount(int targets) {
    FWParameterCheck::inRange(*this, "targetCount", "the number of targets", targets, 1, maximumTargetCount);
    if (targets == targetCount_) return;
    targetCount_ = targets;
    contentsChanged();
}

void PendulumEvaluation::setIntervalSeconds(double seconds) {
    FWParameterCheck::inRange(*this, "intervalSeconds", "the interval", seconds, minimumSeconds, maximumSeconds);
    if (seconds == intervalSeconds_) return;
    intervalSeconds_ = seconds;
    contentsChanged();
}

void PendulumEvaluation::setFinalWindowSeconds(double seconds) {
    FWParameterCheck::inRange(*this, "finalWindowSeconds", "the final window", seconds, minimumSeconds,
                              maximumSeconds);
    if (seconds == finalWindowSeconds_) return;
    finalWindowSeconds_ = seconds;
    contentsChanged();
}

void PendulumEvaluation::setTargetSeed(qint64 seed) {
    if (seed == targetSeed_) return;
    targetSeed_ = seed;
    contentsChanged();
}

std::vector<double> PendulumEvaluation::targetSequence() const {
    // Raw 53-bit draws, not std::uniform_real_distribution, so that the
    // sequence is the same with every standard library.
    std::mt19937_64 random(static_cast<std::uint64_t>(targetSeed_));
    std::vector<double> targets(static_cast<std::size_t>(targetCount_));
    for (double& t : targets) t = 360.0 * static_cast<double>(random() >> 11) * 0x1.0p-53;
    return targets;
}

PendulumEvaluation::Result PendulumEvaluation::run(PendulumBaseModel& pendulum, PendulumPolicy& policy,
                                                   const Progress& progress, const std::atomic<bool>* cancel,
                                                   const std::string& phase) const {
    const double step = pendulum.stepSeconds();
    const int stepsPerTarget = std::max(1, static_cast<int>(std::lround(intervalSeconds_ / step)));
    const int windowSteps = std::clamp(static_cast<int>(std::lround(finalWindowSeconds_ / step)), 1, stepsPerTarget);
    // Throws at once when the pendulum cannot run, and below when its device
    // dies (stalls, vanishes, sends only garbage).
    PendulumDeviceWatch watch(pendulum, phase);
    QElapsedTimer timer;
    timer.start();
    // A simulated pendulum starts hanging still with the motor off, whatever
    // ran before (exploration, another controller): every run is the same.
    pendulum.restartAtRest();
    // Recording is paused, and resumed however the run ends.
    struct RecordingPause {
        PendulumBaseModel& pendulum;
        const bool wasRecording;
        ~RecordingPause() { pendulum.setRecording(wasRecording); }
    } pause{pendulum, pendulum.isRecording()};
    pendulum.setRecording(false);
    policy.resetPolicy();
    auto* controller = dynamic_cast<PendulumController*>(&policy);

    Result r;
    const std::vector<double> targets = targetSequence();
    const int totalSteps = static_cast<int>(targets.size()) * stepsPerTarget;
    double total = 0;
    int step_index = 0;
    // Whether currentObservation() holds a reading of the last step (not
    // one frozen by a stalled device).
    bool observed = true;
    for (std::size_t t = 0; t < targets.size(); ++t) {
        if (cancel && cancel->load()) {
            r.completed = false;
            break;
        }
        double windowSum = 0;
        int windowObserved = 0;
        for (int k = 0; k < stepsPerTarget; ++k, ++step_index) {
            // A stale reading steers nothing: the last command is held.
            const PendulumBaseModel::Observation seen = pendulum.currentObservation();
            const double command = observed ? policy.chooseCommand(seen, targets[t]) : pendulum.motorCommand();
            const bool usedDefault = observed && controller && controller->lastWasDefault();
            pendulum.setMotorCommand(command);
            pendulum.step();
            observed = watch.afterStep(step_index + 1, totalSteps);
            // A step without an observation enters no metric.
            if (!observed) continue;
            if (usedDefault) ++r.defaultCommands;
            const PendulumBaseModel::Observation now = pendulum.currentObservation();
            const double deviation = std::abs(angleDifferenceDegrees(now.angleDegrees, targets[t]));
            if (k >= stepsPerTarget - windowSteps) {
                windowSum += deviation;
                ++windowObserved;
            }
            r.seconds.push_back((step_index + 1) * step);
            r.angles.push_back(now.angleDegrees);
            r.targets.push_back(targets[t]);
            r.commands.push_back(command);
            r.deviations.push_back(deviation);
        }
        // A window without a single observation (a device that hiccuped
        // through all of it) measures nothing: left out of the average.
        if (windowObserved > 0) {
            r.intervalDeviations.push_back(windowSum / windowObserved);
            total += r.intervalDeviations.back();
        }
        if (progress) progress(static_cast<int>(t) + 1, static_cast<int>(targets.size()));
    }
    r.averageDeviationDegrees = r.intervalDeviations.empty() ? 0 : total / static_cast<double>(r.intervalDeviations.size());
    r.wallSeconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    return r;
}
