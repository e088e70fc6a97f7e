#include "factorgraph/FactorGraph.h"

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <QRegularExpression>

#include <cmath>

REGISTER_SERIALIZABLE(FactorGraph, FWConnectorClass)

FactorGraph::FactorGraph(const QString& name, FWSerializable* parent)
    : FWConnectorClass(name, parent), inference_(InferenceRegistry::canonical("bp")) {}

FactorGraph::~FactorGraph() = default;

bool FactorGraph::acceptsParent(const FWSerializable& parent) const { return !dynamic_cast<const Node*>(&parent); }

void FactorGraph::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("FactorGraph")) == ARCHIVE_OK) {
        // Loading: empty stays empty when the file has no `inference`.
        QString text = archive.isLoading() ? QString() : QString::fromStdString(inference_.toString());
        archive.synchronize(QStringLiteral("inference"), text);
        if (archive.isLoading()) {
            if (!text.isEmpty()) {
                try {
                    setInference(text.toStdString());
                } catch (const FWError& e) {
                    FWError::Location where;
                    where.parameter = "inference";
                    throw e.within(where);
                }
            } else {
                readSeparateSettings(archive);
            }
        }
        archive.closeSection();
    }
}

void FactorGraph::readSeparateSettings(FWParameterSynchronizationInterface& archive) {
    enum class Method { None = -1, Bp, MaxProd, Exact } method = Method::None;
    enum class Schedule { Sequential, Parallel } schedule = Schedule::Sequential;
    archive.synchronize(QStringLiteral("method"), method, {"bp", "maxprod", "exact"});
    if (method == Method::None) return;  // neither form: keep the settings
    BPOptions o;
    qint64 maxExactEntries = 0;
    archive.synchronize(QStringLiteral("schedule"), schedule, {"sequential", "parallel"});
    archive.synchronize(QStringLiteral("damping"), o.damping, FWParameterOptions::range(0, 0.999));
    archive.synchronize(QStringLiteral("tolerance"), o.tolerance, FWParameterOptions::range(0, 1));
    archive.synchronize(QStringLiteral("maxIterations"), o.maxIterations, FWParameterOptions::range(1, 1e7));
    archive.synchronize(QStringLiteral("threads"), o.threads, FWParameterOptions::range(1, 64));
    archive.synchronize(QStringLiteral("maxExactEntries"), maxExactEntries, FWParameterOptions::range(0, 1e15));
    if (method == Method::Exact) {
        InferenceSettings exact("exact");
        exact.set("maxentries", std::to_string(maxExactEntries));
        setInference(exact);
        return;
    }
    o.schedule = schedule == Schedule::Sequential ? "seq" : "parallel";
    o.maxProduct = method == Method::MaxProd;
    inference_ = InferenceRegistry::fromBpOptions(o);
}

void FactorGraph::setInference(const InferenceSettings& settings) {
    try {
        inference_ = InferenceRegistry::canonical(settings);
    } catch (const FWError& e) {
        throw e.within(errorLocation());
    }
    algorithm_.reset();
    hasResult_ = false;
}

void FactorGraph::setInference(const std::string& text) {
    InferenceSettings parsed;
    try {
        parsed = InferenceSettings::parse(text);
    } catch (const FWError& e) {
        throw e.within(errorLocation());
    }
    setInference(parsed);
}

std::vector<VariableNode*> FactorGraph::variables() const { return childrenOfType<VariableNode>(); }
std::vector<FactorNode*> FactorGraph::factors() const { return childrenOfType<FactorNode>(); }

VariableNode* FactorGraph::addVariable(const QString& name, int states, QPointF position) {
    auto* v = new VariableNode(name, this);
    v->setStates(states);
    v->setPosition(position);
    return v;
}

FactorNode* FactorGraph::addFactor(const QString& name, const std::vector<VariableNode*>& variables, QPointF position) {
    auto* f = new FactorNode(name, this);
    f->setPosition(position);
    for (VariableNode* v : variables) f->connect(v);
    return f;
}

VariableNode* FactorGraph::variableByName(const QString& name) const {
    for (VariableNode* v : variables())
        if (v->name() == name) return v;
    return nullptr;
}

DiscreteModel FactorGraph::toDiscreteModel() const {
    DiscreteModel model;
    std::map<const VariableNode*, int> index;
    for (VariableNode* v : variables()) {
        index[v] = static_cast<int>(model.variables.size());
        model.variables.push_back({v->name().toStdString(), v->states()});
    }
    const std::vector<FactorNode*> all = factors();
    for (FactorNode* f : all) {
        DiscreteFactor df;
        for (VariableNode* v : f->variables()) df.variables.push_back(index.at(v));
        df.table = f->table();
        df.cpd = f->cpdMode();
        model.factors.push_back(std::move(df));
        if (auto rule = f->messageRule()) {
            model.rules.resize(model.factors.size());
            model.rules.back() = std::move(rule);
        }
    }
    return model;
}

void FactorGraph::appendModel(const DiscreteModel& model) {
    model.validate();
    std::vector<VariableNode*> vars;
    const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(model.variables.size())))));
    for (std::size_t i = 0; i < model.variables.size(); ++i) {
        const QPointF at(160.0 * static_cast<double>(static_cast<int>(i) % columns),
                         160.0 * static_cast<double>(static_cast<int>(i) / columns));
        vars.push_back(addVariable(QString::fromStdString(model.variables[i].label), model.variables[i].states, at));
    }
    for (std::size_t i = 0; i < model.factors.size(); ++i) {
        const DiscreteFactor& df = model.factors[i];
        std::vector<VariableNode*> fv;
        QPointF centre;
        for (int v : df.variables) {
            fv.push_back(vars[static_cast<std::size_t>(v)]);
            centre += fv.back()->position();
        }
        if (!fv.empty()) centre /= static_cast<double>(fv.size());
        FactorNode* f = addFactor(QStringLiteral("f%1").arg(i), fv, centre + QPointF(80, 80));
        f->setTable(df.table);
        f->setCpdMode(df.cpd);
    }
}

Evidence FactorGraph::collectEvidence() const {
    Evidence evidence;
    for (VariableNode* v : variables()) evidence.push_back(v->evidence());
    return evidence;
}

BPOptions FactorGraph::bpOptions() const {
    const std::string& m = inference_.method();
    return m == "bp" || m == "maxprod" ? InferenceRegistry::bpOptions(inference_) : BPOptions();
}

void FactorGraph::setBpOptions(const BPOptions& o) {
    setInference(InferenceRegistry::fromBpOptions(o));
    reportChange(FWChange::Kind::ParameterChanged);
}

void FactorGraph::structureChanged() {
    algorithm_.reset();
    compiled_.reset();
    variableIndex_.clear();
    factorIndex_.clear();
    hasResult_ = false;
}

void FactorGraph::factorTableChanged(FactorNode* f) {
    hasResult_ = false;
    if (!compiled_) return;
    auto it = factorIndex_.find(f);
    if (it == factorIndex_.end()) {
        structureChanged();
        return;
    }
    compiled_->setFactorTable(it->second, f->table().data());
}

const CompiledGraph& FactorGraph::compiled() {
    if (!compiled_) {
        const DiscreteModel model = toDiscreteModel();
        compiled_ = std::make_unique<CompiledGraph>(model);
        int i = 0;
        for (VariableNode* v : variables()) variableIndex_[v] = i++;
        i = 0;
        for (FactorNode* f : factors()) factorIndex_[f] = i++;
    }
    return *compiled_;
}

int FactorGraph::indexOf(const VariableNode* v) const {
    auto it = variableIndex_.find(v);
    return it == variableIndex_.end() ? -1 : it->second;
}

int FactorGraph::indexOf(const FactorNode* f) const {
    auto it = factorIndex_.find(f);
    return it == factorIndex_.end() ? -1 : it->second;
}

const InferenceResult& FactorGraph::runInference() {
    hasResult_ = false;
    try {
        const CompiledGraph& graph = compiled();
        const Evidence evidence = collectEvidence();
        if (!algorithm_) algorithm_ = InferenceRegistry::create(inference_, graph);
        InferenceControl control;
        control.factorBeliefs = true;
        result_ = algorithm_->run(evidence, control);
    } catch (const FWError& e) {
        throw inNodeTerms(e, modelNodes(), errorLocation());
    }
    hasResult_ = true;
    reportChange(FWChange::Kind::DataChanged);  // the results
    return result_;
}

FactorGraph::ModelNodes FactorGraph::modelNodes() const {
    ModelNodes nodes;
    auto describe = [](const Node* n) { return ModelNode{n->id(), n->getType().toStdString(), n->name()}; };
    for (const FactorNode* f : factors()) nodes.factors.push_back(describe(f));
    for (const VariableNode* v : variables()) nodes.variables.push_back(describe(v));
    return nodes;
}

FWError FactorGraph::inNodeTerms(const FWError& engineError, const ModelNodes& nodes,
                                 const FWErrorLocation& graphLocation) {
    auto nodeAt = [&nodes](const QString& type, qint64 index) -> const ModelNode* {
        const std::vector<ModelNode>* all = type == QLatin1String("factor")     ? &nodes.factors
                                            : type == QLatin1String("variable") ? &nodes.variables
                                                                                : nullptr;
        if (!all || index < 0 || static_cast<std::size_t>(index) >= all->size()) return nullptr;
        return &(*all)[static_cast<std::size_t>(index)];
    };
    const FWError::Location& where = engineError.where();
    const ModelNode* located = nodeAt(QString::fromStdString(where.objectType), where.objectId);
    QString problem = QString::fromStdString(engineError.problem());
    if (located) {
        // "factor 3: ..." / "variable 2 ('X') has ...": the location names the node.
        static const QRegularExpression lead(QStringLiteral("^(factor|variable) \\d+( \\('[^']*'\\))?:? *"));
        problem.remove(lead);
    }
    // Any other "factor 3" / "variable 2 ('X')" in the text: by name.
    static const QRegularExpression element(QStringLiteral("\\b(factor|variable) (\\d+)( \\('[^']*'\\))?"));
    QString named;
    int from = 0;
    for (auto it = element.globalMatch(problem); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        const ModelNode* node = nodeAt(m.captured(1), m.captured(2).toLongLong());
        named += problem.mid(from, m.capturedStart() - from);
        named += node ? m.captured(1) + QStringLiteral(" '") + node->name + QLatin1Char('\'') : m.captured();
        from = m.capturedEnd();
    }
    named += problem.mid(from);
    FWError::Location at = graphLocation;
    if (located) {
        at.objectId = located->id;
        at.objectType = located->type;
        at.parameter.clear();
    }
    at.file = where.file;
    at.line = where.line;
    return FWError(named.toStdString(), at);
}

std::vector<double> FactorGraph::marginal(const VariableNode* v) const {
    const int i = indexOf(v);
    if (!hasResult_ || i < 0 || static_cast<std::size_t>(i) >= result_.marginals.size()) return {};
    return result_.marginals[static_cast<std::size_t>(i)];
}

std::vector<double> FactorGraph::factorBelief(const FactorNode* f) const {
    const int i = indexOf(f);
    if (!hasResult_ || i < 0 || static_cast<std::size_t>(i) >= result_.factorBeliefs.size()) return {};
    return result_.factorBeliefs[static_cast<std::size_t>(i)];
}

std::vector<double> FactorGraph::factorToVariableMessage(const FactorNode* f, const VariableNode* v) const {
    const int fi = indexOf(f);
    const int axis = f ? f->axisOf(v) : -1;
    if (!hasResult_ || !algorithm_ || !algorithm_->hasMessages() || fi < 0 || axis < 0) return {};
    const MessageView m = algorithm_->factorToVariable(compiled_->edge(fi, axis));
    return std::vector<double>(m.begin(), m.end());
}

std::vector<double> FactorGraph::variableToFactorMessage(const VariableNode* v, const FactorNode* f) const {
    const int fi = indexOf(f);
    const int axis = f ? f->axisOf(v) : -1;
    if (!hasResult_ || !algorithm_ || !algorithm_->hasMessages() || fi < 0 || axis < 0) return {};
    const MessageView m = algorithm_->variableToFactor(compiled_->edge(fi, axis));
    return std::vector<double>(m.begin(), m.end());
}
