#include "gui/visualizers/FactorContentsVisualizer.h"

#include "factorgraph/FactorNode.h"
#include "gui/factortable/FactorTableWidget.h"
#include "gui/views/ViewRegistry.h"

#include <QVBoxLayout>

REGISTER_VISUALIZER(FactorNode, FactorContentsVisualizer, "contents", "Factor contents")

FactorContentsVisualizer::FactorContentsVisualizer(FactorNode* factor, QWidget* parentWidget)
    : BasicSerializableVisualizer(factor, parentWidget), table_(new FactorTableWidget(this)) {
    table_->setFactor(factor);
    getLayout()->addWidget(table_);
}

void FactorContentsVisualizer::serializableChanged(FWSerializable* serializable) {
    if (serializable == getConnectedSerializable()) table_->refresh();
}

void FactorContentsVisualizer::serializableDestroyed(FWSerializable* serializable) {
    if (serializable == getConnectedSerializable()) table_->setFactor(nullptr);
    BasicSerializableVisualizer::serializableDestroyed(serializable);
}
