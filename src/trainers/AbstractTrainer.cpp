#include "trainers/AbstractTrainer.h"

#include "factorgraph/FactorNode.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <numeric>

REGISTER_ABSTRACT_SERIALIZABLE(AbstractTrainer, ExtendedConnectorClass)

AbstractTrainer::AbstractTrainer(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("factor"), QStringLiteral("FactorNode"), &factor_,
                                 QStringLiteral("trained factor node:"));
}

void AbstractTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("AbstractTrainer")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &factor_);
        archive.synchronize(QStringLiteral("enabled"), enabled_);
        archive.synchronize(QStringLiteral("updates"), updates_, FWParameterOptions::readOnlyValue());
        archive.closeSection();
    }
}

void AbstractTrainer::setFactor(FactorNode* factor) { setConnectedSerializable(QStringLiteral("factor"), factor); }

void AbstractTrainer::setEnabled(bool enabled) {
    if (enabled == enabled_) return;
    enabled_ = enabled;
    contentsChanged();
}

void AbstractTrainer::storeTable(std::vector<double> table) {
    factor_->setTable(std::move(table));
    ++updates_;
    contentsChanged();
}

void AbstractTrainer::lowerBoundAndNormalize(std::vector<double>& table, double minimum) {
    for (double& x : table) x = std::max(x, minimum);
    const double sum = std::accumulate(table.begin(), table.end(), 0.0);
    if (sum > 0.0)
        for (double& x : table) x /= sum;
}
