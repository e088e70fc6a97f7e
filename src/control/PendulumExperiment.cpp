#include "control/PendulumExperiment.h"

#include "control/PendulumController.h"
#include "control/PidController.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/CpdConversion.h"
#include "trainers/GraphTrainer.h"

#include <QElapsedTimer>
#include <QJsonArray>

REGISTER_SERIALIZABLE(PendulumExperiment, ExtendedConnectorClass)

PendulumExperiment::PendulumExperiment(const QString& name, FWSerializable* parent)
    : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("pendulum"), QStringLiteral("PendulumBaseModel"), &pendulum,
                                 QStringLiteral("pendulum:"));
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph,
                                 QStringLiteral("factor graph:"));
    declareConnectedSerializable(QStringLiteral("trainer"), QStringLiteral("GraphTrainer"), &trainer,
                                 QStringLiteral("trainer:"));
    declareConnectedSerializable(QStringLiteral("controller"), QStringLiteral("PendulumController"), &controller,
                                 QStringLiteral("controller:"));
    declareConnectedSerializable(QStringLiteral("pid"), QStringLiteral("PidController"), &pid,
                                 QStringLiteral("PID baseline:"));
    declareConnectedSerializable(QStringLiteral("evaluation"), QStringLiteral("PendulumEvaluation"), &evaluation,
                                 QStringLiteral("evaluation protocol:"));
}

void PendulumExperiment::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("PendulumExperiment")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &pendulum);
        synchronizeConnectedSerializable(archive, &graph);
        synchronizeConnectedSerializable(archive, &trainer);
        synchronizeConnectedSerializable(archive, &controller);
        synchronizeConnectedSerializable(archive, &pid);
        synchronizeConnectedSerializable(archive, &evaluation);
        archive.synchronize(QStringLiteral("experimentType"), experimentType);
        archive.synchronize(QStringLiteral("description"), description);
        archive.synchronize(QStringLiteral("trainingPoints"), trainingPoints, FWParameterOptions::range(1, 1e8));
        archive.synchronize(QStringLiteral("trainingRounds"), trainingRounds, FWParameterOptions::range(0, 1e6));
        archive.synchronize(QStringLiteral("skipTrainingIfTrained"), skipTrainingIfTrained);
        archive.synchronize(QStringLiteral("cpdOutputVariable"), cpdOutputVariable);
        archive.closeSection();
    }
}

void PendulumExperiment::validate() const {
    FWError::Location where = errorLocation();
    if (!pendulum) throw FWError("no pendulum is linked", where);
    if (!graph) throw FWError("no factor graph is linked", where);
    if (!trainer) throw FWError("no graph trainer is linked", where);
    if (!controller) throw FWError("no controller is linked", where);
    if (!evaluation) throw FWError("no evaluation protocol is linked", where);
    controller->validate();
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
    if (pendulum->needsConnection() && !pendulum->isOperational()) {
        say(QStringLiteral("connecting to '%1'").arg(pendulum->name()));
        pendulum->connectDevice();
    }

    // 1. Training data (§3.2.2): explore until the trace holds enough points.
    const int needed = trainingPoints + pendulum->maxTimeShift();
    double explorationSeconds = 0;
    if (pendulum->recordedSteps() < needed) {
        timer.start();
        const int missing = needed - pendulum->recordedSteps();
        say(QStringLiteral("exploring: %1 data steps").arg(missing));
        // A dead device throws (PendulumDeviceWatch); the points recorded
        // until then stay in the trace.
        const int got = pendulum->explore(missing);
        explorationSeconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
        if (got < missing)
            throw FWError("exploration stopped after " + std::to_string(got) + " of " + std::to_string(missing) +
                              " steps: " + pendulum->status().toStdString(),
                          pendulum->errorLocation());
    }

    // Values outside a variable's range are clamped into its edge states;
    // say so, since it usually means the range is too narrow for the data.
    const QStringList outside = pendulum->outOfRangeReport(3);
    for (const QString& line : outside) say(QStringLiteral("warning: clamped to the edge state, ") + line);
    if (outside.size() == 3) say(QStringLiteral("warning: (the first three shown; widen the range if there are many)"));

    // 2. Training.
    QJsonArray logLikelihoods;
    double trainingSeconds = 0;
    const bool train = trainingRounds > 0 && !(skipTrainingIfTrained && trainer->stepsDone() > 0);
    if (train) {
        trainer->setDataPointRange(0, trainingPoints - 1);
        timer.start();
        const std::vector<GraphTrainer::RoundReport> reports =
            trainer->train(trainingRounds,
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
        if (!cpdOutputVariable.isEmpty()) {
            DataVariable* out = pendulum->variable(cpdOutputVariable);
            VariableNode* node = nullptr;
            for (VariableNode* v : graph->variables())
                if (out && v->evidenceSourceObject() == out) node = v;
            if (!node)
                throw FWError("no variable node is linked to the CPD output variable '" +
                              cpdOutputVariable.toStdString() + "'");
            for (FactorNode* f : node->connectedFactors()) convertToCpd(f, f->axisOf(node));
        }
    }
    if (cancel && cancel->load()) throw FWError("cancelled");

    // 4. Evaluation, controller and baseline on the same targets.
    say(QStringLiteral("evaluating the controller on %1 targets").arg(evaluation->targetCount));
    // A dead device throws here too, before any metric is set.
    controllerResult_ = evaluation->run(*pendulum, *controller, {}, cancel, "evaluation of the controller");
    say(QStringLiteral("average angle deviation %1 deg").arg(controllerResult_.averageDeviationDegrees, 0, 'f', 2));
    if (pid) {
        pidResult_ = evaluation->run(*pendulum, *pid, {}, cancel, "evaluation of the PID baseline");
        say(QStringLiteral("PID: average angle deviation %1 deg").arg(pidResult_.averageDeviationDegrees, 0, 'f', 2));
    }

    metrics_[QStringLiteral("average_angle_deviation_deg")] = controllerResult_.averageDeviationDegrees;
    metrics_[QStringLiteral("training_points")] = trainingPoints;
    metrics_[QStringLiteral("training_seconds")] = trainingSeconds;
    metrics_[QStringLiteral("exploration_seconds")] = explorationSeconds;
    metrics_[QStringLiteral("evaluation_seconds")] = controllerResult_.wallSeconds;
    if (pid) metrics_[QStringLiteral("pid_evaluation_seconds")] = pidResult_.wallSeconds;
    if (!logLikelihoods.isEmpty() && trainingSeconds > 0)
        metrics_[QStringLiteral("seconds_per_round")] = trainingSeconds / logLikelihoods.size();
    metrics_[QStringLiteral("log_likelihood_per_round")] = logLikelihoods;
    metrics_[QStringLiteral("default_command_fraction")] =
        controllerResult_.deviations.empty()
            ? 0.0
            : static_cast<double>(controllerResult_.defaultCommands) / static_cast<double>(controllerResult_.deviations.size());
    metrics_[QStringLiteral("targets")] = evaluation->targetCount;
    metrics_[QStringLiteral("total_seconds")] = static_cast<double>(whole.nsecsElapsed()) * 1e-9;
    if (pid) metrics_[QStringLiteral("pid_average_angle_deviation_deg")] = pidResult_.averageDeviationDegrees;
    contentsChanged();
}

std::vector<PendulumExperiment::FieldSample> PendulumExperiment::vectorField(int n) {
    validate();
    std::vector<FieldSample> field;
    field.reserve(static_cast<std::size_t>(n * n));
    controller->resetPolicy();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            PendulumBaseModel::Observation seen;
            seen.angleDegrees = 360.0 * (i + 0.5) / n;
            seen.speedDegreesPerSecond = 0;
            seen.motorCommand = 0;
            const double target = 360.0 * (j + 0.5) / n;
            const double command = controller->chooseCommand(seen, target);
            field.push_back({seen.angleDegrees, target, command, controller->lastWasDefault()});
        }
    return field;
}
