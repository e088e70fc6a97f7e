#pragma once

#include "control/PendulumEvaluation.h"
#include "framework/ExtendedConnectorClass.h"

#include <QJsonObject>

#include <atomic>
#include <functional>

class FactorGraph;
class GraphTrainer;
class PendulumController;
class PidController;

// One experiment of Chapter 3 as an object of its setup: explore the
// pendulum for training data (if the trace is short), train the graph with
// the trainer, optionally turn the factors at M into CPDs along M (Fig.
// 3.5), evaluate the controller with the protocol of §3.2.8 and, for
// comparison, a PID controller on the same pendulum and target sequence.
// `fgcontrol-cli run` calls run() and writes metrics() as JSON.
class PendulumExperiment : public ExtendedConnectorClass {
public:
    using Log = std::function<void(const QString& line)>;

    explicit PendulumExperiment(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("PendulumExperiment"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    PendulumBaseModel* pendulum = nullptr;
    FactorGraph* graph = nullptr;
    GraphTrainer* trainer = nullptr;
    PendulumController* controller = nullptr;
    PidController* pid = nullptr;
    PendulumEvaluation* evaluation = nullptr;

    QString experimentType = QStringLiteral("single-factor");
    QString description;
    int trainingPoints = 10000;
    int trainingRounds = 1;
    // Train only when the graph is untrained (no training steps done yet).
    bool skipTrainingIfTrained = true;
    // Name of the data variable (normally "M") whose factors become CPDs
    // along its axis after training; empty = keep the JPD.
    QString cpdOutputVariable;

    void validate() const;
    // Runs the whole experiment; throws FWError with a clear message.
    void run(const Log& log = {}, const std::atomic<bool>* cancel = nullptr);

    // {"average_angle_deviation_deg": ..., "training_points": ..., ...}
    const QJsonObject& metrics() const { return metrics_; }
    const PendulumEvaluation::Result& controllerResult() const { return controllerResult_; }
    const PendulumEvaluation::Result& pidResult() const { return pidResult_; }

    // Fig. 3.6: the command the controller infers at speed 0 for every
    // (current angle, target angle) pair of an n x n grid over [0, 360).
    struct FieldSample {
        double angleDegrees, targetDegrees, command;
        bool isDefault;
    };
    std::vector<FieldSample> vectorField(int n = 24);

private:
    QJsonObject metrics_;
    PendulumEvaluation::Result controllerResult_;
    PendulumEvaluation::Result pidResult_;
};
