#pragma once

#include "gui/jobs/InferenceResults.h"

#include <QGraphicsItem>

class NodeItem;

// A connection between a factor and a variable, drawn as two parallel
// lines, one per message direction, each with a small arrow box. Dragging
// an arrow box with the right button drops a MessageDisplayItem of that
// message onto the canvas.
class ConnectionItem : public QGraphicsItem {
public:
    enum { Type = UserType + 2 };
    using Direction = InferenceResults::Direction;

    ConnectionItem(NodeItem* factor, NodeItem* variable);
    int type() const override { return Type; }

    NodeItem* factorItem() const { return factor_; }
    NodeItem* variableItem() const { return variable_; }
    // Recomputes the geometry after a node moved.
    void adjust();

    // Which message's arrow box lies at `scenePos`, if any.
    bool arrowBoxAt(const QPointF& scenePos, Direction* direction) const;
    // Centre of a message's arrow box in scene coordinates (tests, layout).
    QPointF arrowBoxCenter(Direction direction) const;

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    // The line of one direction, offset to its side, in item coordinates.
    QLineF lineOf(Direction direction) const;
    QRectF boxOf(Direction direction) const;

    NodeItem* factor_;
    NodeItem* variable_;
    QPointF from_, to_;  // factor centre, variable centre
    // The part of from_ -> to_ outside both nodes, as line parameters.
    double visibleFrom_ = 0, visibleTo_ = 1;
};
