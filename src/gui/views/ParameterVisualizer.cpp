#include "gui/views/ParameterVisualizer.h"

#include "framework/FWParameterTree.h"
#include "framework/FWSerializable.h"
#include "gui/views/ViewRegistry.h"

#include <QTreeWidget>
#include <QVBoxLayout>

REGISTER_VISUALIZER(FWSerializable, ParameterVisualizer, "parameters", "Parameters")

ParameterVisualizer::ParameterVisualizer(FWSerializable* serializable, QWidget* parentWidget)
    : BasicSerializableVisualizer(serializable, parentWidget), tree_(new QTreeWidget(this)) {
    tree_->setHeaderLabels({tr("Property"), tr("Value")});
    tree_->setColumnWidth(0, 160);
    getLayout()->addWidget(tree_);
    rebuild();
}

void ParameterVisualizer::serializableChanged(FWSerializable* serializable) {
    if (serializable == getConnectedSerializable()) rebuild();
}

void ParameterVisualizer::rebuild() {
    tree_->clear();
    FWSerializable* object = getConnectedSerializable();
    if (!object) return;
    FWTreeSavingArchive archive;
    object->serializeParameters(archive);
    auto* head = new QTreeWidgetItem(tree_, {object->name(), object->getType()});
    QFont bold = head->font(0);
    bold.setBold(true);
    head->setFont(0, bold);
    for (const FWParameterTreeItem& section : archive.tree().children) {
        auto* s = new QTreeWidgetItem(tree_, {section.name});
        s->setFont(0, bold);
        for (const FWParameterTreeItem& p : section.children)
            new QTreeWidgetItem(s, {p.name, p.value.toString()});
    }
    tree_->expandAll();
}
