#include "datasources/pendulum/EnergyCodingSimulatedPendulumModel.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>
#include <limits>

REGISTER_SERIALIZABLE(EnergyCodingSimulatedPendulumModel, PendulumBaseModel)

namespace {
constexpr double pi = 3.14159265358979323846;
// mc of Fig. 2.4 at the normalised command u = 1 (the parameter name
// "maximum speed at mc1500" names the full command).
constexpr double fullMotorCommand = 1500;

double wrapDegrees(double degrees) {
    double w = std::fmod(degrees, 360.0);
    if (w < 0) w += 360.0;
    return w >= 360.0 ? 0.0 : w;
}
}  // namespace

EnergyCodingSimulatedPendulumModel::EnergyCodingSimulatedPendulumModel(const QString& name, FWSerializable* parent)
    : PendulumBaseModel(name, parent) {
    // The experiments' speed variable covers what this simulator can reach.
    setMaximumSpeed(speedBoundary_ * degreesPerSecondPerSpeedUnit());
}

void EnergyCodingSimulatedPendulumModel::serializeParameters(FWParameterSynchronizationInterface& archive) {
    PendulumBaseModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("EnergyCodingSimulatedPendulumModel")) != ARCHIVE_OK) return;
    const auto nonNegative = FWParameterOptions::range(0, maximumParameter);
    const auto positive = FWParameterOptions::range(std::numeric_limits<double>::min(), maximumParameter);
    double gravity = gravityCoefficient_, speed = speedCoefficient_, motor = motorCoefficient_;
    double speedToAngle = speedToAngleCoefficient_, timeConstant = timeConstant_;
    int updates = updatesPerStep_;
    double maximumSpeed = maximumSpeedAtMc1500_, boundary = speedBoundary_, response = speedResponseSeconds_;
    archive.synchronize(QStringLiteral("gravityCoefficient"), gravity, nonNegative);
    archive.synchronize(QStringLiteral("speedCoefficient"), speed, positive);
    archive.synchronize(QStringLiteral("motorCoefficient"), motor, nonNegative);
    archive.synchronize(QStringLiteral("speedToAngleCoefficient"), speedToAngle, positive);
    archive.synchronize(QStringLiteral("timeConstant"), timeConstant, positive);
    archive.synchronize(QStringLiteral("updatesPerStep"), updates, FWParameterOptions::range(1, maximumUpdatesPerStep));
    archive.synchronize(QStringLiteral("maximumSpeedAtMc1500"), maximumSpeed, nonNegative);
    archive.synchronize(QStringLiteral("speedBoundary"), boundary, positive);
    archive.synchronize(QStringLiteral("speedResponseSeconds"), response, nonNegative);
    if (!archive.isLoading()) {
        double reachTop = speedSufficientToReachTop();
        archive.synchronize(QStringLiteral("speedSufficientToReachTop"), reachTop, FWParameterOptions::readOnlyValue());
    }
    // The state, so that a saved simulation continues where it was.
    double angle = theta_, speedUnits = speed_, command = command_;
    archive.synchronize(QStringLiteral("angle"), angle, FWParameterOptions::range(-1e6, 1e6));
    archive.synchronize(QStringLiteral("speed"), speedUnits, FWParameterOptions::range(-maximumParameter, maximumParameter));
    archive.synchronize(QStringLiteral("motorCommand"), command, FWParameterOptions::range(-1, 1));
    archive.closeSection();
    if (archive.isLoading()) {
        setGravityCoefficient(gravity);
        setSpeedCoefficient(speed);
        setMotorCoefficient(motor);
        setSpeedToAngleCoefficient(speedToAngle);
        setTimeConstant(timeConstant);
        setUpdatesPerStep(updates);
        setMaximumSpeedAtMc1500(maximumSpeed);
        setSpeedBoundary(boundary);
        setSpeedResponseSeconds(response);
        setMotorCommand(command);
        setState(angle, speedUnits);
    }
}

void EnergyCodingSimulatedPendulumModel::setCoefficient(double& member, const char* parameter, const std::string& what,
                                                    double value, double lowest) {
    FWParameterCheck::inRange(*this, parameter, what, value, lowest, maximumParameter);
    FWParameterCheck::assign(*this, member, value);
}

void EnergyCodingSimulatedPendulumModel::setGravityCoefficient(double value) {
    setCoefficient(gravityCoefficient_, "gravityCoefficient", "the gravity coefficient", value, 0);
}
void EnergyCodingSimulatedPendulumModel::setSpeedCoefficient(double value) {
    setCoefficient(speedCoefficient_, "speedCoefficient", "the speed coefficient", value,
                   std::numeric_limits<double>::min());
}
void EnergyCodingSimulatedPendulumModel::setMotorCoefficient(double value) {
    setCoefficient(motorCoefficient_, "motorCoefficient", "the motor coefficient", value, 0);
}
void EnergyCodingSimulatedPendulumModel::setSpeedToAngleCoefficient(double value) {
    setCoefficient(speedToAngleCoefficient_, "speedToAngleCoefficient", "the speed-to-angle coefficient", value,
                   std::numeric_limits<double>::min());
}
void EnergyCodingSimulatedPendulumModel::setTimeConstant(double value) {
    setCoefficient(timeConstant_, "timeConstant", "the time constant", value, std::numeric_limits<double>::min());
}
void EnergyCodingSimulatedPendulumModel::setMaximumSpeedAtMc1500(double value) {
    setCoefficient(maximumSpeedAtMc1500_, "maximumSpeedAtMc1500", "the maximum speed at mc 1500", value, 0);
}
void EnergyCodingSimulatedPendulumModel::setSpeedBoundary(double value) {
    setCoefficient(speedBoundary_, "speedBoundary", "the speed boundary", value, std::numeric_limits<double>::min());
    speed_ = std::clamp(speed_, -speedBoundary_, speedBoundary_);
}

void EnergyCodingSimulatedPendulumModel::setSpeedResponseSeconds(double seconds) {
    setCoefficient(speedResponseSeconds_, "speedResponseSeconds", "the speed response time", seconds, 0);
}

void EnergyCodingSimulatedPendulumModel::setUpdatesPerStep(int updates) {
    FWParameterCheck::inRange(*this, "updatesPerStep", "the number of updates per step", updates, 1,
                              maximumUpdatesPerStep);
    FWParameterCheck::assign(*this, updatesPerStep_, updates);
}

double EnergyCodingSimulatedPendulumModel::degreesPerSecondPerSpeedUnit() const {
    return speedToAngleCoefficient_ * updatesPerStep_ * timeConstant_ / stepSeconds();
}

void EnergyCodingSimulatedPendulumModel::setMotorCommand(double command) {
    command_ = std::isfinite(command) ? std::clamp(command, -1.0, 1.0) : 0.0;
}

void EnergyCodingSimulatedPendulumModel::setState(double angleDegrees, double speedUnits) {
    if (!std::isfinite(angleDegrees) || !std::isfinite(speedUnits))
        throw FWError("the pendulum state must be finite", errorLocation("angle"));
    theta_ = wrapDegrees(angleDegrees);
    speed_ = std::clamp(speedUnits, -speedBoundary_, speedBoundary_);
}

bool EnergyCodingSimulatedPendulumModel::restartAtRest() {
    setMotorCommand(0);
    setState(0, 0);
    return true;
}

double EnergyCodingSimulatedPendulumModel::responseFactor() const {
    if (speedResponseSeconds_ <= 0) return 0;
    return std::exp(-stepSeconds() / updatesPerStep_ / speedResponseSeconds_);
}

void EnergyCodingSimulatedPendulumModel::update(double keep) {
    // The approach to s* is advanced exactly (an exponential), so a fast
    // response stays stable at any number of updates per step.
    const double settled = motorCoefficient_ / speedCoefficient_ * maximumSpeedAtMc1500_ * command_ -
                           gravityCoefficient_ * std::sin(theta_ * pi / 180);
    speed_ = std::clamp(settled + (speed_ - settled) * keep, -speedBoundary_, speedBoundary_);
    theta_ = wrapDegrees(theta_ + speedToAngleCoefficient_ * timeConstant_ * speed_);
}

void EnergyCodingSimulatedPendulumModel::step() {
    recordObservation(currentObservation());
    const double keep = responseFactor();
    for (int i = 0; i < updatesPerStep_; ++i) update(keep);
}

PendulumBaseModel::Observation EnergyCodingSimulatedPendulumModel::currentObservation() const {
    Observation o;
    o.angleDegrees = theta_;
    o.speedDegreesPerSecond = speed_ * degreesPerSecondPerSpeedUnit();
    o.motorCommand = command_;
    return o;
}

double EnergyCodingSimulatedPendulumModel::speedSufficientToReachTop() const {
    // Coast from the bottom with the motor off, in the simulator's own
    // updates but without the speed boundary (the answer may exceed it: then
    // the blade can only be driven over the top, never swing over).
    const double keep = responseFactor();
    const double degreesPerUpdate = speedToAngleCoefficient_ * timeConstant_;
    auto reachesTop = [&](double start) {
        double speed = start, climbed = 0;
        // The blade stops within a few response times; the bound only
        // guards against a response time far longer than any motion.
        for (long i = 0; i < 10'000'000; ++i) {
            const double settled = -gravityCoefficient_ * std::sin(climbed * pi / 180);
            speed = settled + (speed - settled) * keep;
            if (speed <= 0) return false;
            climbed += degreesPerUpdate * speed;
            if (climbed >= 180) return true;
        }
        return false;
    };
    double low = 0, high = 1;
    while (!reachesTop(high)) {
        high *= 2;
        if (high > maximumParameter) return std::numeric_limits<double>::infinity();
    }
    for (int i = 0; i < 60 && high - low > 1e-9 * high; ++i) {
        const double middle = (low + high) / 2;
        (reachesTop(middle) ? high : low) = middle;
    }
    return high;
}
