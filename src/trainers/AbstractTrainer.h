#pragma once

#include "factorgraph/engine/BeliefPropagation.h"
#include "framework/ExtendedConnectorClass.h"

#include <vector>

class FactorBelief;
class FactorNode;

// A trainer for one factor node (Table 2.3, §2.3.2): a child of a
// GraphTrainer, bound to its factor by the managed link `factor`, enabled
// or disabled individually. The GraphTrainer drives it through one batch
// (a training round) with three hooks:
//
//   beginBatch(n)              the batch of n data points starts;
//   dataPoint(clamped, b, n)   n data points with the same evidence Y^i were
//                              presented (n >= 1; the GraphTrainer runs each
//                              distinct evidence once): `clamped` is BP with
//                              the observed variables clamped to it,
//                              b = p(X_a | Y^i) the belief of this trainer's
//                              factor (only its possibly non-zero entries);
//   endBatch(p)                p = p(X_a), the factor's belief without
//                              evidence, computed once per update with the
//                              parameters the batch was seen with; the
//                              trainer updates its factor's table now.
//
// Averages over the batch, <p(X_a = x | Y^i)>_i, are what eqs. 3.1-3.5 use;
// the points of a batch come grouped and in no particular order, so a
// trainer must depend on their sum only (n times b, not b n times: the
// result may differ from n separate additions in the last bits).
class AbstractTrainer : public ExtendedConnectorClass {
public:
    explicit AbstractTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);

    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    FactorNode* factor() const { return factor_; }
    void setFactor(FactorNode* factor);
    bool enabled() const { return enabled_; }
    void setEnabled(bool enabled);
    // Updates made so far (endBatch calls).
    int updates() const { return updates_; }

    // A batch trainer's update (the EM rule, eq. 3.5) was derived assuming
    // that the partition function Z changes little, i.e. that the rest of
    // the graph stays as it was while the batch was seen: the GraphTrainer
    // lets only ONE batch trainer update per round, the batch trainers
    // taking turns. Other trainers (counting, gradient ascent) update every
    // round.
    virtual bool isBatchTrainer() const = 0;

    virtual void beginBatch(int dataPoints) = 0;
    virtual void dataPoint(const InferenceResult& clamped, const FactorBelief& belief, int count) = 0;
    virtual void endBatch(const MessageView& unclampedBelief) = 0;

protected:
    // Writes `table` into the factor (which updates the graph's compiled
    // form in place) and counts the update.
    void storeTable(std::vector<double> table);
    // Raises entries below `minimum` to it, then scales to sum 1.
    static void lowerBoundAndNormalize(std::vector<double>& table, double minimum);

private:
    FactorNode* factor_ = nullptr;
    bool enabled_ = true;
    int updates_ = 0;
};
