#include "control/PendulumController.h"

#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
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
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph,
                                 QStringLiteral("factor graph:"));
    declareConnectedSerializable(QStringLiteral("pendulum"), QStringLiteral("PendulumBaseModel"), &pendulum,
                                 QStringLiteral("pendulum:"));
}

void PendulumController::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PendulumController")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &graph);
        synchronizeConnectedSerializable(archive, &pendulum);
        archive.synchronize(QStringLiteral("angleVariable"), angleVariable);
        archive.synchronize(QStringLiteral("speedVariable"), speedVariable);
        archive.synchronize(QStringLiteral("motorVariable"), motorVariable);
        archive.synchronize(QStringLiteral("futureAngleVariable"), futureAngleVariable);
        archive.synchronize(QStringLiteral("futureSpeedVariable"), futureSpeedVariable);
        archive.synchronize(QStringLiteral("targetSpeed"), targetSpeed);
        archive.synchronize(QStringLiteral("defaultMotorCommand"), defaultMotorCommand,
                            FWParameterOptions::range(-1, 1));
        archive.synchronize(QStringLiteral("defaultTowardsTarget"), defaultTowardsTarget);
        archive.synchronize(QStringLiteral("flatTolerance"), flatTolerance, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("minimumEvidenceProbability"), minimumEvidenceProbability,
                            FWParameterOptions::range(0, 1));
        archive.closeSection();
    }
}

DataVariable* PendulumController::dataVariable(const QString& name) const {
    return pendulum ? pendulum->variable(name) : nullptr;
}

VariableNode* PendulumController::nodeOf(const DataVariable* v) const {
    if (!graph || !v) return nullptr;
    for (VariableNode* node : graph->variables())
        if (node->evidenceSourceObject() == v) return node;
    return nullptr;
}

void PendulumController::validate() const {
    FWError::Location where = errorLocation();
    if (!graph) throw FWError("no factor graph is linked", where);
    if (!pendulum) throw FWError("no pendulum is linked", where);
    QStringList names = {angleVariable, speedVariable, motorVariable, futureAngleVariable};
    if (!futureSpeedVariable.isEmpty()) names << futureSpeedVariable;
    for (const QString& n : names) {
        DataVariable* v = dataVariable(n);
        if (!v) throw FWError("the pendulum has no data variable '" + n.toStdString() + "'", where);
        if (!nodeOf(v))
            throw FWError("no variable node of the graph is linked to data variable '" + n.toStdString() + "'", where);
    }
}

double PendulumController::fallback(double angle, double target) const {
    if (!defaultTowardsTarget) return defaultMotorCommand;
    const double way = angleDifferenceDegrees(target, angle);
    return way >= 0 ? std::abs(defaultMotorCommand) : -std::abs(defaultMotorCommand);
}

double PendulumController::logZUnclamped() {
    if (!logZUnclamped_) {
        // Z of the model without evidence: every observed variable free.
        std::vector<std::pair<DataVariable*, std::optional<double>>> saved;
        for (VariableNode* node : graph->variables())
            if (auto* v = dynamic_cast<DataVariable*>(node->evidenceSourceObject())) {
                saved.emplace_back(v, v->hasValue() ? std::optional<double>(v->value()) : std::nullopt);
                v->clearValue();
            }
        logZUnclamped_ = graph->runInference().logZ;
        for (auto& [v, value] : saved)
            if (value) v->setValue(*value);
    }
    return *logZUnclamped_;
}

double PendulumController::chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) {
    DataVariable* a = dataVariable(angleVariable);
    DataVariable* s = dataVariable(speedVariable);
    DataVariable* m = dataVariable(motorVariable);
    DataVariable* a1 = dataVariable(futureAngleVariable);
    VariableNode* motorNode = nodeOf(m);
    if (!a || !s || !m || !a1 || !motorNode) validate();  // throws with the reason

    a->setValue(observation.angleDegrees);
    s->setValue(observation.speedDegreesPerSecond);
    a1->setValue(targetDegrees);  // the target is used as if it were the future angle (§3.2.4)
    m->clearValue();              // M is what we ask for
    if (!futureSpeedVariable.isEmpty()) {
        DataVariable* s1 = dataVariable(futureSpeedVariable);
        if (!s1) validate();
        s1->setValue(targetSpeed);
    }
    lastDistribution_.clear();
    lastWasDefault_ = true;
    lastEvidenceProbability_ = std::numeric_limits<double>::quiet_NaN();
    const double z0 = minimumEvidenceProbability > 0 ? logZUnclamped() : 0.0;
    try {
        const double logZ = graph->runInference().logZ;
        lastDistribution_ = graph->marginal(motorNode);
        if (minimumEvidenceProbability > 0) lastEvidenceProbability_ = std::exp(logZ - z0);
    } catch (const FWError&) {
        // Evidence of probability zero: this combination of A, S and A+1
        // never occurred in training — the "flat" case of §3.2.4.
        lastDistribution_.clear();
        lastEvidenceProbability_ = 0;
    }
    const double fallbackCommand = fallback(observation.angleDegrees, targetDegrees);
    if (lastDistribution_.empty()) return fallbackCommand;
    if (minimumEvidenceProbability > 0 && !(lastEvidenceProbability_ >= minimumEvidenceProbability))
        return fallbackCommand;
    const auto [lo, hi] = std::minmax_element(lastDistribution_.begin(), lastDistribution_.end());
    if (!(*hi > 0) || *hi - *lo <= flatTolerance * *hi) return fallbackCommand;
    lastWasDefault_ = false;
    return std::clamp(m->decode(lastDistribution_), -1.0, 1.0);
}
