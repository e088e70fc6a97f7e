#include "trainers/GradientAscentTrainer.h"

#include "factorgraph/FactorNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/FactorBelief.h"

#include <cmath>

REGISTER_SERIALIZABLE(GradientAscentTrainer, AbstractTrainer)

GradientAscentTrainer::GradientAscentTrainer(const QString& name, FWSerializable* parent)
    : AbstractTrainer(name, parent) {}

void GradientAscentTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    AbstractTrainer::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("GradientAscentTrainer")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("learningRate"), learningRate_, FWParameterOptions::range(1e-300, 1e6));
        archive.synchronize(QStringLiteral("increaseFactor"), increaseFactor_, FWParameterOptions::range(1, 100));
        archive.synchronize(QStringLiteral("decreaseFactor"), decreaseFactor_, FWParameterOptions::range(1, 100));
        archive.synchronize(QStringLiteral("filterConstant"), filterConstant_, FWParameterOptions::range(1e-6, 1));
        archive.synchronize(QStringLiteral("minimumEntry"), minimumEntry_, FWParameterOptions::range(1e-300, 0.5));
        archive.closeSection();
    }
}

void GradientAscentTrainer::badValue(const char* parameter, const std::string& problem) const {
    FWError::Location where = errorLocation(parameter);
    throw FWError(problem, where);
}

void GradientAscentTrainer::setLearningRate(double eta) {
    if (!(eta > 0.0) || !std::isfinite(eta)) badValue("learningRate", "the learning rate must be > 0");
    learningRate_ = eta;
    contentsChanged();
}

void GradientAscentTrainer::setIncreaseFactor(double a) {
    if (!(a >= 1.0) || !std::isfinite(a)) badValue("increaseFactor", "the increase factor a must be >= 1");
    increaseFactor_ = a;
    contentsChanged();
}

void GradientAscentTrainer::setDecreaseFactor(double b) {
    if (!(b >= 1.0) || !std::isfinite(b)) badValue("decreaseFactor", "the decrease factor b must be >= 1");
    decreaseFactor_ = b;
    contentsChanged();
}

void GradientAscentTrainer::setFilterConstant(double k) {
    if (!(k > 0.0 && k <= 1.0)) badValue("filterConstant", "the filter constant must lie in (0, 1]");
    filterConstant_ = k;
    contentsChanged();
}

void GradientAscentTrainer::setMinimumEntry(double minimum) {
    if (!(minimum > 0.0 && minimum < 1.0)) badValue("minimumEntry", "the lower bound of the entries must lie in (0, 1)");
    minimumEntry_ = minimum;
    contentsChanged();
}

void GradientAscentTrainer::beginBatch(int) {
    clampedSum_.assign(factor()->tableSize(), 0.0);
    points_ = 0;
}

void GradientAscentTrainer::dataPoint(const InferenceResult&, const FactorBelief& belief, int count) {
    belief.addTo(clampedSum_.data(), count);
    points_ += count;
}

void GradientAscentTrainer::endBatch(const MessageView& unclampedBelief) {
    if (points_ == 0) return;
    std::vector<double> table = factor()->table();
    const std::size_t n = table.size();
    const double inverseCount = 1.0 / points_;
    // Eq. 3.1 (the factor's entries are > 0 after the first update; an
    // entry that is 0 before it gets no gradient of its own).
    std::vector<double> direction(n);
    double norm2 = 0.0, table2 = 0.0;
    for (std::size_t x = 0; x < n; ++x) {
        const double f = table[x];
        direction[x] = f > 0.0 ? (clampedSum_[x] * inverseCount - unclampedBelief[x]) / f : 0.0;
        norm2 += direction[x] * direction[x];
        table2 += f * f;
    }
    if (!(norm2 > 0.0)) return;  // at the maximum (or no information): nothing to follow
    const double inverseNorm = 1.0 / std::sqrt(norm2);
    for (double& d : direction) d *= inverseNorm;  // eq. 3.3

    if (previousDirection_.size() == n) {
        double cosGamma = 0.0;  // both are unit vectors
        for (std::size_t x = 0; x < n; ++x) cosGamma += direction[x] * previousDirection_[x];
        const double factor = cosGamma >= 0.0 ? increaseFactor_ - 1.0 : 1.0 - 1.0 / decreaseFactor_;
        learningRate_ += factor * cosGamma * learningRate_;  // eq. 3.4
        for (std::size_t x = 0; x < n; ++x) filtered_[x] += filterConstant_ * (direction[x] - filtered_[x]);
    } else {
        filtered_ = direction;
    }
    const double step = learningRate_ * std::sqrt(table2);
    for (std::size_t x = 0; x < n; ++x) table[x] += step * filtered_[x];  // eq. 3.2
    previousDirection_ = std::move(direction);
    lowerBoundAndNormalize(table, minimumEntry_);
    storeTable(std::move(table));
}
