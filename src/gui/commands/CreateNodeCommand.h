#pragma once

#include "gui/commands/EditorCommand.h"

#include <QPointF>

// Adds a node (FactorNode, VariableNode or a subclass) to a factor graph.
class CreateNodeCommand : public EditorCommand {
public:
    CreateNodeCommand(EditorContext* context, qint64 graphId, const QString& type, const QString& name,
                      const QPointF& position);
    void redo() override;
    void undo() override;
    // The node's id, known after the first redo.
    qint64 nodeId() const { return nodeId_; }

private:
    qint64 graphId_;
    QString type_;
    QString name_;
    QPointF position_;
    qint64 nodeId_ = 0;
};
