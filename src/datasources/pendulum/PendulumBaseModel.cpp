#include "datasources/pendulum/PendulumBaseModel.h"

#include "datasources/DataVariable.h"
#include "datasources/pendulum/PendulumDeviceWatch.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>

REGISTER_ABSTRACT_SERIALIZABLE(PendulumBaseModel, DataModel)

namespace {
const QString angleVariable = QStringLiteral("A");
const QString speedVariable = QStringLiteral("S");
const QString motorVariable = QStringLiteral("M");
const QString futureAngleVariable = QStringLiteral("A+1");
}  // namespace

PendulumBaseModel::PendulumBaseModel(const QString& name, FWSerializable* parent) : DataModel(name, parent) {}

QStringList PendulumBaseModel::quantities() const {
    return {QStringLiteral("angle"), QStringLiteral("speed"), QStringLiteral("motor")};
}

QString PendulumBaseModel::status() const { return QStringLiteral("ok"); }

void PendulumBaseModel::serializeParameters(FWParameterSynchronizationInterface& archive) {
    DataModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PendulumBaseModel")) == ARCHIVE_OK) {
        double shift = futureShiftSeconds_;
        archive.synchronize(QStringLiteral("futureShiftSeconds"), shift, FWParameterOptions::range(1e-6, 3600));
        double speed = maximumSpeed_;
        archive.synchronize(QStringLiteral("maximumSpeed"), speed, FWParameterOptions::range(1e-6, 1e6));
        archive.synchronize(QStringLiteral("recording"), recording_);
        int recorded = recordedSteps();
        archive.synchronize(QStringLiteral("recordedTimesteps"), recorded, FWParameterOptions::readOnlyValue());
        int trainingSteps = timeStepsUsedForTraining_;
        archive.synchronize(QStringLiteral("timeStepsUsedForTraining"), trainingSteps, FWParameterOptions::atLeast(0));
        double changeProbability = explorationChangeProbability_;
        archive.synchronize(QStringLiteral("explorationChangeProbability"), changeProbability,
                            FWParameterOptions::range(0, 1));
        qint64 seed = explorationSeed_;
        archive.synchronize(QStringLiteral("explorationSeed"), seed);
        int angleBins = explorationAngleBins_, speedBins = explorationSpeedBins_, motorBins = explorationMotorBins_;
        archive.synchronize(QStringLiteral("explorationAngleBins"), angleBins,
                            FWParameterOptions::range(1, maximumExplorationAngleBins));
        archive.synchronize(QStringLiteral("explorationSpeedBins"), speedBins,
                            FWParameterOptions::range(1, maximumExplorationBins));
        archive.synchronize(QStringLiteral("explorationMotorBins"), motorBins,
                            FWParameterOptions::range(2, maximumExplorationBins));
        archive.closeSection();
        if (archive.isLoading()) {
            // The loaded variables carry their own time shifts; only the
            // parameter is restored here, not pushed into "A+1".
            futureShiftSeconds_ = shift;
            maximumSpeed_ = speed;
            setTimeStepsUsedForTraining(trainingSteps);
            setExplorationChangeProbability(changeProbability);
            setExplorationAngleBins(angleBins);
            setExplorationSpeedBins(speedBins);
            setExplorationMotorBins(motorBins);
            if (seed != explorationSeed_) setExplorationSeed(seed);
        }
    }
}

void PendulumBaseModel::setFutureShiftSeconds(double seconds) {
    if (!(seconds > 0) || !std::isfinite(seconds))
        throw FWError("the future shift must be a positive number of seconds", errorLocation("futureShiftSeconds"));
    const double previous = futureShiftSeconds_;
    futureShiftSeconds_ = seconds;
    if (DataVariable* future = variable(futureAngleVariable)) {
        try {
            future->setTimeShift(futureTimeShift());
        } catch (...) {
            futureShiftSeconds_ = previous;  // a shift "A+1" cannot take
            throw;
        }
    }
    contentsChanged();
}

int PendulumBaseModel::futureTimeShift() const {
    return std::max(1, static_cast<int>(std::lround(futureShiftSeconds_ / stepSeconds())));
}

void PendulumBaseModel::setMaximumSpeed(double degreesPerSecond) {
    if (!(degreesPerSecond > 0) || !std::isfinite(degreesPerSecond))
        throw FWError("the maximum speed must be positive", errorLocation("maximumSpeed"));
    maximumSpeed_ = degreesPerSecond;
    visits_.clear();  // the speed bins moved
    contentsChanged();
}

double PendulumBaseModel::motorCommandOfBin(int bin, int bins) {
    if (bins < 2) return 0;
    return -1.0 + 2.0 * bin / (bins - 1);
}

int PendulumBaseModel::motorBinOf(double command, int bins) {
    if (bins < 2 || !std::isfinite(command)) return 0;
    const double position = (std::clamp(command, -1.0, 1.0) + 1.0) / 2.0 * (bins - 1);
    return std::clamp(static_cast<int>(std::lround(position)), 0, bins - 1);
}

std::vector<DataVariable*> PendulumBaseModel::createStandardVariables(int angleStates, int speedStates,
                                                                      int motorStates) {
    if (angleStates < 2 || speedStates < 2 || motorStates < 2)
        throw FWError("the standard variables need at least 2 states each (got A " + std::to_string(angleStates) +
                          ", S " + std::to_string(speedStates) + ", M " + std::to_string(motorStates) + ")",
                      errorLocation());
    // M's range reaches half a state beyond +-1 so that its state centres are
    // exactly -1, ..., 1: a decoded maximum is then a command the
    // exploration applied, including the full torque (experiment (b)).
    const double halfMotorState = 1.0 / (motorStates - 1);
    struct Spec {
        QString name, quantity;
        int states;
        double minimum, maximum;
        bool circular;
        int timeShift;
    };
    const Spec specs[] = {
        {angleVariable, QStringLiteral("angle"), angleStates, 0, 360, true, 0},
        {speedVariable, QStringLiteral("speed"), speedStates, -maximumSpeed_, maximumSpeed_, false, 0},
        {motorVariable, QStringLiteral("motor"), motorStates, -1 - halfMotorState, 1 + halfMotorState, false, 0},
        {futureAngleVariable, QStringLiteral("angle"), angleStates, 0, 360, true, futureTimeShift()},
    };
    std::vector<DataVariable*> created;
    for (const Spec& spec : specs) {
        DataVariable* v = variable(spec.name);
        if (!v) {
            v = addVariable(spec.name, spec.quantity, spec.states, spec.minimum, spec.maximum, spec.circular,
                            spec.timeShift);
        } else {
            v->setQuantity(spec.quantity);
            v->setStates(spec.states);
            v->setRange(spec.minimum, spec.maximum);
            v->setCircular(spec.circular);
            v->setTimeShift(spec.timeShift);
        }
        created.push_back(v);
    }
    contentsChanged();
    return created;
}

void PendulumBaseModel::recordObservation(const Observation& observation) {
    if (!recording_) return;
    appendDataPoint({observation.angleDegrees, observation.speedDegreesPerSecond, observation.motorCommand});
}

void PendulumBaseModel::setExplorationSeed(qint64 seed) {
    explorationSeed_ = seed;
    resetExploration();
}

void PendulumBaseModel::resetExploration() {
    explorationRandom_.seed(static_cast<std::mt19937_64::result_type>(explorationSeed_));
    visits_.clear();
}

void PendulumBaseModel::setTimeStepsUsedForTraining(int steps) {
    if (steps < 0)
        throw FWError("the number of time steps used for training must not be negative (0 = all), not " +
                          std::to_string(steps),
                      errorLocation("timeStepsUsedForTraining"));
    if (steps == timeStepsUsedForTraining_) return;
    timeStepsUsedForTraining_ = steps;
    contentsChanged();
}

void PendulumBaseModel::setExplorationChangeProbability(double probability) {
    FWParameterCheck::inRange(*this, "explorationChangeProbability", "the change probability", probability, 0, 1);
    if (probability == explorationChangeProbability_) return;
    explorationChangeProbability_ = probability;
    contentsChanged();
}

void PendulumBaseModel::setExplorationBin(int& member, int bins) {
    if (bins == member) return;
    member = bins;
    visits_.clear();  // the bins moved
    contentsChanged();
}

void PendulumBaseModel::setExplorationAngleBins(int bins) {
    FWParameterCheck::inRange(*this, "explorationAngleBins", "the number of angle bins", bins, 1,
                              maximumExplorationAngleBins);
    setExplorationBin(explorationAngleBins_, bins);
}

void PendulumBaseModel::setExplorationSpeedBins(int bins) {
    FWParameterCheck::inRange(*this, "explorationSpeedBins", "the number of speed bins", bins, 1,
                              maximumExplorationBins);
    setExplorationBin(explorationSpeedBins_, bins);
}

void PendulumBaseModel::setExplorationMotorBins(int bins) {
    FWParameterCheck::inRange(*this, "explorationMotorBins", "the number of motor bins", bins, 2,
                              maximumExplorationBins);
    setExplorationBin(explorationMotorBins_, bins);
}

std::size_t PendulumBaseModel::histogramIndex(double angleDegrees, double speedDegreesPerSecond,
                                              int motorBin) const {
    double wrapped = std::fmod(angleDegrees, 360.0);
    if (wrapped < 0) wrapped += 360.0;
    const int angleBin =
        std::clamp(static_cast<int>(wrapped / 360.0 * explorationAngleBins_), 0, explorationAngleBins_ - 1);
    const double speedPosition = (speedDegreesPerSecond + maximumSpeed_) / (2 * maximumSpeed_);
    const int speedBin = std::isfinite(speedPosition)
                             ? std::clamp(static_cast<int>(speedPosition * explorationSpeedBins_), 0,
                                          explorationSpeedBins_ - 1)
                             : 0;
    return (static_cast<std::size_t>(angleBin) * static_cast<std::size_t>(explorationSpeedBins_) +
            static_cast<std::size_t>(speedBin)) *
               static_cast<std::size_t>(explorationMotorBins_) +
           static_cast<std::size_t>(motorBin);
}

int PendulumBaseModel::explorationVisits(double angleDegrees, double speedDegreesPerSecond, int motorBin) const {
    if (visits_.empty() || motorBin < 0 || motorBin >= explorationMotorBins_) return 0;
    return visits_[histogramIndex(angleDegrees, speedDegreesPerSecond, motorBin)];
}

void PendulumBaseModel::prepareExploration() {
    if (needsConnection() && !isOperational()) connectDevice();
}

int PendulumBaseModel::explore(int steps) {
    const std::size_t histogramSize = static_cast<std::size_t>(explorationAngleBins_) *
                                      static_cast<std::size_t>(explorationSpeedBins_) *
                                      static_cast<std::size_t>(explorationMotorBins_);
    if (visits_.size() != histogramSize) visits_.assign(histogramSize, 0);

    // A dead device (PendulumDeviceWatch) ends the exploration with an
    // error; stale values never enter the trace (a step records only an
    // observation it made), and what was recorded stays.
    PendulumDeviceWatch watch(*this, "exploration");
    const bool wasRecording = recording_;
    recording_ = true;
    const int startSteps = recordedSteps();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> weights(static_cast<std::size_t>(explorationMotorBins_));
    try {
        while (recordedSteps() - startSteps < steps) {
            const Observation now = currentObservation();
            if (unit(explorationRandom_) < explorationChangeProbability_) {
                // Bias towards the commands least applied in this state bin.
                for (int bin = 0; bin < explorationMotorBins_; ++bin)
                    weights[static_cast<std::size_t>(bin)] =
                        1.0 / (1.0 + visits_[histogramIndex(now.angleDegrees, now.speedDegreesPerSecond, bin)]);
                std::discrete_distribution<int> choose(weights.begin(), weights.end());
                setMotorCommand(motorCommandOfBin(choose(explorationRandom_), explorationMotorBins_));
            }
            const int appliedBin = motorBinOf(motorCommand(), explorationMotorBins_);
            const int before = recordedSteps();
            step();
            if (recordedSteps() > before)
                ++visits_[histogramIndex(now.angleDegrees, now.speedDegreesPerSecond, appliedBin)];
            watch.afterStep(recordedSteps() - startSteps, steps, "data points recorded");
        }
    } catch (...) {
        recording_ = wasRecording;
        contentsChanged();
        throw;
    }
    recording_ = wasRecording;
    contentsChanged();
    return recordedSteps() - startSteps;
}
