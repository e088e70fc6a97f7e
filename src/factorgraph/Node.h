#pragma once

#include "framework/ExtendedConnectorClass.h"

#include <QPointF>

class FactorGraph;

// A node of a factor graph (Table 2.3): a child of its FactorGraph with a
// position on the canvas. Subclasses are VariableNode and FactorNode; a node
// type with its own message rule derives from one of them.
class Node : public ExtendedConnectorClass {
public:
    explicit Node(const QString& name = QString(), FWSerializable* parent = nullptr);

    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    // A node belongs to a FactorGraph.
    bool acceptsParent(const FWSerializable& parent) const override;

    // The graph this node belongs to (its parent), or nullptr.
    FactorGraph* graph() const;

    QPointF position() const { return position_; }
    void setPosition(const QPointF& position);

private:
    QPointF position_;
};
