#pragma once

#include "gui/jobs/InferenceResults.h"

#include <QGraphicsItem>
#include <QPainterPath>

class NodeItem;

// A connection between a factor and a variable, drawn as two parallel
// lines, one per message direction, each with a small arrow box. Dragging
// an arrow box with the right button drops a MessageDisplayItem of that
// message onto the canvas. Where the straight line would run through
// another node, the connection bends around it (a quadratic curve to the
// side that is free).
class ConnectionItem : public QGraphicsItem {
public:
    enum { Type = UserType + 2 };
    using Direction = InferenceResults::Direction;

    ConnectionItem(NodeItem* factor, NodeItem* variable);
    int type() const override { return Type; }

    NodeItem* factorItem() const { return factor_; }
    NodeItem* variableItem() const { return variable_; }
    // Recomputes the geometry (and the bend) after a node moved.
    void adjust();
    // Whether the connection is drawn as a curve around another node.
    bool isBent() const { return bent_; }
    // The path of one direction's line in scene coordinates (tests).
    QPainterPath pathOf(Direction direction) const;

    // Which message's arrow box lies at `scenePos`, if any.
    bool arrowBoxAt(const QPointF& scenePos, Direction* direction) const;
    // Centre of a message's arrow box in scene coordinates (tests, layout).
    QPointF arrowBoxCenter(Direction direction) const;

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    // The control point of the curve from factor to variable: the midpoint
    // when nothing is in the way, else pushed to the freer side.
    QPointF chooseControlPoint() const;
    // Points of the quadratic curve from_ -> control_ -> to_ (t in [0, 1]).
    QPointF curvePoint(double t) const;
    QRectF boxOf(Direction direction) const;
    // The point and the direction of travel at `t` along one direction's line.
    QPointF pointOn(Direction direction, double t, QPointF* tangent = nullptr) const;

    NodeItem* factor_;
    NodeItem* variable_;
    QPointF from_, to_;  // factor centre, variable centre
    QPointF control_;    // of the quadratic curve; the midpoint when straight
    bool bent_ = false;
    QPainterPath shape_;
    // The part of from_ -> to_ outside both nodes, as line parameters.
    double visibleFrom_ = 0, visibleTo_ = 1;
};
