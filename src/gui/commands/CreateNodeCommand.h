#pragma once

#include "gui/commands/EditorCommand.h"

#include <QPointF>

#include <functional>

class Node;

// Adds a node of any instantiable Node type, created by type name through
// FWSerializableFactory, to a factor graph. An optional initializer completes
// the new node (states, connections) on every redo, before the graph reports
// the change; it must look other objects up by id, since it runs again after
// an undo.
class CreateNodeCommand : public EditorCommand {
public:
    using Initializer = std::function<void(Node* node)>;

    CreateNodeCommand(EditorContext* context, qint64 graphId, const QString& type, const QString& name,
                      const QPointF& position, Initializer initialize = Initializer());
    void redo() override;
    void undo() override;
    // The node's id, known after the first redo.
    qint64 nodeId() const { return nodeId_; }
    QString nodeType() const { return type_; }

    std::vector<qint64> objects() const override { return {graphId_}; }

private:
    qint64 graphId_;
    QString type_;
    QString name_;
    QPointF position_;
    Initializer initialize_;
    qint64 nodeId_ = 0;
};
