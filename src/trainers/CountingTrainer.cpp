#include "trainers/CountingTrainer.h"

#include "factorgraph/FactorNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/FactorBelief.h"

#include <cmath>
#include <numeric>

REGISTER_SERIALIZABLE(CountingTrainer, AbstractTrainer)

CountingTrainer::CountingTrainer(const QString& name, FWSerializable* parent) : AbstractTrainer(name, parent) {}

void CountingTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    AbstractTrainer::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("CountingTrainer")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("pseudoCount"), pseudoCount_, FWParameterOptions::range(0, 1e12));
        archive.closeSection();
    }
}

void CountingTrainer::setPseudoCount(double count) {
    if (!std::isfinite(count) || count < 0) {
        FWError::Location where = errorLocation("pseudoCount");
        throw FWError("the pseudo-count must be a finite number >= 0", where);
    }
    pseudoCount_ = count;
    contentsChanged();
}

void CountingTrainer::beginBatch(int) { histogram_.assign(factor()->tableSize(), 0.0); }

void CountingTrainer::dataPoint(const InferenceResult&, const FactorBelief& belief, int count) {
    belief.addTo(histogram_.data(), count);
}

void CountingTrainer::endBatch(const MessageView&) {
    for (double& h : histogram_) h += pseudoCount_;
    const double total = std::accumulate(histogram_.begin(), histogram_.end(), 0.0);
    if (!(total > 0.0)) return;  // an empty batch without prior: nothing counted, nothing to change
    for (double& h : histogram_) h /= total;
    storeTable(std::move(histogram_));
    histogram_.clear();
}
