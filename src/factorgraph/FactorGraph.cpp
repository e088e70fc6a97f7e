#include "factorgraph/FactorGraph.h"

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/JunctionTree.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <cmath>

REGISTER_SERIALIZABLE(FactorGraph, FWConnectorClass)

FactorGraph::FactorGraph(const QString& name, FWSerializable* parent) : FWConnectorClass(name, parent) {}

FactorGraph::~FactorGraph() = default;

bool FactorGraph::acceptsParent(const FWSerializable& parent) const { return !dynamic_cast<const Node*>(&parent); }

void FactorGraph::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("FactorGraph")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("method"), method_, {"bp", "maxprod", "exact"});
        archive.synchronize(QStringLiteral("schedule"), schedule_, {"sequential", "parallel"});
        archive.synchronize(QStringLiteral("damping"), damping_, FWParameterOptions::range(0, 0.999));
        archive.synchronize(QStringLiteral("tolerance"), tolerance_, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("maxIterations"), maxIterations_, FWParameterOptions::range(1, 1e7));
        archive.synchronize(QStringLiteral("threads"), threads_, FWParameterOptions::range(1, 64));
        archive.synchronize(QStringLiteral("maxExactEntries"), maxExactEntries_, FWParameterOptions::range(0, 1e15));
        archive.closeSection();
    }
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
    BPOptions o;
    o.schedule = schedule_ == Schedule::Sequential ? BPOptions::Schedule::Sequential : BPOptions::Schedule::Parallel;
    o.damping = damping_;
    o.tolerance = tolerance_;
    o.maxIterations = maxIterations_;
    o.threads = threads_;
    o.maxProduct = method_ == Method::MaxProduct;
    return o;
}

void FactorGraph::setBpOptions(const BPOptions& o) {
    schedule_ = o.schedule == BPOptions::Schedule::Sequential ? Schedule::Sequential : Schedule::Parallel;
    damping_ = o.damping;
    tolerance_ = o.tolerance;
    maxIterations_ = o.maxIterations;
    threads_ = o.threads;
    if (o.maxProduct)
        method_ = Method::MaxProduct;
    else if (method_ == Method::MaxProduct)
        method_ = Method::BeliefPropagation;
    contentsChanged();
}

void FactorGraph::structureChanged() {
    bp_.reset();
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

const BPResult& FactorGraph::runInference() {
    hasResult_ = false;
    const CompiledGraph& graph = compiled();
    const Evidence evidence = collectEvidence();
    try {
        if (method_ == Method::Exact) {
            bp_.reset();
            const DiscreteModel model = toDiscreteModel();
            const JunctionTree tree(model, static_cast<double>(maxExactEntries_));
            const ExactResult exact = tree.run(evidence, JunctionTree::Mode::SumProduct);
            result_ = BPResult();
            result_.marginals = exact.marginals;
            result_.factorBeliefs = exact.factorBeliefs;
            result_.logZ = exact.logZ;
            result_.converged = true;
            result_.exact = true;
            result_.map = tree.run(evidence, JunctionTree::Mode::MaxProduct).map;
        } else {
            if (!bp_)
                bp_ = std::make_unique<BeliefPropagation>(graph, bpOptions());
            else
                bp_->setOptions(bpOptions());
            result_ = bp_->run(evidence);
        }
    } catch (const FWError& e) {
        FWError::Location where = errorLocation();
        throw e.within(where);
    }
    hasResult_ = true;
    contentsChanged();
    return result_;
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
    if (!hasResult_ || !bp_ || fi < 0 || axis < 0) return {};
    const MessageView m = bp_->factorToVariable(bp_->edgeOf(fi, axis));
    return std::vector<double>(m.begin(), m.end());
}

std::vector<double> FactorGraph::variableToFactorMessage(const VariableNode* v, const FactorNode* f) const {
    const int fi = indexOf(f);
    const int axis = f ? f->axisOf(v) : -1;
    if (!hasResult_ || !bp_ || fi < 0 || axis < 0) return {};
    const MessageView m = bp_->variableToFactor(bp_->edgeOf(fi, axis));
    return std::vector<double>(m.begin(), m.end());
}
