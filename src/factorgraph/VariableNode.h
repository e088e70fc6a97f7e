#pragma once

#include "factorgraph/Node.h"

#include <vector>

class EvidenceSource;
class FactorNode;

// A discrete variable (§2.2.1 "Flexibility"): a number of states that can
// change at any time (every connected factor is resampled along its axis,
// see TableOps::resizeAxis), and optional evidence. Evidence is either set
// here (clamped to a state, or a soft vector such as a population code,
// §3.2.7) or, when the node is observed and linked, taken from an
// EvidenceSource (a DataVariable).
class VariableNode : public Node {
public:
    explicit VariableNode(const QString& name = QString(), FWSerializable* parent = nullptr);
    ~VariableNode() override;

    QString getType() const override { return QStringLiteral("VariableNode"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    void establishConnections() override;

    int states() const { return states_; }
    // Resizes the variable and every connected factor. Throws FWError for n < 1.
    void setStates(int n);

    /// @name Evidence
    /// @{
    bool observed() const { return observed_; }
    void setObserved(bool observed);
    // One-hot evidence; throws FWError for a state outside [0, states).
    void clamp(int state);
    // A likelihood per state; throws FWError for a wrong length, negative or
    // non-finite entries, or all zeros.
    void setSoftEvidence(const std::vector<double>& likelihood);
    void clearEvidence();
    // The state set by clamp(), or -1.
    int clampedState() const;
    // The likelihood used by inference: the linked source's when observed
    // and linked, else the evidence set here; empty = none.
    std::vector<double> evidence() const;
    // The evidence set on the node itself (clamp / soft), empty = none.
    const std::vector<double>& localEvidence() const { return evidence_; }

    FWSerializable* evidenceSourceObject() const { return sourceObject_; }
    // Links an object that implements EvidenceSource (or nullptr); throws
    // FWError if it does not.
    void setEvidenceSource(FWSerializable* source);
    /// @}

    // Every factor of this graph connected to this variable.
    std::vector<FactorNode*> connectedFactors() const;

private:
    void checkEvidence(const std::vector<double>& e) const;

    int states_ = 2;
    bool observed_ = false;
    std::vector<double> evidence_;
    FWSerializable* sourceObject_ = nullptr;
};
