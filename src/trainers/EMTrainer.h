#pragma once

#include "trainers/AbstractTrainer.h"

// Expectation maximisation (§3.3.2, eq. 3.5, after Rolfe [Rol06]):
//
//   f(x) <- f(x) * <p(X_a = x | Y^i, theta)>_i / p(X_a = x)
//
// E-step: the average clamped belief over the WHOLE batch; M-step at the
// end of the batch with the unclamped marginal p(X_a) of the same
// parameters. The rule assumes Z changes little, so this is a batch trainer:
// the GraphTrainer updates one EM trainer per round, in turn. For exact
// inference (trees) each such update cannot lower the log-likelihood:
// LL' - LL >= n * KL(<p(.|Y)> || p) >= 0.
//
// Entries are lower-bounded at minimumEntry (1e-9) so that a configuration
// the data never show does not become exactly zero (which would make the
// next update 0/0), and the table is normalised to sum 1 after each update
// (scaling a factor does not change the JPD, Z scales with it).
class EMTrainer : public AbstractTrainer {
public:
    explicit EMTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("EMTrainer"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    double minimumEntry() const { return minimumEntry_; }
    void setMinimumEntry(double minimum);  // throws FWError unless in (0, 1)

    bool isBatchTrainer() const override { return true; }
    void beginBatch(int dataPoints) override;
    void dataPoint(const InferenceResult& clamped, const FactorBelief& belief, int count) override;
    void endBatch(const MessageView& unclampedBelief) override;

private:
    double minimumEntry_ = 1e-9;
    std::vector<double> clampedSum_;  // sum_i p(X_a | Y^i)
    int points_ = 0;
};
