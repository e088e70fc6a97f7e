#include "datasources/katana/KatanaBaseModel.h"

#include "datasources/DataVariable.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>

REGISTER_ABSTRACT_SERIALIZABLE(KatanaBaseModel, DataModel)

namespace {
// Encoder rounding leaves a recorded angle up to half a count (< 1e-4 rad)
// outside the range it was clamped into.
constexpr double traceRangeTolerance = 1e-3;
// A reaching move that has not arrived after this long is given up.
constexpr double longestReachingMoveSeconds = 10;
// Steps without an observation after which a recording run stops: 2 s of a
// device that does not answer.
constexpr int stepsWithoutObservationTolerated = 50;

double unitFromBits(std::mt19937_64& random) { return double(random() >> 11) * 0x1.0p-53; }
}  // namespace

KatanaBaseModel::KatanaBaseModel(const QString& name, FWSerializable* parent) : DataModel(name, parent) {
    setStepSeconds(0.04);
}

QStringList KatanaBaseModel::quantities() const {
    return {QStringLiteral("a1"),        QStringLiteral("a2"),        QStringLiteral("a3"),
            QStringLiteral("a4"),        QStringLiteral("x"),         QStringLiteral("y"),
            QStringLiteral("z"),         QStringLiteral("target_a1"), QStringLiteral("target_a2"),
            QStringLiteral("target_a3"), QStringLiteral("target_a4")};
}

QStringList KatanaBaseModel::standardVariableNames() {
    return {QStringLiteral("X"),  QStringLiteral("Y"),  QStringLiteral("Z"), QStringLiteral("A1"),
            QStringLiteral("A2"), QStringLiteral("A3"), QStringLiteral("A4")};
}

QString KatanaBaseModel::status() const { return QStringLiteral("ok"); }

void KatanaBaseModel::serializeParameters(FWParameterSynchronizationInterface& archive) {
    DataModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("KatanaBaseModel")) == ARCHIVE_OK) {
        const auto length = FWParameterOptions::range(0, 10000);
        double tableMargin = limits_.tableMargin, baseColumnRadius = limits_.baseColumnRadius;
        double selfClearance = limits_.selfClearance;
        archive.synchronize(QStringLiteral("tableMargin"), tableMargin, length);
        archive.synchronize(QStringLiteral("baseColumnRadius"), baseColumnRadius, length);
        archive.synchronize(QStringLiteral("selfClearance"), selfClearance, length);
        archive.synchronize(QStringLiteral("recording"), recording_);
        int recorded = recordedSteps();
        archive.synchronize(QStringLiteral("recordedTimesteps"), recorded, FWParameterOptions::readOnlyValue());
        archive.closeSection();
        if (archive.isLoading()) {
            setTableMargin(tableMargin);
            setBaseColumnRadius(baseColumnRadius);
            setSelfClearance(selfClearance);
        }
    }
}

void KatanaBaseModel::setLimit(double& member, const char* parameter, double millimetres) {
    FWParameterCheck::inRange(*this, parameter, "the length (mm)", millimetres, 0, 10000);
    FWParameterCheck::assign(*this, member, millimetres);
}

void KatanaBaseModel::setTableMargin(double millimetres) { setLimit(limits_.tableMargin, "tableMargin", millimetres); }
void KatanaBaseModel::setBaseColumnRadius(double millimetres) {
    setLimit(limits_.baseColumnRadius, "baseColumnRadius", millimetres);
}
void KatanaBaseModel::setSelfClearance(double millimetres) {
    setLimit(limits_.selfClearance, "selfClearance", millimetres);
}

bool KatanaBaseModel::moveTo(const katana::JointAngles& requested) {
    for (int j = 0; j < katana::jointCount; ++j)
        if (!std::isfinite(requested[j]))
            throw FWError("target angle " + std::string(katana::joints()[j].name) + " is not a number",
                          errorLocation());
    const katana::JointAngles from = jointAngles();
    const katana::JointAngles wanted = katana::clampToRanges(requested);
    const double t = katana::safeFractionOfPath(from, wanted, limits_);
    katana::JointAngles allowed = t >= 1 ? wanted : katana::interpolate(from, wanted, t);
    lastMoveStopped_ = t < 1;
    lastStopReason_.clear();
    if (lastMoveStopped_) {
        // Name the collision the rest of the path would have caused.
        const double step = std::min(1.0, t + 0.01);
        lastStopReason_ = QString::fromStdString(katana::collisionOf(katana::interpolate(from, wanted, step), limits_));
        if (lastStopReason_.isEmpty()) lastStopReason_ = QString::fromStdString(katana::collisionOf(from, limits_));
    }
    sendTargetAngles(allowed);
    target_ = allowed;
    return !lastMoveStopped_;
}

void KatanaBaseModel::stop() {
    const katana::JointAngles here = jointAngles();
    sendTargetAngles(here);
    target_ = here;
}

void KatanaBaseModel::recordObservation() {
    if (!recording_) return;
    const katana::JointAngles q = jointAngles();
    const katana::Point tip = katana::tipPosition(q);
    appendDataPoint({q[0], q[1], q[2], q[3], tip.x, tip.y, tip.z, target_[0], target_[1], target_[2], target_[3]});
}

katana::JointAngles KatanaBaseModel::recordedAngles(int step) const {
    return {recorded(step, A1Column), recorded(step, A2Column), recorded(step, A3Column), recorded(step, A4Column)};
}

katana::Point KatanaBaseModel::recordedTip(int step) const {
    return {recorded(step, XColumn), recorded(step, YColumn), recorded(step, ZColumn)};
}

void KatanaBaseModel::validateTrace() const {
    const int steps = recordedSteps();
    for (int k = 0; k < steps; ++k)
        for (int j = 0; j < katana::jointCount; ++j) {
            const katana::JointSpec& s = katana::joints()[j];
            const double a = recorded(k, A1Column + j);
            if (!(a >= s.minimum - traceRangeTolerance && a <= s.maximum + traceRangeTolerance))
                throw FWError("recorded step " + std::to_string(k) + ": angle " + s.name + " = " +
                                  FWParameterCheck::number(a) + " rad lies outside the joint range [" +
                                  FWParameterCheck::number(s.minimum) + ", " + FWParameterCheck::number(s.maximum) +
                                  "]",
                              errorLocation());
        }
}

std::vector<DataVariable*> KatanaBaseModel::createStandardVariables(int states) {
    if (states < 2)
        throw FWError("the standard variables need at least 2 states, not " + std::to_string(states),
                      errorLocation());
    struct Spec {
        QString name, quantity;
        double minimum, maximum;
    };
    const double lowest = -katana::basePlateDepth + limits_.tableMargin;
    std::vector<Spec> specs = {
        {QStringLiteral("X"), QStringLiteral("x"), -katana::reach, katana::reach},
        {QStringLiteral("Y"), QStringLiteral("y"), -katana::reach, katana::reach},
        {QStringLiteral("Z"), QStringLiteral("z"), lowest, katana::reach},
    };
    for (int j = 0; j < katana::jointCount; ++j) {
        const katana::JointSpec& s = katana::joints()[j];
        specs.push_back({QString::fromLatin1(s.name), QStringLiteral("a%1").arg(j + 1), s.minimum, s.maximum});
    }
    std::vector<DataVariable*> created;
    for (const Spec& spec : specs) {
        DataVariable* v = variable(spec.name);
        if (!v) {
            v = addVariable(spec.name, spec.quantity, states, spec.minimum, spec.maximum);
        } else {
            v->setQuantity(spec.quantity);
            v->setStates(states);
            v->setRange(spec.minimum, spec.maximum);
            v->setCircular(false);
            v->setTimeShift(0);
        }
        v->setEncoding(DataVariable::Encoding::SingleState);
        v->setDecoder(DataVariable::Decoder::Mean);
        created.push_back(v);
    }
    contentsChanged();
    return created;
}

katana::JointAngles KatanaBaseModel::randomSafePose(std::mt19937_64& random) const {
    for (;;) {
        katana::JointAngles q{};
        for (int j = 0; j < katana::jointCount; ++j) {
            const katana::JointSpec& s = katana::joints()[j];
            q[j] = s.minimum + (s.maximum - s.minimum) * unitFromBits(random);
        }
        if (isSafe(q)) return q;
    }
}

void KatanaBaseModel::prepareExploration() {
    if (needsConnection() && !isOperational()) connectDevice();
}

int KatanaBaseModel::explorePoints(int points, qint64 seed) {
    const int recorded = recordReachingMovements(points, seed);
    if (recordedSteps() > 0) {
        const int last = recordedSteps() - 1;
        std::vector<double> pose;
        for (int column = 0; column < quantities().size(); ++column) pose.push_back(this->recorded(last, column));
        setLiveValues(pose);
        contentsChanged();
    }
    return recorded;
}

int KatanaBaseModel::recordReachingMovements(int points, qint64 seed) {
    if (points < 0) throw FWError("the number of points must not be negative", errorLocation());
    if (!isOperational())
        throw FWError("cannot record reaching movements: " + status().toStdString(), errorLocation());
    std::mt19937_64 random(static_cast<std::uint64_t>(seed));
    const bool wasRecording = recording_;
    recording_ = true;
    const int start = recordedSteps();
    int silentSteps = 0;
    try {
        while (recordedSteps() - start < points) {
            const katana::JointAngles goal = randomSafePose(random);
            const double speedFraction = 0.3 + 0.7 * unitFromBits(random);
            // A slower move: a nearer target on the same line each call.
            const katana::JointAngles from = jointAngles();
            const double seconds = katana::linearMoveSeconds(from, goal, speedFraction);
            const int calls = std::max(1, static_cast<int>(std::ceil(seconds / stepSeconds())));
            const int limit = static_cast<int>(std::ceil(longestReachingMoveSeconds / stepSeconds()));
            for (int k = 1; k <= std::min(calls, limit) && recordedSteps() - start < points; ++k) {
                if (!moveTo(katana::interpolate(from, goal, double(k) / calls))) break;
                const int before = recordedSteps();
                step();
                silentSteps = recordedSteps() > before ? 0 : silentSteps + 1;
                if (silentSteps > stepsWithoutObservationTolerated || !isOperational())
                    throw FWError("recording stopped after " + std::to_string(recordedSteps() - start) +
                                      " points: " + status().toStdString(),
                                  errorLocation());
            }
        }
    } catch (...) {
        recording_ = wasRecording;
        contentsChanged();
        throw;
    }
    recording_ = wasRecording;
    contentsChanged();
    return recordedSteps() - start;
}
