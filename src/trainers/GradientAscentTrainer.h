#pragma once

#include "trainers/AbstractTrainer.h"

// Gradient ascent on the log-likelihood (§3.3.1):
//
//   gradient     g(x) = (<p(X_a = x | Y^i)>_i - p(X_a = x)) / f(x)     (eq. 3.1)
//   direction    D_t  = g / ||g||_2                                     (eq. 3.3)
//   low-pass     F_t  = F_{t-1} + filterConstant * (D_t - F_{t-1})
//   step         f   <- f + eta_t * ||f||_2 * F_t                       (eq. 3.2)
//   rate         eta_t = eta_{t-1} * (1 + (a - 1) cos(gamma))    if gamma <= 90 deg
//                eta_t = eta_{t-1} * (1 + (1 - 1/b) cos(gamma))  else   (eq. 3.4)
//
// with gamma the angle between D_t and D_{t-1}: the rate grows by up to a
// while successive gradients agree and shrinks by up to b when they point
// back (a = 1.1, b = 3 in the dissertation). The filter keeps the
// parameters from circling around the maximum, so eta can be larger.
// The step is measured relative to the table's L2 norm, which makes
// learningRate independent of the table size (the table sums to 1 after
// every update). Entries are kept >= minimumEntry (1e-9), then the table
// is normalised.
//
// learningRate is the current eta: it adapts during training and is saved
// with the setup. The filter state (F, D_{t-1}) is not saved: after loading
// the first update starts it afresh.
class GradientAscentTrainer : public AbstractTrainer {
public:
    explicit GradientAscentTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("GradientAscentTrainer"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    double learningRate() const { return learningRate_; }
    void setLearningRate(double eta);          // > 0
    double increaseFactor() const { return increaseFactor_; }
    void setIncreaseFactor(double a);          // >= 1
    double decreaseFactor() const { return decreaseFactor_; }
    void setDecreaseFactor(double b);          // >= 1
    double filterConstant() const { return filterConstant_; }
    void setFilterConstant(double k);          // in (0, 1]; 1 = no filtering
    double minimumEntry() const { return minimumEntry_; }
    void setMinimumEntry(double minimum);      // in (0, 1)

    bool isBatchTrainer() const override { return false; }
    void beginBatch(int dataPoints) override;
    void dataPoint(const InferenceResult& clamped, const FactorBelief& belief, int count) override;
    void endBatch(const MessageView& unclampedBelief) override;

private:
    [[noreturn]] void badValue(const char* parameter, const std::string& problem) const;

    double learningRate_ = 0.1;
    double increaseFactor_ = 1.1;
    double decreaseFactor_ = 3.0;
    double filterConstant_ = 0.5;
    double minimumEntry_ = 1e-9;

    std::vector<double> clampedSum_;
    int points_ = 0;
    std::vector<double> previousDirection_;  // D_{t-1}
    std::vector<double> filtered_;           // F_{t-1}
};
