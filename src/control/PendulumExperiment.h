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

    /// @name Links and parameters
    /// The setters throw FWError naming this object and the parameter for a
    /// value outside the range given; the experiment stays as it was.
    /// @{
    PendulumBaseModel* pendulum() const { return pendulum_; }
    void setPendulum(PendulumBaseModel* pendulum);
    FactorGraph* graph() const { return graph_; }
    void setGraph(FactorGraph* graph);
    GraphTrainer* trainer() const { return trainer_; }
    void setTrainer(GraphTrainer* trainer);
    PendulumController* controller() const { return controller_; }
    void setController(PendulumController* controller);
    // The baseline; null = none.
    PidController* pid() const { return pid_; }
    void setPid(PidController* pid);
    PendulumEvaluation* evaluation() const { return evaluation_; }
    void setEvaluation(PendulumEvaluation* evaluation);

    // Free text for the reader of the setup and of the results.
    const QString& experimentType() const { return experimentType_; }
    void setExperimentType(const QString& type);
    const QString& description() const { return description_; }
    void setDescription(const QString& text);
    // In [1, maximumTrainingPoints].
    int trainingPoints() const { return trainingPoints_; }
    void setTrainingPoints(int points);
    // In [0, maximumTrainingRounds] (0: no training).
    int trainingRounds() const { return trainingRounds_; }
    void setTrainingRounds(int rounds);
    // Train only when the graph is untrained (no training steps done yet).
    bool skipTrainingIfTrained() const { return skipTrainingIfTrained_; }
    void setSkipTrainingIfTrained(bool skip);
    // Name of the data variable (normally "M") whose factors become CPDs
    // along its axis after training; empty = keep the JPD.
    const QString& cpdOutputVariable() const { return cpdOutputVariable_; }
    void setCpdOutputVariable(const QString& name);
    /// @}

    static constexpr int maximumTrainingPoints = 100000000;
    static constexpr int maximumTrainingRounds = 1000000;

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
    PendulumBaseModel* pendulum_ = nullptr;
    FactorGraph* graph_ = nullptr;
    GraphTrainer* trainer_ = nullptr;
    PendulumController* controller_ = nullptr;
    PidController* pid_ = nullptr;
    PendulumEvaluation* evaluation_ = nullptr;
    QString experimentType_ = QStringLiteral("single-factor");
    QString description_;
    int trainingPoints_ = 10000;
    int trainingRounds_ = 1;
    bool skipTrainingIfTrained_ = true;
    QString cpdOutputVariable_;
    QJsonObject metrics_;
    PendulumEvaluation::Result controllerResult_;
    PendulumEvaluation::Result pidResult_;
};
