#include "control/PidController.h"

#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>

REGISTER_SERIALIZABLE(PidController, FWConnectorClass)

PidController::PidController(const QString& name, FWSerializable* parent) : FWConnectorClass(name, parent) {}

void PidController::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PidController")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("proportionalGain"), proportionalGain, FWParameterOptions::range(0, 100));
        archive.synchronize(QStringLiteral("integralGain"), integralGain, FWParameterOptions::range(0, 100));
        archive.synchronize(QStringLiteral("derivativeGain"), derivativeGain, FWParameterOptions::range(0, 100));
        archive.synchronize(QStringLiteral("stepSeconds"), stepSeconds, FWParameterOptions::range(1e-4, 10));
        archive.closeSection();
    }
}

double PidController::chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) {
    const double error = angleDifferenceDegrees(targetDegrees, observation.angleDegrees);
    // The measured speed is the derivative of the angle, so -speed is the
    // derivative of the error without differentiating a noisy signal.
    const double limit = integralGain > 0 ? 1.0 / integralGain : 0.0;
    integral_ = std::clamp(integral_ + error * stepSeconds, -limit, limit);
    const double u = proportionalGain * error + integralGain * integral_ -
                     derivativeGain * observation.speedDegreesPerSecond;
    return std::clamp(u, -1.0, 1.0);
}

void PidController::resetPolicy() { integral_ = 0; }
