#include "gui/canvas/ConnectionItem.h"

#include "gui/canvas/NodeItem.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <QtMath>

namespace {
constexpr double sideOffset = 5;
constexpr double boxSize = 9;
}  // namespace

ConnectionItem::ConnectionItem(NodeItem* factor, NodeItem* variable) : factor_(factor), variable_(variable) {
    setFlags(ItemIsSelectable);
    setZValue(1);
    adjust();
}

void ConnectionItem::adjust() {
    prepareGeometryChange();
    from_ = factor_->pos();
    to_ = variable_->pos();
    // The part of the line between the two nodes' outlines (a variable's
    // belief bars included), where the arrow boxes go so that no node
    // covers them; the whole line when the nodes overlap.
    const QRectF factorArea = factor_->sceneBoundingRect(), variableArea = variable_->sceneBoundingRect();
    const QLineF line(from_, to_);
    constexpr int samples = 64;
    int first = -1, last = -1;
    for (int i = 0; i <= samples; ++i) {
        const QPointF p = line.pointAt(static_cast<double>(i) / samples);
        if (factorArea.contains(p) || variableArea.contains(p)) continue;
        if (first < 0) first = i;
        last = i;
    }
    visibleFrom_ = first < 0 ? 0.0 : static_cast<double>(first) / samples;
    visibleTo_ = first < 0 ? 1.0 : static_cast<double>(last) / samples;
    update();
}

QLineF ConnectionItem::lineOf(Direction direction) const {
    QLineF base(from_, to_);
    if (base.length() < 1e-6) return base;
    const QPointF normal(-base.dy() / base.length(), base.dx() / base.length());
    const double side = direction == Direction::FactorToVariable ? sideOffset : -sideOffset;
    QLineF line(from_ + normal * side, to_ + normal * side);
    return direction == Direction::FactorToVariable ? line : QLineF(line.p2(), line.p1());
}

QRectF ConnectionItem::boxOf(Direction direction) const {
    const QLineF line = lineOf(direction);
    // Each direction's box a little past the middle of the visible part in
    // its direction of travel (0.6 and 0.4 of it, counted from the factor),
    // so that the two stand apart. lineOf runs from the direction's source.
    const double span = visibleTo_ - visibleFrom_;
    const double fromFactor = visibleFrom_ + (direction == Direction::FactorToVariable ? 0.6 : 0.4) * span;
    const QPointF c = line.pointAt(direction == Direction::FactorToVariable ? fromFactor : 1.0 - fromFactor);
    return QRectF(c.x() - boxSize / 2, c.y() - boxSize / 2, boxSize, boxSize);
}

QPointF ConnectionItem::arrowBoxCenter(Direction direction) const { return mapToScene(boxOf(direction).center()); }

bool ConnectionItem::arrowBoxAt(const QPointF& scenePos, Direction* direction) const {
    const QPointF p = mapFromScene(scenePos);
    for (Direction d : {Direction::FactorToVariable, Direction::VariableToFactor})
        if (boxOf(d).adjusted(-2, -2, 2, 2).contains(p)) {
            if (direction) *direction = d;
            return true;
        }
    return false;
}

QRectF ConnectionItem::boundingRect() const {
    return QRectF(from_, to_).normalized().adjusted(-sideOffset - boxSize, -sideOffset - boxSize, sideOffset + boxSize,
                                                    sideOffset + boxSize);
}

QPainterPath ConnectionItem::shape() const {
    QPainterPath path;
    for (Direction d : {Direction::FactorToVariable, Direction::VariableToFactor}) {
        const QLineF l = lineOf(d);
        path.moveTo(l.p1());
        path.lineTo(l.p2());
        path.addRect(boxOf(d));
    }
    QPainterPathStroker stroker;
    stroker.setWidth(8);
    return stroker.createStroke(path) + path;
}

void ConnectionItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) {
    (void)option;
    (void)widget;
    painter->setRenderHint(QPainter::Antialiasing);
    const QColor colour = isSelected() ? QColor(0x1f, 0x6f, 0xd0) : QColor(0x55, 0x66, 0x77);
    for (Direction d : {Direction::FactorToVariable, Direction::VariableToFactor}) {
        const QLineF l = lineOf(d);
        painter->setPen(QPen(colour, isSelected() ? 2.0 : 1.1));
        painter->drawLine(l);
        // The arrow box: a small square with a triangle pointing the way
        // the message travels.
        const QRectF box = boxOf(d);
        painter->setBrush(Qt::white);
        painter->drawRect(box);
        const double angle = std::atan2(l.dy(), l.dx());
        const QPointF c = box.center();
        const QPointF tip = c + QPointF(std::cos(angle), std::sin(angle)) * 3.5;
        const QPointF back1 = c + QPointF(std::cos(angle + 2.4), std::sin(angle + 2.4)) * 3.5;
        const QPointF back2 = c + QPointF(std::cos(angle - 2.4), std::sin(angle - 2.4)) * 3.5;
        painter->setBrush(colour);
        painter->setPen(Qt::NoPen);
        painter->drawPolygon(QPolygonF({tip, back1, back2}));
    }
}
