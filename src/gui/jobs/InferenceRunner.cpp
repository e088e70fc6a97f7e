#include "gui/jobs/InferenceRunner.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "framework/FWError.h"
#include "gui/app/EditorContext.h"

#include <memory>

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

InferenceRunner::InferenceRunner(EditorContext* context, QObject* parent)
    : QObject(parent), context_(context), jobs_(context) {
    connect(&jobs_, &JobRunner::progress, this, &InferenceRunner::progress);
    connect(&jobs_, &JobRunner::finished, this, [this](bool ok, const QString& message) {
        emit finished(ok, ok ? summary_ : message);
    });
}

bool InferenceRunner::start(FactorGraph* graph) {
    if (!graph) return false;
    if (isRunning()) {
        context_->showStatus(QStringLiteral("Inference is already running"));
        return false;
    }
    auto job = std::make_shared<InferenceJob>();
    try {
        job->model = graph->toDiscreteModel();
        job->evidence = graph->collectEvidence();
        job->settings = graph->inference();
    } catch (const FWError& e) {
        emit finished(false, QString::fromStdString(e.what()));
        return false;
    }
    for (VariableNode* v : graph->variables()) job->variableIds.push_back(v->id());
    for (FactorNode* f : graph->factors()) job->factorIds.push_back(f->id());
    const qint64 graphId = graph->id();
    graphName_ = graph->name();
    JobRunner::Job spec;
    spec.title = QStringLiteral("Inference on '%1'").arg(graphName_);
    spec.busy = {graphId};
    spec.cancel = JobRunner::Cancel::DropResult;
    spec.step = [this, job, graphId](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        InferenceControl control;
        control.stop = &cancel;
        control.onSweep = [this](int iterations, double maxDiff) {
            jobs_.reportProgress(iterations, maxDiff);
            return true;
        };
        auto result = std::make_shared<InferenceResults::GraphResult>(solve(*job, control));
        return [this, result, graphId] {
            auto* g = dynamic_cast<FactorGraph*>(context_->findById(graphId));
            if (!g) throw FWError("the graph was deleted during inference");
            summary_ = QStringLiteral("Inference on '%1' (%2): %3, %4 iterations, log Z = %5")
                           .arg(g->name(), result->method,
                                result->converged ? QStringLiteral("converged") : QStringLiteral("not converged"))
                           .arg(result->iterations)
                           .arg(result->logZ, 0, 'g', 6);
            context_->results()->store(graphId, *result);
        };
    };
    if (!jobs_.start(std::move(spec))) return false;
    emit started(graphName_);
    return true;
}
