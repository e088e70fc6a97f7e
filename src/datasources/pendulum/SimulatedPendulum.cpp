#include "datasources/pendulum/SimulatedPendulum.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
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
// The smallest value a positive parameter (mass, distance, inertia, angle
// resolution) may take.
constexpr double smallestPositive = 1e-12;

double wrapDegrees(double degrees) {
    double w = std::fmod(degrees, 360.0);
    if (w < 0) w += 360.0;
    return w >= 360.0 ? 0.0 : w;
}
}  // namespace

SimulatedPendulum::SimulatedPendulum(const QString& name, FWSerializable* parent) : PendulumBaseModel(name, parent) {
    observe();
}

void SimulatedPendulum::serializeParameters(FWParameterSynchronizationInterface& archive) {
    PendulumBaseModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("SimulatedPendulum")) == ARCHIVE_OK) {
        const auto positive = FWParameterOptions::range(smallestPositive, maximumParameter);
        const auto nonNegative = FWParameterOptions::range(0, maximumParameter);
        double gravity = gravity_, bladeMass = bladeMass_, centreOfMassDistance = centreOfMassDistance_;
        double inertia = inertia_, motorTorque = motorTorque_, motorTimeConstant = motorTimeConstant_;
        double viscousFriction = viscousFriction_, coulombFriction = coulombFriction_;
        int updatesPerStep = updatesPerStep_;
        bool simulateLatency = simulateLatency_;
        double latencyMinimum = latencyMinimumSeconds_, latencyMaximum = latencyMaximumSeconds_;
        bool simulateReadoutJitter = simulateReadoutJitter_;
        double readoutJitter = readoutJitterSeconds_;
        bool simulateAngleResolution = simulateAngleResolution_;
        double angleResolution = angleResolutionDegrees_;
        archive.synchronize(QStringLiteral("gravity"), gravity, nonNegative);
        archive.synchronize(QStringLiteral("bladeMass"), bladeMass, positive);
        archive.synchronize(QStringLiteral("centreOfMassDistance"), centreOfMassDistance, positive);
        archive.synchronize(QStringLiteral("inertia"), inertia, positive);
        archive.synchronize(QStringLiteral("motorTorque"), motorTorque, nonNegative);
        archive.synchronize(QStringLiteral("motorTimeConstant"), motorTimeConstant, nonNegative);
        archive.synchronize(QStringLiteral("viscousFriction"), viscousFriction, nonNegative);
        archive.synchronize(QStringLiteral("coulombFriction"), coulombFriction, nonNegative);
        archive.synchronize(QStringLiteral("updatesPerStep"), updatesPerStep,
                            FWParameterOptions::range(1, maximumUpdatesPerStep));
        archive.synchronize(QStringLiteral("simulateLatency"), simulateLatency);
        archive.synchronize(QStringLiteral("latencyMinimumSeconds"), latencyMinimum, nonNegative);
        archive.synchronize(QStringLiteral("latencyMaximumSeconds"), latencyMaximum, nonNegative);
        archive.synchronize(QStringLiteral("simulateReadoutJitter"), simulateReadoutJitter);
        archive.synchronize(QStringLiteral("readoutJitterSeconds"), readoutJitter, nonNegative);
        archive.synchronize(QStringLiteral("simulateAngleResolution"), simulateAngleResolution);
        archive.synchronize(QStringLiteral("angleResolutionDegrees"), angleResolution, positive);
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
            setGravity(gravity);
            setBladeMass(bladeMass);
            setCentreOfMassDistance(centreOfMassDistance);
            setInertia(inertia);
            setMotorTorque(motorTorque);
            setMotorTimeConstant(motorTimeConstant);
            setViscousFriction(viscousFriction);
            setCoulombFriction(coulombFriction);
            setUpdatesPerStep(updatesPerStep);
            setSimulateLatency(simulateLatency);
            setLatencyRange(latencyMinimum, latencyMaximum);
            setSimulateReadoutJitter(simulateReadoutJitter);
            setReadoutJitterSeconds(readoutJitter);
            setSimulateAngleResolution(simulateAngleResolution);
            setAngleResolutionDegrees(angleResolution);
            if (seed != noiseSeed_) setNoiseSeed(seed);
            commanded_ = command;
            setState(angle, speed);
        }
    }
}

void SimulatedPendulum::validate() const {
    if (!(readoutJitterSeconds_ < stepSeconds() / 2))
        throw FWError("the readout jitter (" + FWParameterCheck::number(readoutJitterSeconds_) +
                          " s) must stay below half the data step (" + FWParameterCheck::number(stepSeconds()) +
                          " s)",
                      errorLocation("readoutJitterSeconds"));
}

// Each parameter setter: refuse a bad value, then store it and tell the
// observers if it changed.
void SimulatedPendulum::setParameter(double& member, double value) {
    if (value == member) return;
    member = value;
    contentsChanged();
}

void SimulatedPendulum::setParameter(bool& member, bool value) {
    if (value == member) return;
    member = value;
    contentsChanged();
}

void SimulatedPendulum::setGravity(double metresPerSecondSquared) {
    FWParameterCheck::inRange(*this, "gravity", "gravity", metresPerSecondSquared, 0, maximumParameter);
    setParameter(gravity_, metresPerSecondSquared);
}

void SimulatedPendulum::setBladeMass(double kilograms) {
    FWParameterCheck::inRange(*this, "bladeMass", "the blade mass", kilograms, smallestPositive, maximumParameter);
    setParameter(bladeMass_, kilograms);
}

void SimulatedPendulum::setCentreOfMassDistance(double metres) {
    FWParameterCheck::inRange(*this, "centreOfMassDistance", "the centre-of-mass distance", metres, smallestPositive,
                              maximumParameter);
    setParameter(centreOfMassDistance_, metres);
}

void SimulatedPendulum::setInertia(double kilogramSquareMetres) {
    FWParameterCheck::inRange(*this, "inertia", "the inertia", kilogramSquareMetres, smallestPositive,
                              maximumParameter);
    setParameter(inertia_, kilogramSquareMetres);
}

void SimulatedPendulum::setMotorTorque(double newtonMetres) {
    FWParameterCheck::inRange(*this, "motorTorque", "the motor torque", newtonMetres, 0, maximumParameter);
    setParameter(motorTorque_, newtonMetres);
}

void SimulatedPendulum::setMotorTimeConstant(double seconds) {
    FWParameterCheck::inRange(*this, "motorTimeConstant", "the motor time constant", seconds, 0, maximumParameter);
    setParameter(motorTimeConstant_, seconds);
}

void SimulatedPendulum::setViscousFriction(double newtonMetreSecondsPerRadian) {
    FWParameterCheck::inRange(*this, "viscousFriction", "friction", newtonMetreSecondsPerRadian, 0,
                              maximumParameter);
    setParameter(viscousFriction_, newtonMetreSecondsPerRadian);
}

void SimulatedPendulum::setCoulombFriction(double newtonMetres) {
    FWParameterCheck::inRange(*this, "coulombFriction", "friction", newtonMetres, 0, maximumParameter);
    setParameter(coulombFriction_, newtonMetres);
}

void SimulatedPendulum::setUpdatesPerStep(int updates) {
    FWParameterCheck::inRange(*this, "updatesPerStep", "the number of updates per step", updates, 1,
                              maximumUpdatesPerStep);
    if (updates == updatesPerStep_) return;
    updatesPerStep_ = updates;
    contentsChanged();
}

void SimulatedPendulum::setSimulateLatency(bool on) { setParameter(simulateLatency_, on); }

void SimulatedPendulum::setLatencyRange(double minimumSeconds, double maximumSeconds) {
    FWParameterCheck::inRange(*this, "latencyMinimumSeconds", "the minimum latency", minimumSeconds, 0,
                              maximumParameter);
    FWParameterCheck::inRange(*this, "latencyMaximumSeconds", "the maximum latency", maximumSeconds, minimumSeconds,
                              maximumParameter);
    if (minimumSeconds == latencyMinimumSeconds_ && maximumSeconds == latencyMaximumSeconds_) return;
    latencyMinimumSeconds_ = minimumSeconds;
    latencyMaximumSeconds_ = maximumSeconds;
    contentsChanged();
}

void SimulatedPendulum::setSimulateReadoutJitter(bool on) { setParameter(simulateReadoutJitter_, on); }

void SimulatedPendulum::setReadoutJitterSeconds(double seconds) {
    FWParameterCheck::inRange(*this, "readoutJitterSeconds", "the readout jitter", seconds, 0, maximumParameter);
    if (!(seconds < stepSeconds() / 2))
        throw FWError("the readout jitter must lie in [0, half a data step), not " + FWParameterCheck::number(seconds) +
                          " s with a data step of " + FWParameterCheck::number(stepSeconds()) + " s",
                      errorLocation("readoutJitterSeconds"));
    setParameter(readoutJitterSeconds_, seconds);
}

void SimulatedPendulum::setSimulateAngleResolution(bool on) { setParameter(simulateAngleResolution_, on); }

void SimulatedPendulum::setAngleResolutionDegrees(double degrees) {
    FWParameterCheck::inRange(*this, "angleResolutionDegrees", "the angle resolution", degrees, smallestPositive,
                              maximumParameter);
    setParameter(angleResolutionDegrees_, degrees);
}

void SimulatedPendulum::setNoiseSeed(qint64 seed) {
    noiseSeed_ = seed;
    noiseRandom_.seed(static_cast<std::mt19937_64::result_type>(seed));
}

void SimulatedPendulum::setMotorCommand(double command) {
    const double c = std::isfinite(command) ? std::clamp(command, -1.0, 1.0) : 0.0;
    commanded_ = c;
    if (!simulateLatency_) {
        pendingCommands_.clear();
        applied_ = c;
        return;
    }
    std::uniform_real_distribution<double> delay(latencyMinimumSeconds_, latencyMaximumSeconds_);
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
        throw FWError("the pendulum state must be finite", errorLocation("angle"));
    theta_ = wrapDegrees(angleDegreesValue);
    omega_ = speedDegreesPerSecondValue;
    pendingCommands_.clear();
    applied_ = commanded_;
    torqueFraction_ = commanded_;
    lastNominalObservation_ = clock_;
    observe();
}

bool SimulatedPendulum::restartAtRest() {
    // The clock restarts too: the sub-step lengths are computed from it, and
    // at a clock of hours their rounding differs from a fresh start's, which
    // is enough for a run to take other decisions than the same run on a
    // freshly loaded setup. So are the latency and jitter sequences.
    clock_ = 0;
    noiseRandom_.seed(static_cast<std::mt19937_64::result_type>(noiseSeed_));
    setMotorCommand(0);
    setState(0, 0);
    return true;
}

double SimulatedPendulum::mechanicalEnergy() const {
    const double omega = omega_ / degreesPerRadian;
    return 0.5 * inertia_ * omega * omega + gravityTorque() * (1 - std::cos(theta_ / degreesPerRadian));
}

double SimulatedPendulum::angularAcceleration(double thetaDegrees, double omegaDegrees) const {
    // The state is kept in degrees so that a saved angle reloads bit for bit;
    // the dynamics are evaluated in SI units.
    const double theta = thetaDegrees / degreesPerRadian;
    const double omega = omegaDegrees / degreesPerRadian;
    const double torque = motorTorque_ * torqueFraction_ - gravityTorque() * std::sin(theta) -
                          viscousFriction_ * omega - coulombFriction_ * std::tanh(omega / coulombSmoothingSpeed);
    return torque / inertia_ * degreesPerRadian;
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
    if (motorTimeConstant_ > 0)
        torqueFraction_ += (applied_ - torqueFraction_) * (1 - std::exp(-h / motorTimeConstant_));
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
    const double longest = stepSeconds() / updatesPerStep_;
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
    if (simulateAngleResolution_)
        angle = wrapDegrees(std::round(angle / angleResolutionDegrees_) * angleResolutionDegrees_);
    observation_.angleDegrees = angle;
    observation_.speedDegreesPerSecond = speedDegreesPerSecond();
    observation_.motorCommand = commanded_;
}

void SimulatedPendulum::step() {
    validate();
    recordObservation(currentObservation());
    const double nominal = lastNominalObservation_ + stepSeconds();
    double jitter = 0;
    if (simulateReadoutJitter_) {
        std::uniform_real_distribution<double> spread(-readoutJitterSeconds_, readoutJitterSeconds_);
        jitter = spread(noiseRandom_);
    }
    advance(std::max(0.0, nominal + jitter - clock_));
    lastNominalObservation_ = nominal;
    observe();
}
