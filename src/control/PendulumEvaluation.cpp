#include "control/PendulumEvaluation.h"

#include "control/PendulumController.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWError.h"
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
        archive.synchronize(QStringLiteral("targetCount"), targetCount, FWParameterOptions::range(1, 1e6));
        archive.synchronize(QStringLiteral("intervalSeconds"), intervalSeconds, FWParameterOptions::range(0.05, 3600));
        archive.synchronize(QStringLiteral("finalWindowSeconds"), finalWindowSeconds,
                            FWParameterOptions::range(0.05, 3600));
        archive.synchronize(QStringLiteral("targetSeed"), targetSeed);
        archive.closeSection();
    }
}

std::vector<double> PendulumEvaluation::targetSequence() const {
    // Raw 53-bit draws, not std::uniform_real_distribution, so that the
    // sequence is the same with every standard library.
    std::mt19937_64 random(static_cast<std::uint64_t>(targetSeed));
    std::vector<double> targets(static_cast<std::size_t>(targetCount));
    for (double& t : targets) t = 360.0 * static_cast<double>(random() >> 11) * 0x1.0p-53;
    return targets;
}

PendulumEvaluation::Result PendulumEvaluation::run(PendulumBaseModel& pendulum, PendulumPolicy& policy,
                                                   const Progress& progress, const std::atomic<bool>* cancel) const {
    const double step = pendulum.stepSeconds();
    const int stepsPerTarget = std::max(1, static_cast<int>(std::lround(intervalSeconds / step)));
    const int windowSteps = std::clamp(static_cast<int>(std::lround(finalWindowSeconds / step)), 1, stepsPerTarget);
    if (!pendulum.isOperational()) {
        FWError::Location where;
        where.objectId = pendulum.id();
        where.objectType = pendulum.getType().toStdString();
        throw FWError("the pendulum cannot run: " + pendulum.status().toStdString(), where);
    }
    QElapsedTimer timer;
    timer.start();
    // A simulated pendulum starts hanging still with the motor off, whatever
    // ran before (exploration, another controller): every run is the same.
    if (auto* sim = dynamic_cast<SimulatedPendulum*>(&pendulum)) {
        sim->setMotorCommand(0);
        sim->setState(0, 0);
    }
    const bool wasRecording = pendulum.isRecording();
    pendulum.setRecording(false);
    policy.resetPolicy();
    auto* controller = dynamic_cast<PendulumController*>(&policy);

    Result r;
    const std::vector<double> targets = targetSequence();
    double total = 0;
    int step_index = 0;
    for (std::size_t t = 0; t < targets.size(); ++t) {
        if (cancel && cancel->load()) {
            r.completed = false;
            break;
        }
        double windowSum = 0;
        for (int k = 0; k < stepsPerTarget; ++k, ++step_index) {
            const PendulumBaseModel::Observation seen = pendulum.currentObservation();
            const double command = policy.chooseCommand(seen, targets[t]);
            if (controller && controller->lastWasDefault()) ++r.defaultCommands;
            pendulum.setMotorCommand(command);
            pendulum.step();
            const PendulumBaseModel::Observation now = pendulum.currentObservation();
            const double deviation = std::abs(angleDifferenceDegrees(now.angleDegrees, targets[t]));
            if (k >= stepsPerTarget - windowSteps) windowSum += deviation;
            r.seconds.push_back((step_index + 1) * step);
            r.angles.push_back(now.angleDegrees);
            r.targets.push_back(targets[t]);
            r.commands.push_back(command);
            r.deviations.push_back(deviation);
        }
        r.intervalDeviations.push_back(windowSum / windowSteps);
        total += r.intervalDeviations.back();
        if (progress) progress(static_cast<int>(t) + 1, static_cast<int>(targets.size()));
    }
    pendulum.setRecording(wasRecording);
    r.averageDeviationDegrees = r.intervalDeviations.empty() ? 0 : total / static_cast<double>(r.intervalDeviations.size());
    r.wallSeconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    return r;
}
