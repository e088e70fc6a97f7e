#include "control/PidController.h"

#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>

REGISTER_SERIALIZABLE(PidController, FWConnectorClass)

PidController::PidController(const QString& name, FWSerializable* parent) : FWConnectorClass(name, parent) {}

void PidController::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PidController")) == ARCHIVE_OK) {
        double p = proportionalGain_, i = integralGain_, d = derivativeGain_, step = stepSeconds_;
        const auto gain = FWParameterOptions::range(0, maximumGain);
        archive.synchronize(QStringLiteral("proportionalGain"), p, gain);
        archive.synchronize(QStringLiteral("integralGain"), i, gain);
        archive.synchronize(QStringLiteral("derivativeGain"), d, gain);
        archive.synchronize(QStringLiteral("stepSeconds"), step,
                            FWParameterOptions::range(minimumStepSeconds, maximumStepSeconds));
        archive.closeSection();
        if (archive.isLoading()) {
            setProportionalGain(p);
            setIntegralGain(i);
            setDerivativeGain(d);
            setStepSeconds(step);
        }
    }
}

void PidController::setGain(double& member, const char* parameter, double gain) {
    FWParameterCheck::inRange(*this, parameter, "a gain", gain, 0, maximumGain);
    if (gain == member) return;
    member = gain;
    contentsChanged();
}

void PidController::setProportionalGain(double gain) { setGain(proportionalGain_, "proportionalGain", gain); }
void PidController::setIntegralGain(double gain) { setGain(integralGain_, "integralGain", gain); }
void PidController::setDerivativeGain(double gain) { setGain(derivativeGain_, "derivativeGain", gain); }

void PidController::setStepSeconds(double seconds) {
    FWParameterCheck::inRange(*this, "stepSeconds", "the time step", seconds, minimumStepSeconds, maximumStepSeconds);
    if (seconds == stepSeconds_) return;
    stepSeconds_ = seconds;
    contentsChanged();
}

double PidController::chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) {
    const double error = angleDifferenceDegrees(targetDegrees, observation.angleDegrees);
    // The measured speed is the derivative of the angle, so -speed is the
    // derivative of the error without differentiating a noisy signal.
    const double limit = integralGain_ > 0 ? 1.0 / integralGain_ : 0.0;
    integral_ = std::clamp(integral_ + error * stepSeconds_, -limit, limit);
    const double u = proportionalGain_ * error + integralGain_ * integral_ -
                     derivativeGain_ * observation.speedDegreesPerSecond;
    return std::clamp(u, -1.0, 1.0);
}

void PidController::resetPolicy() { integral_ = 0; }
