#include "gui/jobs/InferenceRunner.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "factorgraph/engine/JunctionTree.h"
#include "framework/FWError.h"
#include "gui/app/EditorContext.h"

#include <QStringList>

#include <algorithm>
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
    FactorGraph::ModelNodes nodes;    // for naming them in errors
    FWErrorLocation graphLocation;
};

// Exact inference counts as cheap up to this many junction-tree table
// entries (80 MB of doubles, well under a second); the tree is only sized
// for graphs of up to smallGraphVariables, so that sizing it stays quick.
constexpr double smallExactEntries = 1e7;
constexpr std::size_t smallGraphVariables = 2000;

// The junction tree's table entries when exact inference is cheap, else 0.
double smallJunctionTree(const DiscreteModel& model) {
    if (model.variables.size() > smallGraphVariables) return 0;
    try {
        return JunctionTree(model, smallExactEntries).tableEntries();
    } catch (const FWError&) {
        return 0;
    }
}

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
    out.exact = result.exact;
    out.iterations = result.iterations;
    out.maxDiff = result.maxDiff;
    out.logZ = result.logZ;
    if (!result.converged && !result.exact && !result.stopped) out.exactTableEntries = smallJunctionTree(job.model);
    return out;
}

QString sweeps(int n) { return n == 1 ? QStringLiteral("1 sweep") : QStringLiteral("%1 sweeps").arg(n); }

// What to try after BP did not converge: more damping, another schedule,
// and exact inference when its junction tree is small.
QString suggestions(const InferenceSettings& settings, double exactTableEntries) {
    QStringList tries;
    double damping = 0;
    if (const std::string* d = settings.find("damping")) InferenceSettings::parseNumber(*d, damping);
    tries << (damping > 0 ? QStringLiteral("more damping (now %1, e.g. damping=%2)")
                                .arg(damping)
                                .arg(std::min(0.9, damping + 0.3))
                          : QStringLiteral("damping (e.g. damping=0.5)"));
    const std::string* schedule = settings.find("schedule");
    const QString current = schedule ? QString::fromStdString(*schedule) : QStringLiteral("seq");
    tries << QStringLiteral("another schedule (schedule=%1)")
                 .arg(current == QLatin1String("residual") ? QStringLiteral("seq") : QStringLiteral("residual"));
    if (exactTableEntries > 0)
        tries << QStringLiteral("exact inference, which is cheap here (its junction tree has %1 table entries)")
                     .arg(exactTableEntries, 0, 'f', 0);
    const QString last = tries.takeLast();
    return QStringLiteral("try %1 or %2").arg(tries.join(QStringLiteral(", ")), last);
}

// The status line of a finished run, in the words of fgcontrol-cli infer:
// exact methods (and BP's pass over a forest) take one pass, BP sweeps.
QString summaryOf(const QString& graphName, const InferenceSettings& settings, const InferenceResults::GraphResult& r) {
    QString outcome;
    if (r.exact)
        outcome = settings.method() == "bp" || settings.method() == "maxprod"
                      ? QStringLiteral("converged, 1 pass (exact on a forest)")
                      : QStringLiteral("exact, 1 pass");
    else if (r.converged)
        outcome = QStringLiteral("converged after %1").arg(sweeps(r.iterations));
    else
        outcome = QStringLiteral("not converged after %1 (largest change %2); %3")
                      .arg(sweeps(r.iterations))
                      .arg(r.maxDiff, 0, 'g', 3)
                      .arg(suggestions(settings, r.exactTableEntries));
    return QStringLiteral("Inference on '%1' (%2): %3, log Z = %4")
        .arg(graphName, r.method, outcome)
        .arg(r.logZ, 0, 'g', 6);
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
        // Canonical (every key present), for the advice after a run.
        job->settings = InferenceRegistry::canonical(graph->inference());
        job->nodes = graph->modelNodes();
        job->graphLocation = graph->errorLocation();
    } catch (const FWError& e) {
        emit finished(false, context_->errorText(e));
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
    spec.step = [this, job, graphId, settings = job->settings](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        InferenceControl control;
        control.stop = &cancel;
        control.onSweep = [this](int iterations, double maxDiff) {
            jobs_.reportProgress(iterations, maxDiff);
            return true;
        };
        std::shared_ptr<InferenceResults::GraphResult> result;
        try {
            result = std::make_shared<InferenceResults::GraphResult>(solve(*job, control));
        } catch (const FWError& e) {
            throw FactorGraph::inNodeTerms(e, job->nodes, job->graphLocation);
        }
        return [this, result, graphId, settings] {
            auto* g = dynamic_cast<FactorGraph*>(context_->findById(graphId));
            if (!g) throw FWError("the graph was deleted during inference");
            summary_ = summaryOf(g->name(), settings, *result);
            context_->results()->store(graphId, *result);
        };
    };
    if (!jobs_.start(std::move(spec))) return false;
    emit started(graphName_);
    return true;
}
