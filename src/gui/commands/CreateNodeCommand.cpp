#include "gui/commands/CreateNodeCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/Node.h"
#include "framework/FWSerializableFactory.h"

CreateNodeCommand::CreateNodeCommand(EditorContext* context, qint64 graphId, const QString& type, const QString& name,
                                     const QPointF& position, Initializer initialize)
    : EditorCommand(context, QStringLiteral("Create %1 '%2'").arg(type, name)), graphId_(graphId), type_(type),
      name_(name), position_(position), initialize_(std::move(initialize)) {}

void CreateNodeCommand::redo() {
    auto* graph = find<FactorGraph>(graphId_);
    checkNotBusy(graph);
    if (!FWSerializableFactory::instance().isA(type_, QStringLiteral("Node")))
        throw FWError(type_.toStdString() + " is not a node type");
    FWSerializable* created = FWSerializableFactory::instance().create(type_, name_, graph);
    auto* node = dynamic_cast<Node*>(created);
    if (!node) {
        delete created;
        throw FWError("cannot create a " + type_.toStdString());
    }
    // Redo after undo brings back the same id, so later commands find it.
    if (nodeId_)
        node->setId(nodeId_);
    else
        nodeId_ = node->id();
    node->setPosition(position_);
    if (initialize_) {
        try {
            initialize_(node);
        } catch (...) {
            delete node;
            throw;
        }
    }
    // The graph has reported the new child (ChildAdded) to its observers.
}

void CreateNodeCommand::undo() {
    find<FactorGraph>(graphId_);  // throws when the graph is gone
    // The graph reports the removal (ChildRemoved).
    delete find<Node>(nodeId_);
}
