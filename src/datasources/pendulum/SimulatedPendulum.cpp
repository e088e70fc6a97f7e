#include "datasources/pendulum/SimulatedPendulum.h"

#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>

REGISTER_SERIALIZABLE(SimulatedPendulum, PendulumBaseModel)

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double degreesPerRadian = 180.0 / pi;
// The speed over which tanh smooths the Coulomb friction's sign (rad/s):
// small against any real motion (3 deg/s), large enough that the friction's
// slope c/ε stays integrable at 1 ms sub-steps.
constexpr double coulombSmoothingSpeed = 0.05;

double wrapDegrees(double degrees) {
    double w = std::fmod(degrees, 360.0);
    if (w < 0) w += 360.0;
    return w >= 360.0 ? 0.0 : w;
}

FWError::Location at(const FWSerializable& s, const char* parameter) {
    FWError::Location where;
    where.objectId = s.id();
    where.objectType = s.getType().toStdString();
    where.parameter = parameter;
    return where;
}
}  // namespace

SimulatedPendulum::SimulatedPendulum(const QString& name, FWSerializable* parent) : PendulumBaseModel(name, parent) {
    observe();
}

void SimulatedPendulum::serializeParameters(FWParameterSynchronizationInterface& archive) {
    PendulumBaseModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("SimulatedPendulum")) == ARCHIVE_OK) {
        const auto positive = FWParameterOptions::range(1e-12, 1e12);
        const auto nonNegative = FWParameterOptions::range(0, 1e12);
        archive.synchronize(QStringLiteral("gravity"), gravity, nonNegative);
        archive.synchronize(QStringLiteral("bladeMass"), bladeMass, positive);
        archive.synchronize(QStringLiteral("centreOfMassDistance"), centreOfMassDistance, positive);
        archive.synchronize(QStringLiteral("inertia"), inertia, positive);
        archive.synchronize(QStringLiteral("motorTorque"), motorTorque, nonNegative);
        archive.synchronize(QStringLiteral("motorTimeConstant"), motorTimeConstant, nonNegative);
        archive.synchronize(QStringLiteral("viscousFriction"), viscousFriction, nonNegative);
        archive.synchronize(QStringLiteral("coulombFriction"), coulombFriction, nonNegative);
        archive.synchronize(QStringLiteral("updatesPerStep"), updatesPerStep, FWParameterOptions::range(1, 100000));
        archive.synchronize(QStringLiteral("simulateLatency"), simulateLatency);
        archive.synchronize(QStringLiteral("latencyMinimumSeconds"), latencyMinimumSeconds, nonNegative);
        archive.synchronize(QStringLiteral("latencyMaximumSeconds"), latencyMaximumSeconds, nonNegative);
        archive.synchronize(QStringLiteral("simulateReadoutJitter"), simulateReadoutJitter);
        archive.synchronize(QStringLiteral("readoutJitterSeconds"), readoutJitterSeconds, nonNegative);
        archive.synchronize(QStringLiteral("simulateAngleResolution"), simulateAngleResolution);
        archive.synchronize(QStringLiteral("angleResolutionDegrees"), angleResolutionDegrees, positive);
        qint64 seed = noiseSeed_;
        archive.synchronize(QStringLiteral("noiseSeed"), seed);
        // The true state, so that a saved simulation continues where it was.
        double angle = angleDegrees();
        double speed = speedDegreesPerSecond();
        double command = commanded_;
        archive.synchronize(QStringLiteral("angle"), angle, FWParameterOptions::range(-1e6, 1e6));
        archive.synchronize(QStringLiteral("speed"), speed, FWParameterOptions::range(-1e9, 1e9));
        archive.synchronize(QStringLiteral("motorCommand"), command, FWParameterOptions::range(-1, 1));
        archive.closeSection();
        if (archive.isLoading()) {
            if (seed != noiseSeed_) setNoiseSeed(seed);
            commanded_ = command;
            setState(angle, speed);
        }
    }
}

void SimulatedPendulum::validate() const {
    if (!(bladeMass > 0)) throw FWError("the blade mass must be positive", at(*this, "bladeMass"));
    if (!(centreOfMassDistance > 0))
        throw FWError("the centre-of-mass distance must be positive", at(*this, "centreOfMassDistance"));
    if (!(inertia > 0)) throw FWError("the inertia must be positive", at(*this, "inertia"));
    if (!(gravity >= 0)) throw FWError("gravity must not be negative", at(*this, "gravity"));
    if (!(motorTorque >= 0)) throw FWError("the motor torque must not be negative", at(*this, "motorTorque"));
    if (!(motorTimeConstant >= 0))
        throw FWError("the motor time constant must not be negative", at(*this, "motorTimeConstant"));
    if (!(viscousFriction >= 0)) throw FWError("friction must not be negative", at(*this, "viscousFriction"));
    if (!(coulombFriction >= 0)) throw FWError("friction must not be negative", at(*this, "coulombFriction"));
    if (updatesPerStep < 1) throw FWError("at least one update per step is needed", at(*this, "updatesPerStep"));
    if (!(latencyMinimumSeconds >= 0 && latencyMaximumSeconds >= latencyMinimumSeconds))
        throw FWError("the latency range must satisfy 0 <= minimum <= maximum", at(*this, "latencyMaximumSeconds"));
    if (!(readoutJitterSeconds >= 0 && readoutJitterSeconds < stepSeconds() / 2))
        throw FWError("the readout jitter must lie in [0, half a data step)", at(*this, "readoutJitterSeconds"));
    if (!(angleResolutionDegrees > 0))
        throw FWError("the angle resolution must be positive", at(*this, "angleResolutionDegrees"));
}

void SimulatedPendulum::setNoiseSeed(qint64 seed) {
    noiseSeed_ = seed;
    noiseRandom_.seed(static_cast<std::mt19937_64::result_type>(seed));
}

void SimulatedPendulum::setMotorCommand(double command) {
    const double c = std::isfinite(command) ? std::clamp(command, -1.0, 1.0) : 0.0;
    commanded_ = c;
    if (!simulateLatency) {
        pendingCommands_.clear();
        applied_ = c;
        return;
    }
    std::uniform_real_distribution<double> delay(latencyMinimumSeconds, latencyMaximumSeconds);
    double effect = clock_ + delay(noiseRandom_);
    // A FIFO between PC and motor: a later command never overtakes an
    // earlier one, however short its own delay.
    if (!pendingCommands_.empty()) effect = std::max(effect, pendingCommands_.back().first);
    pendingCommands_.emplace_back(effect, c);
}

SimulatedPendulum::Observation SimulatedPendulum::currentObservation() const {
    Observation o = observation_;
    o.motorCommand = commanded_;
    return o;
}

double SimulatedPendulum::angleDegrees() const { return theta_; }
double SimulatedPendulum::speedDegreesPerSecond() const { return omega_; }

void SimulatedPendulum::setState(double angleDegreesValue, double speedDegreesPerSecondValue) {
    if (!std::isfinite(angleDegreesValue) || !std::isfinite(speedDegreesPerSecondValue))
        throw FWError("the pendulum state must be finite", at(*this, "angle"));
    theta_ = wrapDegrees(angleDegreesValue);
    omega_ = speedDegreesPerSecondValue;
    pendingCommands_.clear();
    applied_ = commanded_;
    torqueFraction_ = commanded_;
    lastNominalObservation_ = clock_;
    observe();
}

double SimulatedPendulum::mechanicalEnergy() const {
    const double omega = omega_ / degreesPerRadian;
    return 0.5 * inertia * omega * omega + gravityTorque() * (1 - std::cos(theta_ / degreesPerRadian));
}

double SimulatedPendulum::angularAcceleration(double thetaDegrees, double omegaDegrees) const {
    // The state is kept in degrees so that a saved angle reloads bit for bit;
    // the dynamics are evaluated in SI units.
    const double theta = thetaDegrees / degreesPerRadian;
    const double omega = omegaDegrees / degreesPerRadian;
    const double torque = motorTorque * torqueFraction_ - gravityTorque() * std::sin(theta) -
                          viscousFriction * omega - coulombFriction * std::tanh(omega / coulombSmoothingSpeed);
    return torque / inertia * degreesPerRadian;
}

void SimulatedPendulum::applyDueCommands() {
    while (!pendingCommands_.empty() && pendingCommands_.front().first <= clock_ + 1e-12) {
        applied_ = pendingCommands_.front().second;
        pendingCommands_.pop_front();
    }
}

void SimulatedPendulum::integrate(double h) {
    // The motor lag is linear: advance it exactly, then hold it for the
    // RK4 sub-step of the mechanics.
    if (motorTimeConstant > 0)
        torqueFraction_ += (applied_ - torqueFraction_) * (1 - std::exp(-h / motorTimeConstant));
    else
        torqueFraction_ = applied_;
    const double k1t = omega_, k1w = angularAcceleration(theta_, omega_);
    const double k2t = omega_ + 0.5 * h * k1w, k2w = angularAcceleration(theta_ + 0.5 * h * k1t, k2t);
    const double k3t = omega_ + 0.5 * h * k2w, k3w = angularAcceleration(theta_ + 0.5 * h * k2t, k3t);
    const double k4t = omega_ + h * k3w, k4w = angularAcceleration(theta_ + h * k3t, k4t);
    theta_ = wrapDegrees(theta_ + h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t));
    omega_ += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
}

void SimulatedPendulum::advance(double seconds) {
    validate();
    if (!(seconds > 0)) return;
    const double longest = stepSeconds() / updatesPerStep;
    const auto count = static_cast<long>(std::ceil(seconds / longest - 1e-9));
    const double h = seconds / static_cast<double>(std::max(1L, count));
    for (long i = 0; i < std::max(1L, count); ++i) {
        applyDueCommands();
        integrate(h);
        clock_ += h;
    }
    applyDueCommands();
}

void SimulatedPendulum::observe() {
    double angle = angleDegrees();
    if (simulateAngleResolution)
        angle = wrapDegrees(std::round(angle / angleResolutionDegrees) * angleResolutionDegrees);
    observation_.angleDegrees = angle;
    observation_.speedDegreesPerSecond = speedDegreesPerSecond();
    observation_.motorCommand = commanded_;
}

void SimulatedPendulum::step() {
    validate();
    recordObservation(currentObservation());
    const double nominal = lastNominalObservation_ + stepSeconds();
    double jitter = 0;
    if (simulateReadoutJitter) {
        std::uniform_real_distribution<double> spread(-readoutJitterSeconds, readoutJitterSeconds);
        jitter = spread(noiseRandom_);
    }
    advance(std::max(0.0, nominal + jitter - clock_));
    lastNominalObservation_ = nominal;
    observe();
}
