#include "control/katana/KatanaExperiment.h"

#include "control/katana/KatanaController.h"
#include "control/katana/KdlBaseline.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "factorgraph/FactorGraph.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/GraphTrainer.h"

#include <QElapsedTimer>
#include <QJsonArray>

REGISTER_SERIALIZABLE(KatanaExperiment, ExtendedConnectorClass)

KatanaExperiment::KatanaExperiment(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("arm"), QStringLiteral("KatanaBaseModel"), &arm_,
                                 QStringLiteral("arm:"));
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph_,
                                 QStringLiteral("factor graph:"));
    declareConnectedSerializable(QStringLiteral("trainer"), QStringLiteral("GraphTrainer"), &trainer_,
                                 QStringLiteral("trainer:"));
    declareConnectedSerializable(QStringLiteral("controller"), QStringLiteral("KatanaController"), &controller_,
                                 QStringLiteral("controller:"));
    declareConnectedSerializable(QStringLiteral("evaluation"), QStringLiteral("KatanaEvaluation"), &evaluation_,
                                 QStringLiteral("evaluation:"));
}

void KatanaExperiment::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("KatanaExperiment")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &arm_);
        synchronizeConnectedSerializable(archive, &graph_);
        synchronizeConnectedSerializable(archive, &trainer_);
        synchronizeConnectedSerializable(archive, &controller_);
        synchronizeConnectedSerializable(archive, &evaluation_);
        QString text = description_;
        int points = trainingPoints_, rounds = trainingRounds_;
        qint64 seed = recordingSeed_;
        bool skip = skipTrainingIfTrained_, baseline = runBaseline_;
        archive.synchronize(QStringLiteral("description"), text);
        archive.synchronize(QStringLiteral("trainingPoints"), points,
                            FWParameterOptions::range(1, maximumTrainingPoints));
        archive.synchronize(QStringLiteral("trainingRounds"), rounds,
                            FWParameterOptions::range(0, maximumTrainingRounds));
        archive.synchronize(QStringLiteral("recordingSeed"), seed);
        archive.synchronize(QStringLiteral("skipTrainingIfTrained"), skip);
        archive.synchronize(QStringLiteral("runBaseline"), baseline);
        archive.closeSection();
        if (archive.isLoading()) {
            setDescription(text);
            setTrainingPoints(points);
            setTrainingRounds(rounds);
            setRecordingSeed(seed);
            setSkipTrainingIfTrained(skip);
            setRunBaseline(baseline);
        }
    }
}

void KatanaExperiment::setArm(KatanaBaseModel* arm) { setConnectedSerializable(QStringLiteral("arm"), arm); }
void KatanaExperiment::setGraph(FactorGraph* graph) { setConnectedSerializable(QStringLiteral("graph"), graph); }
void KatanaExperiment::setTrainer(GraphTrainer* trainer) {
    setConnectedSerializable(QStringLiteral("trainer"), trainer);
}
void KatanaExperiment::setController(KatanaController* controller) {
    setConnectedSerializable(QStringLiteral("controller"), controller);
}
void KatanaExperiment::setEvaluation(KatanaEvaluation* evaluation) {
    setConnectedSerializable(QStringLiteral("evaluation"), evaluation);
}
void KatanaExperiment::setDescription(const QString& text) { FWParameterCheck::assign(*this, description_, text); }
void KatanaExperiment::setTrainingPoints(int points) {
    FWParameterCheck::inRange(*this, "trainingPoints", "the number of training points", points, 1,
                              maximumTrainingPoints);
    FWParameterCheck::assign(*this, trainingPoints_, points);
}
void KatanaExperiment::setTrainingRounds(int rounds) {
    FWParameterCheck::inRange(*this, "trainingRounds", "the number of training rounds", rounds, 0,
                              maximumTrainingRounds);
    FWParameterCheck::assign(*this, trainingRounds_, rounds);
}
void KatanaExperiment::setRecordingSeed(qint64 seed) { FWParameterCheck::assign(*this, recordingSeed_, seed); }
void KatanaExperiment::setSkipTrainingIfTrained(bool skip) {
    FWParameterCheck::assign(*this, skipTrainingIfTrained_, skip);
}
void KatanaExperiment::setRunBaseline(bool on) { FWParameterCheck::assign(*this, runBaseline_, on); }

void KatanaExperiment::validate() const {
    const FWError::Location where = errorLocation();
    if (!arm_) throw FWError("no arm is linked", where);
    if (!graph_) throw FWError("no factor graph is linked", where);
    if (!trainer_) throw FWError("no graph trainer is linked", where);
    if (!controller_) throw FWError("no controller is linked", where);
    if (!evaluation_) throw FWError("no evaluation is linked", where);
    if (controller_->graph() != graph_ || controller_->arm() != arm_)
        throw FWError("the controller steers another graph or arm than this experiment's", where);
    if (trainer_->graph() != graph_ || trainer_->dataModel() != arm_)
        throw FWError("the trainer trains another graph or on another data model than this experiment's", where);
    controller_->validate();
}

void KatanaExperiment::run(const Log& log, const std::atomic<bool>* cancel) {
    auto say = [&](const QString& line) {
        if (log) log(line);
    };
    metrics_ = QJsonObject();
    controllerResult_ = KatanaEvaluation::Result();
    baselineResult_ = KatanaEvaluation::Result();
    QElapsedTimer whole, timer;
    whole.start();
    if (arm_ && arm_->needsConnection() && !arm_->isOperational()) {
        say(QStringLiteral("connecting to '%1'").arg(arm_->name()));
        arm_->connectDevice();
    }
    validate();

    // Training data: reaching movements from the home pose.
    double recordingSeconds = 0;
    if (arm_->recordedSteps() < trainingPoints_) {
        const int needed = trainingPoints_ - arm_->recordedSteps();
        say(QStringLiteral("recording %1 points of reaching movements (seed %2)").arg(needed).arg(recordingSeed_));
        timer.start();
        arm_->recordReachingMovements(needed, recordingSeed_);
        recordingSeconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    }
    arm_->validateTrace();
    trainer_->validate();

    QJsonArray logLikelihoods;
    double trainingSeconds = 0;
    if (trainingRounds_ > 0 && !(skipTrainingIfTrained_ && trainer_->stepsDone() > 0)) {
        trainer_->setDataPointRange(0, trainingPoints_ - 1);
        timer.start();
        const auto reports = trainer_->train(
            trainingRounds_,
            [&](const GraphTrainer::RoundReport& r, int round, int rounds) {
                if (round == 1 || round == rounds || round % 10 == 0)
                    say(QStringLiteral("round %1/%2: log-likelihood %3 (%4 s)")
                            .arg(round)
                            .arg(rounds)
                            .arg(r.logLikelihood, 0, 'g', 10)
                            .arg(r.seconds, 0, 'f', 3));
            },
            cancel);
        trainingSeconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
        for (const GraphTrainer::RoundReport& r : reports)
            if (r.completed) logLikelihoods.append(r.logLikelihood);
        if (cancel && cancel->load()) throw FWError("cancelled during training", errorLocation());
    }

    say(QStringLiteral("evaluating the factor-graph controller on %1 targets").arg(evaluation_->targetCount()));
    controllerResult_ = evaluation_->run(*arm_, *controller_, {}, cancel);
    metrics_ = KatanaEvaluation::metrics(controllerResult_, *arm_);
    if (runBaseline_) {
        say(QStringLiteral("evaluating the KDL baseline on the same targets"));
        KdlBaseline kdl;
        baselineResult_ = evaluation_->run(*arm_, kdl, {}, cancel);
        metrics_[QStringLiteral("baseline_kdl")] = KatanaEvaluation::metrics(baselineResult_, *arm_);
    }
    metrics_[QStringLiteral("training_points")] = trainingPoints_;
    metrics_[QStringLiteral("training_seconds")] = trainingSeconds;
    metrics_[QStringLiteral("recording_seconds")] = recordingSeconds;
    if (!logLikelihoods.isEmpty() && trainingSeconds > 0)
        metrics_[QStringLiteral("seconds_per_round")] = trainingSeconds / logLikelihoods.size();
    metrics_[QStringLiteral("log_likelihood_per_round")] = logLikelihoods;
    metrics_[QStringLiteral("total_seconds")] = static_cast<double>(whole.nsecsElapsed()) * 1e-9;
}
