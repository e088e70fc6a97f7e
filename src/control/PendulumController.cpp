#include "control/PendulumController.h"

#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

REGISTER_SERIALIZABLE(PendulumController, ExtendedConnectorClass)

double angleDifferenceDegrees(double a, double b) {
    double d = std::fmod(a - b, 360.0);
    if (d <= -180.0) d += 360.0;
    if (d > 180.0) d -= 360.0;
    return d;
}

PendulumController::PendulumController(const QString& name, FWSerializable* parent)
    : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph_,
                                 QStringLiteral("factor graph:"));
    declareConnectedSerializable(QStringLiteral("pendulum"), QStringLiteral("PendulumBaseModel"), &pendulum_,
                                 QStringLiteral("pendulum:"));
}

void PendulumController::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PendulumController")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &graph_);
        synchronizeConnectedSerializable(archive, &pendulum_);
        QString angle = angleVariable_, speed = speedVariable_, motor = motorVariable_;
        QString futureAngle = futureAngleVariable_, futureSpeed = futureSpeedVariable_;
        double targetSpeed = targetSpeed_, defaultCommand = defaultMotorCommand_;
        bool towardsTarget = defaultTowardsTarget_;
        double flat = flatTolerance_, minimumEvidence = minimumEvidenceProbability_;
        archive.synchronize(QStringLiteral("angleVariable"), angle);
        archive.synchronize(QStringLiteral("speedVariable"), speed);
        archive.synchronize(QStringLiteral("motorVariable"), motor);
        archive.synchronize(QStringLiteral("futureAngleVariable"), futureAngle);
        archive.synchronize(QStringLiteral("futureSpeedVariable"), futureSpeed);
        archive.synchronize(QStringLiteral("targetSpeed"), targetSpeed);
        archive.synchronize(QStringLiteral("defaultMotorCommand"), defaultCommand, FWParameterOptions::range(-1, 1));
        archive.synchronize(QStringLiteral("defaultTowardsTarget"), towardsTarget);
        archive.synchronize(QStringLiteral("flatTolerance"), flat, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("minimumEvidenceProbability"), minimumEvidence,
                            FWParameterOptions::range(0, 1));
        archive.closeSection();
        if (archive.isLoading()) {
            setAngleVariable(angle);
            setSpeedVariable(speed);
            setMotorVariable(motor);
            setFutureAngleVariable(futureAngle);
            setFutureSpeedVariable(futureSpeed);
            setTargetSpeed(targetSpeed);
            setDefaultMotorCommand(defaultCommand);
            setDefaultTowardsTarget(towardsTarget);
            setFlatTolerance(flat);
            setMinimumEvidenceProbability(minimumEvidence);
        }
    }
}

void PendulumController::setGraph(FactorGraph* graph) {
    setConnectedSerializable(QStringLiteral("graph"), graph);
}

void PendulumController::setPendulum(PendulumBaseModel* pendulum) {
    setConnectedSerializable(QStringLiteral("pendulum"), pendulum);
}

void PendulumController::setVariableName(QString& member, const char* parameter, const QString& name,
                                         bool mayBeEmpty) {
    if (!mayBeEmpty) FWParameterCheck::notEmpty(*this, parameter, "the data variable's name", name);
    if (name == member) return;
    member = name;
    contentsChanged();
}

void PendulumController::setAngleVariable(const QString& name) {
    setVariableName(angleVariable_, "angleVariable", name, false);
}
void PendulumController::setSpeedVariable(const QString& name) {
    setVariableName(speedVariable_, "speedVariable", name, false);
}
void PendulumController::setMotorVariable(const QString& name) {
    setVariableName(motorVariable_, "motorVariable", name, false);
}
void PendulumController::setFutureAngleVariable(const QString& name) {
    setVariableName(futureAngleVariable_, "futureAngleVariable", name, false);
}
void PendulumController::setFutureSpeedVariable(const QString& name) {
    setVariableName(futureSpeedVariable_, "futureSpeedVariable", name, true);
}

void PendulumController::setTargetSpeed(double degreesPerSecond) {
    FWParameterCheck::finite(*this, "targetSpeed", "the target speed", degreesPerSecond);
    if (degreesPerSecond == targetSpeed_) return;
    targetSpeed_ = degreesPerSecond;
    contentsChanged();
}

void PendulumController::setDefaultMotorCommand(double command) {
    FWParameterCheck::inRange(*this, "defaultMotorCommand", "the default motor command", command, -1, 1);
    if (command == defaultMotorCommand_) return;
    defaultMotorCommand_ = command;
    contentsChanged();
}

void PendulumController::setDefaultTowardsTarget(bool on) {
    if (on == defaultTowardsTarget_) return;
    defaultTowardsTarget_ = on;
    contentsChanged();
}

void PendulumController::setFlatTolerance(double tolerance) {
    FWParameterCheck::inRange(*this, "flatTolerance", "the flat tolerance", tolerance, 0, 1);
    if (tolerance == flatTolerance_) return;
    flatTolerance_ = tolerance;
    contentsChanged();
}

void PendulumController::setMinimumEvidenceProbability(double probability) {
    FWParameterCheck::inRange(*this, "minimumEvidenceProbability", "the minimum evidence probability", probability, 0,
                              1);
    if (probability == minimumEvidenceProbability_) return;
    minimumEvidenceProbability_ = probability;
    contentsChanged();
}

DataVariable* PendulumController::dataVariable(const QString& name) const {
    return pendulum_ ? pendulum_->variable(name) : nullptr;
}

VariableNode* PendulumController::nodeOf(const DataVariable* v) const {
    if (!graph_ || !v) return nullptr;
    for (VariableNode* node : graph_->variables())
        if (node->evidenceSourceObject() == v) return node;
    return nullptr;
}

void PendulumController::validate() const {
    FWError::Location where = errorLocation();
    if (!graph_) throw FWError("no factor graph is linked", where);
    if (!pendulum_) throw FWError("no pendulum is linked", where);
    QStringList names = {angleVariable_, speedVariable_, motorVariable_, futureAngleVariable_};
    if (!futureSpeedVariable_.isEmpty()) names << futureSpeedVariable_;
    for (const QString& n : names) {
        DataVariable* v = dataVariable(n);
        if (!v) throw FWError("the pendulum has no data variable '" + n.toStdString() + "'", where);
        if (!nodeOf(v))
            throw FWError("no variable node of the graph is linked to data variable '" + n.toStdString() + "'", where);
    }
}

double PendulumController::fallback(double angle, double target) const {
    if (!defaultTowardsTarget_) return defaultMotorCommand_;
    const double way = angleDifferenceDegrees(target, angle);
    return way >= 0 ? std::abs(defaultMotorCommand_) : -std::abs(defaultMotorCommand_);
}

double PendulumController::logZUnclamped() {
    if (!logZUnclamped_) {
        // Z of the model without evidence: every observed variable free.
        std::vector<std::pair<DataVariable*, std::optional<double>>> saved;
        for (VariableNode* node : graph_->variables())
            if (auto* v = dynamic_cast<DataVariable*>(node->evidenceSourceObject())) {
                saved.emplace_back(v, v->hasValue() ? std::optional<double>(v->value()) : std::nullopt);
                v->clearValue();
            }
        logZUnclamped_ = graph_->runInference().logZ;
        for (auto& [v, value] : saved)
            if (value) v->setValue(*value);
    }
    return *logZUnclamped_;
}

void PendulumController::clearObservedValues() {
    for (const QString* name : {&angleVariable_, &speedVariable_, &futureAngleVariable_, &futureSpeedVariable_})
        if (DataVariable* v = name->isEmpty() ? nullptr : dataVariable(*name)) v->clearValue();
}

double PendulumController::chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) {
    DataVariable* a = dataVariable(angleVariable_);
    DataVariable* s = dataVariable(speedVariable_);
    DataVariable* m = dataVariable(motorVariable_);
    DataVariable* a1 = dataVariable(futureAngleVariable_);
    VariableNode* motorNode = nodeOf(m);
    if (!a || !s || !m || !a1 || !motorNode) validate();  // throws with the reason

    a->setValue(observation.angleDegrees);
    s->setValue(observation.speedDegreesPerSecond);
    a1->setValue(targetDegrees);  // the target is used as if it were the future angle (§3.2.4)
    m->clearValue();              // M is what we ask for
    if (!futureSpeedVariable_.isEmpty()) {
        DataVariable* s1 = dataVariable(futureSpeedVariable_);
        if (!s1) validate();
        s1->setValue(targetSpeed_);
    }
    lastDistribution_.clear();
    lastWasDefault_ = true;
    lastEvidenceProbability_ = std::numeric_limits<double>::quiet_NaN();
    const double z0 = minimumEvidenceProbability_ > 0 ? logZUnclamped() : 0.0;
    try {
        const double logZ = graph_->runInference().logZ;
        lastDistribution_ = graph_->marginal(motorNode);
        if (minimumEvidenceProbability_ > 0) lastEvidenceProbability_ = std::exp(logZ - z0);
    } catch (const FWError&) {
        // Evidence of probability zero: this combination of A, S and A+1
        // never occurred in training — the "flat" case of §3.2.4.
        lastDistribution_.clear();
        lastEvidenceProbability_ = 0;
    }
    const double fallbackCommand = fallback(observation.angleDegrees, targetDegrees);
    if (lastDistribution_.empty()) return fallbackCommand;
    if (minimumEvidenceProbability_ > 0 && !(lastEvidenceProbability_ >= minimumEvidenceProbability_))
        return fallbackCommand;
    const auto [lo, hi] = std::minmax_element(lastDistribution_.begin(), lastDistribution_.end());
    if (!(*hi > 0) || *hi - *lo <= flatTolerance_ * *hi) return fallbackCommand;
    lastWasDefault_ = false;
    return std::clamp(m->decode(lastDistribution_), -1.0, 1.0);
}
