#include "gui/jobs/InferenceRunner.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "framework/FWError.h"
#include "gui/app/EditorContext.h"

#include <QElapsedTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <functional>

namespace {
// Everything the worker needs, copied on the GUI thread: the worker never
// touches a model object.
struct InferenceJob {
    DiscreteModel model;
    Evidence evidence;
    InferenceSettings settings;
    std::vector<qint64> variableIds;  // model variable index -> id
    std::vector<qint64> factorIds;    // model factor index -> id
};

InferenceResults::GraphResult solve(const InferenceJob& job, const InferenceControl& control) {
    const CompiledGraph graph(job.model);
    const std::unique_ptr<InferenceAlgorithm> algorithm = InferenceRegistry::create(job.settings, graph);
    const InferenceResult result = algorithm->run(job.evidence, control);
    InferenceResults::GraphResult out;
    out.method = QString::fromStdString(job.settings.toString());
    for (std::size_t v = 0; v < result.marginals.size(); ++v) out.marginals[job.variableIds[v]] = result.marginals[v];
    if (algorithm->hasMessages()) {
        for (std::size_t f = 0; f < job.model.factors.size(); ++f) {
            const DiscreteFactor& factor = job.model.factors[f];
            for (std::size_t axis = 0; axis < factor.variables.size(); ++axis) {
                const int edge = graph.edge(static_cast<int>(f), static_cast<int>(axis));
                const std::pair<qint64, qint64> key(job.factorIds[f],
                                                    job.variableIds[static_cast<std::size_t>(factor.variables[axis])]);
                const MessageView f2v = algorithm->factorToVariable(edge);
                const MessageView v2f = algorithm->variableToFactor(edge);
                out.factorToVariable[key] = std::vector<double>(f2v.begin(), f2v.end());
                out.variableToFactor[key] = std::vector<double>(v2f.begin(), v2f.end());
            }
        }
    }
    out.converged = result.converged;
    out.iterations = result.iterations;
    out.logZ = result.logZ;
    return out;
}
}  // namespace

InferenceRunner::InferenceRunner(EditorContext* context, QObject* parent) : QObject(parent), context_(context) {
    connect(&watcher_, &QFutureWatcherBase::finished, this, &InferenceRunner::deliver);
}

InferenceRunner::~InferenceRunner() {
    if (stopRequested_) stopRequested_->store(true, std::memory_order_relaxed);  // BP stops after its sweep
    watcher_.waitForFinished();
}

bool InferenceRunner::start(FactorGraph* graph) {
    if (!graph) return false;
    if (isRunning()) {
        context_->showStatus(QStringLiteral("Inference is already running"));
        return false;
    }
    InferenceJob job;
    try {
        job.model = graph->toDiscreteModel();
        job.evidence = graph->collectEvidence();
        job.settings = graph->inference();
    } catch (const FWError& e) {
        emit finished(false, QString::fromStdString(e.what()));
        return false;
    }
    for (VariableNode* v : graph->variables()) job.variableIds.push_back(v->id());
    for (FactorNode* f : graph->factors()) job.factorIds.push_back(f->id());

    graphId_ = graph->id();
    cancelled_ = false;
    const unsigned serial = ++runSerial_;
    stopRequested_ = std::make_shared<std::atomic<bool>>(false);
    context_->setBusy(graphId_, true);
    // Runs on the worker: progress goes to the GUI thread as a queued call
    // (dropped by Qt if the runner is gone), the stop flag comes back.
    auto onSweep = [this, serial, stop = stopRequested_, clock = std::make_shared<QElapsedTimer>()](int it,
                                                                                                   double diff) {
        if (!clock->isValid() || clock->elapsed() >= 100) {
            clock->start();
            QMetaObject::invokeMethod(
                this,
                [this, serial, it, diff] {
                    if (serial == runSerial_ && isRunning() && !cancelled_) emit progress(it, diff);
                },
                Qt::QueuedConnection);
        }
        return !stop->load(std::memory_order_relaxed);
    };
    watcher_.setFuture(QtConcurrent::run([job, onSweep, stop = stopRequested_]() {
        Outcome outcome;
        try {
            InferenceControl control;
            control.onSweep = onSweep;
            control.stop = stop.get();
            outcome.result = solve(job, control);
        } catch (const FWError& e) {
            outcome.error = QString::fromStdString(e.what());
        } catch (const std::exception& e) {
            outcome.error = QString::fromLocal8Bit(e.what());
        }
        return outcome;
    }));
    emit started(graph->name());
    return true;
}

void InferenceRunner::cancel() {
    if (!isRunning()) return;
    cancelled_ = true;
    stopRequested_->store(true, std::memory_order_relaxed);
    // Free the graph for editing at once; the result is dropped on arrival.
    context_->setBusy(graphId_, false);
    emit finished(false, QStringLiteral("Inference cancelled"));
}

void InferenceRunner::waitForFinished() {
    watcher_.waitForFinished();
    deliver();
}

void InferenceRunner::deliver() {
    if (!isRunning()) return;
    const qint64 id = graphId_;
    graphId_ = 0;
    if (cancelled_) return;
    context_->setBusy(id, false);
    const Outcome outcome = watcher_.result();
    if (!outcome.error.isEmpty()) {
        emit finished(false, outcome.error);
        return;
    }
    auto* graph = dynamic_cast<FactorGraph*>(context_->findById(id));
    if (!graph) return;
    const QString summary = QStringLiteral("Inference on '%1' (%2): %3, %4 iterations, log Z = %5")
                                .arg(graph->name(), outcome.result.method,
                                     outcome.result.converged ? QStringLiteral("converged")
                                                              : QStringLiteral("not converged"))
                                .arg(outcome.result.iterations)
                                .arg(outcome.result.logZ, 0, 'g', 6);
    context_->results()->store(id, outcome.result);
    emit finished(true, summary);
}
