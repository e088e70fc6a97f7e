#pragma once

#include "control/PendulumPolicy.h"
#include "framework/ExtendedConnectorClass.h"

#include <optional>
#include <vector>

class DataVariable;
class FactorGraph;
class VariableNode;

// The closed-loop controller of §3.2.5: observe A and S, set A+1 to the
// target, infer P(M | A, A+1, S) with belief propagation on the linked
// factor graph, decode a motor command (the M data variable's decoder:
// maximum, mean or circular mean, §3.2.6), apply it; every data step.
//
// The graph's observed variable nodes are linked to the pendulum's data
// variables (A, S, M, A+1). During control M has no value, so its node is
// free; A+1 carries the target. When the inferred distribution is flat — or
// has no support at all, because the state was never seen in training — the
// command is `defaultMotorCommand` (§3.2.8: 0 in experiment (a), the highest
// torque in (b)).
class PendulumController : public ExtendedConnectorClass, public PendulumPolicy {
public:
    explicit PendulumController(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("PendulumController"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    FactorGraph* graph = nullptr;
    PendulumBaseModel* pendulum = nullptr;

    QString angleVariable = QStringLiteral("A");
    QString speedVariable = QStringLiteral("S");
    QString motorVariable = QStringLiteral("M");
    QString futureAngleVariable = QStringLiteral("A+1");
    // The five-variable model of §3.2.5: the future speed S+1 set to
    // `targetSpeed` (0: come to rest at the target). Empty = not used.
    QString futureSpeedVariable;
    double targetSpeed = 0.0;
    double defaultMotorCommand = 0.0;
    // The default points towards the target: |defaultMotorCommand| with the
    // sign of the shortest way to the target (off: the constant default).
    bool defaultTowardsTarget = false;
    // A distribution whose max - min is at most this fraction of its max is flat.
    double flatTolerance = 1e-9;
    // The "no information" test for trained graphs whose tables never reach
    // zero (EM lower-bounds entries at 1e-9, so an unseen (A, A+1, S) gives a
    // prior-like, not a flat, P(M)): when the model's probability of the
    // evidence, p(A = a, A+1 = target, S = s [, S+1]) = Z(evidence) / Z, is
    // below this, the command is the default. 0 = off (the flat test only).
    double minimumEvidenceProbability = 0.0;

    // Checks links and variable names; throws FWError with a clear message.
    void validate() const;

    double chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) override;

    // P(M | observation, target) after the last chooseCommand (empty if flat / unsupported).
    const std::vector<double>& lastMotorDistribution() const { return lastDistribution_; }
    bool lastWasDefault() const { return lastWasDefault_; }
    // p(evidence) of the last chooseCommand (NaN when the test is off).
    double lastEvidenceProbability() const { return lastEvidenceProbability_; }
    // Forgets the cached Z of the unclamped graph (call after training).
    void resetPolicy() override { logZUnclamped_.reset(); }

private:
    DataVariable* dataVariable(const QString& name) const;
    VariableNode* nodeOf(const DataVariable* v) const;
    double fallback(double angle, double target) const;
    double logZUnclamped();

    std::vector<double> lastDistribution_;
    bool lastWasDefault_ = false;
    double lastEvidenceProbability_ = 0.0;
    std::optional<double> logZUnclamped_;
};
