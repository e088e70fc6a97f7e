#include "factorgraph/VariableNode.h"

#include "factorgraph/EvidenceSource.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "framework/FWError.h"
#include "framework/FWSerializableFactory.h"

#include <cmath>

REGISTER_SERIALIZABLE(VariableNode, Node)

VariableNode::VariableNode(const QString& name, FWSerializable* parent) : Node(name, parent) {
    declareConnectedSerializable(QStringLiteral("evidenceSource"), QStringLiteral("FWSerializable"), &sourceObject_,
                                 QStringLiteral("observed data variable:"));
}

VariableNode::~VariableNode() {
    // Deleting a variable deletes its connections; the factors lose the axis
    // (summed out). When the whole graph goes, there is nothing to keep.
    FactorGraph* g = graph();
    if (g && !g->isBeingDestroyed())
        for (FactorNode* f : connectedFactors()) f->disconnect(this);
}

void VariableNode::serializeParameters(FWParameterSynchronizationInterface& archive) {
    Node::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("VariableNode")) == ARCHIVE_OK) {
        int n = states_;
        archive.synchronize(QStringLiteral("states"), n, FWParameterOptions::range(1, 1 << 20));
        bool obs = observed_;
        archive.synchronize(QStringLiteral("observed"), obs);
        std::vector<double> e = evidence_;
        archive.synchronize(QStringLiteral("evidence"), e);
        synchronizeConnectedSerializable(archive, &sourceObject_);
        archive.closeSection();
        if (archive.isLoading()) {
            if (n != states_) setStates(n);
            observed_ = obs;
            if (e != evidence_) {
                if (e.empty())
                    evidence_.clear();
                else
                    setSoftEvidence(e);
            }
        }
    }
}

void VariableNode::establishConnections() {
    Node::establishConnections();
    if (sourceObject_ && !dynamic_cast<EvidenceSource*>(sourceObject_))
        throw FWError("object " + std::to_string(sourceObject_->id()) + " (" + sourceObject_->getType().toStdString() +
                          ") cannot provide evidence",
                      errorLocation("evidenceSource"));
}

void VariableNode::setStates(int n) {
    if (n < 1) throw FWError("a variable needs at least one state, not " + std::to_string(n), errorLocation("states"));
    if (n == states_) return;
    const std::vector<FactorNode*> factors = connectedFactors();
    for (FactorNode* f : factors) f->resizeAxisOf(this, n);
    states_ = n;
    // Evidence of the old size means nothing now.
    evidence_.clear();
    if (FactorGraph* g = graph()) g->structureChanged();
    reportChange(FWChange::Kind::ParameterChanged);
}

void VariableNode::setObserved(bool observed) {
    if (observed == observed_) return;
    observed_ = observed;
    reportChange(FWChange::Kind::ParameterChanged);
}

void VariableNode::checkEvidence(const std::vector<double>& e) const {
    if (static_cast<int>(e.size()) != states_)
        throw FWError("evidence has " + std::to_string(e.size()) + " entries, but the variable has " +
                          std::to_string(states_) + " states",
                      errorLocation("evidence"));
    double sum = 0;
    for (double x : e) {
        if (!std::isfinite(x) || x < 0) throw FWError("evidence entries must be finite and >= 0", errorLocation("evidence"));
        sum += x;
    }
    if (sum <= 0) throw FWError("evidence is all zero", errorLocation("evidence"));
}

void VariableNode::clamp(int state) {
    if (state < 0 || state >= states_)
        throw FWError("state " + std::to_string(state) + " is outside [0, " + std::to_string(states_) + ")",
                      errorLocation("evidence"));
    std::vector<double> e(static_cast<std::size_t>(states_), 0.0);
    e[static_cast<std::size_t>(state)] = 1.0;
    evidence_ = std::move(e);
    reportChange(FWChange::Kind::ParameterChanged);
}

void VariableNode::setSoftEvidence(const std::vector<double>& likelihood) {
    checkEvidence(likelihood);
    evidence_ = likelihood;
    reportChange(FWChange::Kind::ParameterChanged);
}

void VariableNode::clearEvidence() {
    if (evidence_.empty()) return;
    evidence_.clear();
    reportChange(FWChange::Kind::ParameterChanged);
}

int VariableNode::clampedState() const {
    int state = -1;
    for (std::size_t i = 0; i < evidence_.size(); ++i) {
        if (evidence_[i] == 1.0 && state < 0)
            state = static_cast<int>(i);
        else if (evidence_[i] != 0.0)
            return -1;
    }
    return state;
}

std::vector<double> VariableNode::evidence() const {
    if (observed_ && sourceObject_)
        if (auto* source = dynamic_cast<const EvidenceSource*>(sourceObject_)) {
            std::vector<double> e = source->evidenceFor(*this);
            if (!e.empty()) {
                checkEvidence(e);
                return e;
            }
        }
    return evidence_;
}

void VariableNode::setEvidenceSource(FWSerializable* source) {
    if (source && !dynamic_cast<EvidenceSource*>(source))
        throw FWError(source->getType().toStdString() + " cannot provide evidence", errorLocation("evidenceSource"));
    setConnectedSerializable(QStringLiteral("evidenceSource"), source);
}

std::vector<FactorNode*> VariableNode::connectedFactors() const {
    std::vector<FactorNode*> result;
    FactorGraph* g = graph();
    if (!g) return result;
    for (FactorNode* f : g->factors())
        if (f->axisOf(this) >= 0) result.push_back(f);
    return result;
}
