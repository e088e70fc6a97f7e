#pragma once

#include "control/katana/KatanaEvaluation.h"
#include "framework/ExtendedConnectorClass.h"

#include <QJsonObject>

#include <atomic>
#include <functional>

class FactorGraph;
class GraphTrainer;
class KatanaBaseModel;
class KatanaController;

// The arm experiment of §3.7 as an object of its setup: record reaching
// movements for training data (if the arm's trace is short), train the
// kinematics graph (Fig. 3.20) with the trainer's EM, evaluate the
// iterative controller (§3.7.3) on the evaluation's targets and, for
// comparison, the numeric IK baseline (KDL) on the same arm and targets.
// `fgcontrol-cli run` calls run() and writes metrics() as JSON.
class KatanaExperiment : public ExtendedConnectorClass {
public:
    using Log = std::function<void(const QString& line)>;

    explicit KatanaExperiment(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("KatanaExperiment"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Links and parameters (setters throw FWError naming the parameter)
    /// @{
    KatanaBaseModel* arm() const { return arm_; }
    void setArm(KatanaBaseModel* arm);
    FactorGraph* graph() const { return graph_; }
    void setGraph(FactorGraph* graph);
    GraphTrainer* trainer() const { return trainer_; }
    void setTrainer(GraphTrainer* trainer);
    KatanaController* controller() const { return controller_; }
    void setController(KatanaController* controller);
    KatanaEvaluation* evaluation() const { return evaluation_; }
    void setEvaluation(KatanaEvaluation* evaluation);
    const QString& description() const { return description_; }
    void setDescription(const QString& text);
    // In [1, maximumTrainingPoints].
    int trainingPoints() const { return trainingPoints_; }
    void setTrainingPoints(int points);
    // In [0, maximumTrainingRounds].
    int trainingRounds() const { return trainingRounds_; }
    void setTrainingRounds(int rounds);
    qint64 recordingSeed() const { return recordingSeed_; }
    void setRecordingSeed(qint64 seed);
    bool skipTrainingIfTrained() const { return skipTrainingIfTrained_; }
    void setSkipTrainingIfTrained(bool skip);
    // Evaluate the KDL baseline too.
    bool runBaseline() const { return runBaseline_; }
    void setRunBaseline(bool on);
    /// @}

    static constexpr int maximumTrainingPoints = 100000000;
    static constexpr int maximumTrainingRounds = 1000000;

    void validate() const;
    // Runs the whole experiment; throws FWError with a clear message.
    void run(const Log& log = {}, const std::atomic<bool>* cancel = nullptr);

    // {"mean_final_error_mm", ..., "training_points", "training_seconds",
    //  "baseline_kdl": {...}}
    const QJsonObject& metrics() const { return metrics_; }
    const KatanaEvaluation::Result& controllerResult() const { return controllerResult_; }
    const KatanaEvaluation::Result& baselineResult() const { return baselineResult_; }

private:
    KatanaBaseModel* arm_ = nullptr;
    FactorGraph* graph_ = nullptr;
    GraphTrainer* trainer_ = nullptr;
    KatanaController* controller_ = nullptr;
    KatanaEvaluation* evaluation_ = nullptr;
    QString description_;
    int trainingPoints_ = 20000;
    int trainingRounds_ = 200;
    qint64 recordingSeed_ = 1;
    bool skipTrainingIfTrained_ = true;
    bool runBaseline_ = true;
    QJsonObject metrics_;
    KatanaEvaluation::Result controllerResult_;
    KatanaEvaluation::Result baselineResult_;
};
