#include "control/PendulumExperiment.h"

#include "control/PendulumController.h"
#include "control/PidController.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/CpdConversion.h"
#include "trainers/GraphTrainer.h"

#include <QElapsedTimer>
#include <QJsonArray>

#include <cmath>

REGISTER_SERIALIZABLE(PendulumExperiment, ExtendedConnectorClass)

PendulumExperiment::PendulumExperiment(const QString& name, FWSerializable* parent)
    : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("pendulum"), QStringLiteral("PendulumBaseModel"), &pendulum_,
                                 QStringLiteral("pendulum:"));
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph_,
                                 QStringLiteral("factor graph:"));
    declareConnectedSerializable(QStringLiteral("trainer"), QStringLiteral("GraphTrainer"), &trainer_,
                                 QStringLiteral("trainer:"));
    declareConnectedSerializable(QStringLiteral("controller"), QStringLiteral("PendulumController"), &controller_,
                                 QStringLiteral("controller:"));
    declareConnectedSerializable(QStringLiteral("pid"), QStringLiteral("PidController"), &pid_,
                                 QStringLiteral("PID baseline:"));
    declareConnectedSerializable(QStringLiteral("evaluation"), QStringLiteral("PendulumEvaluation"), &evaluation_,
                                 QStringLiteral("evaluation protocol:"));
}

void PendulumExperiment::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PendulumExperiment")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &pendulum_);
        synchronizeConnectedSerializable(archive, &graph_);
        synchronizeConnectedSerializable(archive, &trainer_);
        synchronizeConnectedSerializable(archive, &controller_);
        synchronizeConnectedSerializable(archive, &pid_);
        synchronizeConnectedSerializable(archive, &evaluation_);
        QString type = experimentType_, text = description_, cpdOutput = cpdOutputVariable_;
        int points = trainingPoints_, rounds = trainingRounds_;
        bool skip = skipTrainingIfTrained_;
        archive.synchronize(QStringLiteral("experimentType"), type);
        archive.synchronize(QStringLiteral("description"), text);
        archive.synchronize(QStringLiteral("trainingPoints"), points,
                            FWParameterOptions::range(1, maximumTrainingPoints));
        archive.synchronize(QStringLiteral("trainingRounds"), rounds,
                            FWParameterOptions::range(0, maximumTrainingRounds));
        archive.synchronize(QStringLiteral("skipTrainingIfTrained"), skip);
        archive.synchronize(QStringLiteral("cpdOutputVariable"), cpdOutput);
        archive.closeSection();
        if (archive.isLoading()) {
            setExperimentType(type);
            setDescription(text);
            setTrainingPoints(points);
            setTrainingRounds(rounds);
            setSkipTrainingIfTrained(skip);
            setCpdOutputVariable(cpdOutput);
        }
    }
}

void PendulumExperiment::setPendulum(PendulumBaseModel* pendulum) {
    setConnectedSerializable(QStringLiteral("pendulum"), pendulum);
}
void PendulumExperiment::setGraph(FactorGraph* graph) { setConnectedSerializable(QStringLiteral("graph"), graph); }
void PendulumExperiment::setTrainer(GraphTrainer* trainer) {
    setConnectedSerializable(QStringLiteral("trainer"), trainer);
}
void PendulumExperiment::setController(PendulumController* controller) {
    setConnectedSerializable(QStringLiteral("controller"), controller);
}
void PendulumExperiment::setPid(PidController* pid) { setConnectedSerializable(QStringLiteral("pid"), pid); }
void PendulumExperiment::setEvaluation(PendulumEvaluation* evaluation) {
    setConnectedSerializable(QStringLiteral("evaluation"), evaluation);
}

void PendulumExperiment::setExperimentType(const QString& type) {
    if (type == experimentType_) return;
    experimentType_ = type;
    contentsChanged();
}

void PendulumExperiment::setDescription(const QString& text) {
    if (text == description_) return;
    description_ = text;
    contentsChanged();
}

void PendulumExperiment::setTrainingPoints(int points) {
    FWParameterCheck::inRange(*this, "trainingPoints", "the number of training points", points, 1,
                              maximumTrainingPoints);
    if (points == trainingPoints_) return;
    trainingPoints_ = points;
    contentsChanged();
}

void PendulumExperiment::setTrainingRounds(int rounds) {
    FWParameterCheck::inRange(*this, "trainingRounds", "the number of training rounds", rounds, 0,
                              maximumTrainingRounds);
    if (rounds == trainingRounds_) return;
    trainingRounds_ = rounds;
    contentsChanged();
}

void PendulumExperiment::setSkipTrainingIfTrained(bool skip) {
    if (skip == skipTrainingIfTrained_) return;
    skipTrainingIfTrained_ = skip;
    contentsChanged();
}

void PendulumExperiment::setCpdOutputVariable(const QString& name) {
    if (name == cpdOutputVariable_) return;
    cpdOutputVariable_ = name;
    contentsChanged();
}

void PendulumExperiment::validate() const {
    FWError::Location where = errorLocation();
    if (!pendulum_) throw FWError("no pendulum is linked", where);
    if (!graph_) throw FWError("no factor graph is linked", where);
    if (!trainer_) throw FWError("no graph trainer is linked", where);
    if (!controller_) throw FWError("no controller is linked", where);
    if (!evaluation_) throw FWError("no evaluation protocol is linked", where);
    controller_->validate();
}

void PendulumExperiment::run(const Log& log, const std::atomic<bool>* cancel) {
    validate();
    auto say = [&](const QString& line) {
        if (log) log(line);
    };
    // A run that fails leaves no results behind, not even an earlier run's.
    metrics_ = QJsonObject();
    controllerResult_ = PendulumEvaluation::Result();
    pidResult_ = PendulumEvaluation::Result();
    QElapsedTimer timer, whole;
    whole.start();

    // A serial pendulum is connected on demand (and stays connected).
    if (pendulum_->needsConnection() && !pendulum_->isOperational()) {
        say(QStringLiteral("connecting to '%1'").arg(pendulum_->name()));
        pendulum_->connectDevice();
    }

    // 1. Training data (§3.2.2): explore until the trace holds enough points.
    const int needed = trainingPoints_ + pendulum_->maxTimeShift();
    double explorationSeconds = 0;
    if (pendulum_->recordedSteps() < needed) {
        timer.start();
        const int missing = needed - pendulum_->recordedSteps();
        say(QStringLiteral("exploring: %1 data steps").arg(missing));
        // A dead device throws (PendulumDeviceWatch); the points recorded
        // until then stay in the trace.
        const int got = pendulum_->explore(missing);
        explorationSeconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
        if (got < missing)
            throw FWError("exploration stopped after " + std::to_string(got) + " of " + std::to_string(missing) +
                              " steps: " + pendulum_->status().toStdString(),
                          pendulum_->errorLocation());
    }

    // Values outside a variable's range are clamped into its edge states;
    // say so, since it usually means the range is too narrow for the data.
    const QStringList outside = pendulum_->outOfRangeReport(3);
    for (const QString& line : outside) say(QStringLiteral("warning: clamped to the edge state, ") + line);
    if (outside.size() == 3) say(QStringLiteral("warning: (the first three shown; widen the range if there are many)"));

    // 2. Training.
    QJsonArray logLikelihoods;
    double trainingSeconds = 0;
    const bool train = trainingRounds_ > 0 && !(skipTrainingIfTrained_ && trainer_->stepsDone() > 0);
    if (train) {
        trainer_->setDataPointRange(0, trainingPoints_ - 1);
        timer.start();
        const std::vector<GraphTrainer::RoundReport> reports =
            trainer_->train(trainingRounds_,
                           [&](const GraphTrainer::RoundReport& r, int round, int rounds) {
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
        // 3. JPD -> CPD along the output variable (Fig. 3.5).
        if (!cpdOutputVariable_.isEmpty()) {
            DataVariable* out = pendulum_->variable(cpdOutputVariable_);
            VariableNode* node = nullptr;
            for (VariableNode* v : graph_->variables())
                if (out && v->evidenceSourceObject() == out) node = v;
            if (!node)
                throw FWError("no variable node is linked to the CPD output variable '" +
                              cpdOutputVariable_.toStdString() + "'");
            for (FactorNode* f : node->connectedFactors()) convertToCpd(f, f->axisOf(node));
        }
    }
    if (cancel && cancel->load()) throw FWError("cancelled");

    // 4. Evaluation, controller and baseline on the same targets.
    say(QStringLiteral("evaluating the controller on %1 targets").arg(evaluation_->targetCount()));
    // A dead device throws here too, before any metric is set.
    controllerResult_ = evaluation_->run(*pendulum_, *controller_, {}, cancel, "evaluation of the controller");
    say(QStringLiteral("average angle deviation %1 deg").arg(controllerResult_.averageDeviationDegrees, 0, 'f', 2));
    if (pid_) {
        pidResult_ = evaluation_->run(*pendulum_, *pid_, {}, cancel, "evaluation of the PID baseline");
        say(QStringLiteral("PID: average angle deviation %1 deg").arg(pidResult_.averageDeviationDegrees, 0, 'f', 2));
    }

    metrics_[QStringLiteral("average_angle_deviation_deg")] = controllerResult_.averageDeviationDegrees;
    metrics_[QStringLiteral("training_points")] = trainingPoints_;
    metrics_[QStringLiteral("training_seconds")] = trainingSeconds;
    metrics_[QStringLiteral("exploration_seconds")] = explorationSeconds;
    metrics_[QStringLiteral("evaluation_seconds")] = controllerResult_.wallSeconds;
    if (pid_) metrics_[QStringLiteral("pid_evaluation_seconds")] = pidResult_.wallSeconds;
    if (!logLikelihoods.isEmpty() && trainingSeconds > 0)
        metrics_[QStringLiteral("seconds_per_round")] = trainingSeconds / logLikelihoods.size();
    metrics_[QStringLiteral("log_likelihood_per_round")] = logLikelihoods;
    // Σ ln(bin width) over the observed variables the data fill: a model's
    // log-likelihood per point minus this is a log density, which compares
    // models that discretise the same quantities differently.
    double logBinWidths = 0;
    for (VariableNode* v : graph_->variables())
        if (auto* source = dynamic_cast<DataVariable*>(v->evidenceSourceObject()); source && v->observed())
            logBinWidths += std::log(source->width());
    metrics_[QStringLiteral("log_bin_width_sum")] = logBinWidths;
    metrics_[QStringLiteral("default_command_fraction")] =
        controllerResult_.deviations.empty()
            ? 0.0
            : static_cast<double>(controllerResult_.defaultCommands) / static_cast<double>(controllerResult_.deviations.size());
    metrics_[QStringLiteral("targets")] = evaluation_->targetCount();
    metrics_[QStringLiteral("total_seconds")] = static_cast<double>(whole.nsecsElapsed()) * 1e-9;
    if (pid_) metrics_[QStringLiteral("pid_average_angle_deviation_deg")] = pidResult_.averageDeviationDegrees;
    contentsChanged();
}

std::vector<PendulumExperiment::FieldSample> PendulumExperiment::vectorField(int n) {
    validate();
    std::vector<FieldSample> field;
    field.reserve(static_cast<std::size_t>(n * n));
    controller_->resetPolicy();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            PendulumBaseModel::Observation seen;
            seen.angleDegrees = 360.0 * (i + 0.5) / n;
            seen.speedDegreesPerSecond = 0;
            seen.motorCommand = 0;
            const double target = 360.0 * (j + 0.5) / n;
            const double command = controller_->chooseCommand(seen, target);
            field.push_back({seen.angleDegrees, target, command, controller_->lastWasDefault()});
        }
    return field;
}
