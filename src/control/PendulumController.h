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

    /// @name Links and parameters
    /// The setters throw FWError naming this object and the parameter for a
    /// value outside the range given; the controller stays as it was.
    /// @{
    FactorGraph* graph() const { return graph_; }
    void setGraph(FactorGraph* graph);
    PendulumBaseModel* pendulum() const { return pendulum_; }
    void setPendulum(PendulumBaseModel* pendulum);

    // The names of the pendulum's data variables the controller uses; not
    // empty (whether they exist is checked by validate(): the pendulum may
    // be linked or reconfigured later).
    const QString& angleVariable() const { return angleVariable_; }
    void setAngleVariable(const QString& name);
    const QString& speedVariable() const { return speedVariable_; }
    void setSpeedVariable(const QString& name);
    const QString& motorVariable() const { return motorVariable_; }
    void setMotorVariable(const QString& name);
    const QString& futureAngleVariable() const { return futureAngleVariable_; }
    void setFutureAngleVariable(const QString& name);
    // The five-variable model of §3.2.5: the future speed S+1 set to
    // targetSpeed() (0: come to rest at the target). Empty = not used.
    const QString& futureSpeedVariable() const { return futureSpeedVariable_; }
    void setFutureSpeedVariable(const QString& name);
    // Degrees per second, finite.
    double targetSpeed() const { return targetSpeed_; }
    void setTargetSpeed(double degreesPerSecond);
    // In [-1, 1].
    double defaultMotorCommand() const { return defaultMotorCommand_; }
    void setDefaultMotorCommand(double command);
    // The default points towards the target: |defaultMotorCommand| with the
    // sign of the shortest way to the target (off: the constant default).
    bool defaultTowardsTarget() const { return defaultTowardsTarget_; }
    void setDefaultTowardsTarget(bool on);
    // A distribution whose max - min is at most this fraction of its max is
    // flat; in [0, 1].
    double flatTolerance() const { return flatTolerance_; }
    void setFlatTolerance(double tolerance);
    // The "no information" test for trained graphs whose tables never reach
    // zero (EM lower-bounds entries at 1e-9, so an unseen (A, A+1, S) gives a
    // prior-like, not a flat, P(M)): when the model's probability of the
    // evidence, p(A = a, A+1 = target, S = s [, S+1]) = Z(evidence) / Z, is
    // below this, the command is the default. 0 = off (the flat test only).
    // In [0, 1].
    double minimumEvidenceProbability() const { return minimumEvidenceProbability_; }
    void setMinimumEvidenceProbability(double probability);
    /// @}

    // Checks links and variable names; throws FWError with a clear message.
    void validate() const;

    double chooseCommand(const PendulumBaseModel::Observation& observation, double targetDegrees) override;
    // Clears the values chooseCommand set (A, S, A+1 and S+1 become free),
    // so that the graph shows no stale evidence after a run.
    void clearObservedValues();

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

    void setVariableName(QString& member, const char* parameter, const QString& name, bool mayBeEmpty);

    FactorGraph* graph_ = nullptr;
    PendulumBaseModel* pendulum_ = nullptr;
    QString angleVariable_ = QStringLiteral("A");
    QString speedVariable_ = QStringLiteral("S");
    QString motorVariable_ = QStringLiteral("M");
    QString futureAngleVariable_ = QStringLiteral("A+1");
    QString futureSpeedVariable_;
    double targetSpeed_ = 0.0;
    double defaultMotorCommand_ = 0.0;
    bool defaultTowardsTarget_ = false;
    double flatTolerance_ = 1e-9;
    double minimumEvidenceProbability_ = 0.0;
    std::vector<double> lastDistribution_;
    bool lastWasDefault_ = false;
    double lastEvidenceProbability_ = 0.0;
    std::optional<double> logZUnclamped_;
};
