#pragma once

#include "trainers/AbstractTrainer.h"

// Counting (§3.2.4): the factor becomes the normalised histogram of the
// data, f(x) = (sum_i p(X_a = x | Y^i) + pseudoCount) / sum. With
// single-state evidence on all of the factor's variables each data point
// adds exactly 1 to the bin of its joint configuration, so this is the
// observed frequency of every configuration — the maximum-likelihood JPD of
// a single factor connecting all observed variables. With soft evidence
// (population codes) or hidden variables it counts the clamped beliefs.
//
// pseudoCount (>= 0) is a uniform (Dirichlet) prior: it keeps unseen
// configurations possible, so that later evidence at them does not have
// probability zero.
class CountingTrainer : public AbstractTrainer {
public:
    explicit CountingTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("CountingTrainer"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    double pseudoCount() const { return pseudoCount_; }
    void setPseudoCount(double count);  // throws FWError for negative / non-finite

    bool isBatchTrainer() const override { return false; }
    void beginBatch(int dataPoints) override;
    void dataPoint(const InferenceResult& clamped, const FactorBelief& belief, int count) override;
    void endBatch(const MessageView& unclampedBelief) override;

private:
    double pseudoCount_ = 0.0;
    std::vector<double> histogram_;
};
