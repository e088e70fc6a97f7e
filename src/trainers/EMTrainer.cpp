#include "trainers/EMTrainer.h"

#include "factorgraph/FactorNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/FactorBelief.h"

REGISTER_SERIALIZABLE(EMTrainer, AbstractTrainer)

EMTrainer::EMTrainer(const QString& name, FWSerializable* parent) : AbstractTrainer(name, parent) {}

void EMTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    AbstractTrainer::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("EMTrainer")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("minimumEntry"), minimumEntry_, FWParameterOptions::range(1e-300, 0.5));
        archive.closeSection();
    }
}

void EMTrainer::setMinimumEntry(double minimum) {
    if (!(minimum > 0.0 && minimum < 1.0)) {
        FWError::Location where = errorLocation("minimumEntry");
        throw FWError("the lower bound of the entries must lie in (0, 1)", where);
    }
    minimumEntry_ = minimum;
    contentsChanged();
}

void EMTrainer::beginBatch(int) {
    clampedSum_.assign(factor()->tableSize(), 0.0);
    points_ = 0;
}

void EMTrainer::dataPoint(const InferenceResult&, const FactorBelief& belief, int count) {
    belief.addTo(clampedSum_.data(), count);
    points_ += count;
}

void EMTrainer::endBatch(const MessageView& unclampedBelief) {
    if (points_ == 0) return;
    std::vector<double> table = factor()->table();
    const double inverseCount = 1.0 / points_;
    for (std::size_t x = 0; x < table.size(); ++x) {
        const double p = unclampedBelief[x];
        // Eq. 3.5. p(x) = 0 only where f(x) = 0 or the rest of the graph
        // rules x out; then the data cannot show x either: leave it to the bound.
        table[x] = p > 0.0 ? table[x] * (clampedSum_[x] * inverseCount) / p : 0.0;
    }
    lowerBoundAndNormalize(table, minimumEntry_);
    storeTable(std::move(table));
}
