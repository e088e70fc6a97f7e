#include "gui/canvas/ConnectionItem.h"

#include "gui/canvas/NodeItem.h"

#include <QGraphicsScene>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <QtMath>

#include <cmath>
#include <vector>

namespace {
constexpr double sideOffset = 5;
constexpr double boxSize = 9;
}  // namespace

ConnectionItem::ConnectionItem(NodeItem* factor, NodeItem* variable) : factor_(factor), variable_(variable) {
    setFlags(ItemIsSelectable);
    setZValue(1);
    adjust();
}

QPointF ConnectionItem::curvePoint(double t) const {
    const double u = 1.0 - t;
    return u * u * from_ + 2.0 * u * t * control_ + t * t * to_;
}

QPointF ConnectionItem::chooseControlPoint() const {
    const QPointF middle = (from_ + to_) / 2.0;
    const QLineF chord(from_, to_);
    const double length = chord.length();
    QGraphicsScene* canvas = scene();
    if (!canvas || length < 1e-6) return middle;
    const QRectF factorArea = factor_->sceneBoundingRect(), variableArea = variable_->sceneBoundingRect();
    // The nodes near the connection, its own two aside.
    constexpr double clearance = 6;
    const double widest = 0.6 * length;
    std::vector<QRectF> obstacles;
    const QRectF around = QRectF(from_, to_).normalized().adjusted(-widest, -widest, widest, widest);
    for (QGraphicsItem* item : canvas->items(around, Qt::IntersectsItemBoundingRect, Qt::AscendingOrder))
        if (item->type() == NodeItem::Type && item != factor_ && item != variable_)
            obstacles.push_back(item->sceneBoundingRect().adjusted(-clearance, -clearance, clearance, clearance));
    // A pile of nodes (many at one place, as graphs built in code without
    // positions are) leaves no bend free; it is not worth the search.
    constexpr std::size_t mostObstacles = 64;
    if (obstacles.empty() || obstacles.size() > mostObstacles) return middle;
    const QPointF normal(-chord.dy() / length, chord.dx() / length);
    // How many samples of the curve through `control` (outside its own two
    // nodes) lie on another node.
    auto collisions = [&](const QPointF& control) {
        constexpr int samples = 48;
        int hits = 0;
        for (int i = 1; i < samples; ++i) {
            const double t = static_cast<double>(i) / samples, u = 1.0 - t;
            const QPointF p = u * u * from_ + 2.0 * u * t * control + t * t * to_;
            if (factorArea.contains(p) || variableArea.contains(p)) continue;
            for (const QRectF& r : obstacles)
                if (r.contains(p)) {
                    ++hits;
                    break;
                }
        }
        return hits;
    };
    // Straight if possible, else the smallest bend to either side that is
    // free; else the one that crosses least. The control point lies twice as
    // far out as the curve's apex.
    QPointF best = middle;
    int fewest = collisions(middle);
    if (fewest == 0) return middle;
    for (double bend : {0.15, 0.25, 0.35, 0.5, 0.6})
        for (double side : {1.0, -1.0}) {
            const QPointF control = middle + normal * (side * 2.0 * bend * length);
            const int hits = collisions(control);
            if (hits == 0) return control;
            if (hits < fewest) {
                fewest = hits;
                best = control;
            }
        }
    return best;
}

void ConnectionItem::adjust() {
    prepareGeometryChange();
    from_ = factor_->pos();
    to_ = variable_->pos();
    control_ = chooseControlPoint();
    bent_ = QLineF(control_, (from_ + to_) / 2.0).length() > 1e-6;
    // The part of the curve between the two nodes' outlines (a variable's
    // belief bars included), where the arrow boxes go so that no node
    // covers them; the whole curve when the nodes overlap.
    const QRectF factorArea = factor_->sceneBoundingRect(), variableArea = variable_->sceneBoundingRect();
    constexpr int samples = 64;
    int first = -1, last = -1;
    for (int i = 0; i <= samples; ++i) {
        const QPointF p = curvePoint(static_cast<double>(i) / samples);
        if (factorArea.contains(p) || variableArea.contains(p)) continue;
        if (first < 0) first = i;
        last = i;
    }
    visibleFrom_ = first < 0 ? 0.0 : static_cast<double>(first) / samples;
    visibleTo_ = first < 0 ? 1.0 : static_cast<double>(last) / samples;
    // What a click hits: both lines, widened, and the arrow boxes. Kept,
    // because the scene asks for it on every hit test.
    QPainterPath lines;
    for (Direction d : {Direction::FactorToVariable, Direction::VariableToFactor}) lines.addPath(pathOf(d));
    QPainterPathStroker stroker;
    stroker.setWidth(8);
    shape_ = stroker.createStroke(lines);
    shape_.setFillRule(Qt::WindingFill);
    for (Direction d : {Direction::FactorToVariable, Direction::VariableToFactor}) shape_.addRect(boxOf(d));
    update();
}

QPointF ConnectionItem::pointOn(Direction direction, double t, QPointF* tangent) const {
    // t counts from the factor. The derivative of the quadratic curve gives
    // the direction; each message's line runs beside the curve on its side.
    const QPointF d = 2.0 * (1.0 - t) * (control_ - from_) + 2.0 * t * (to_ - control_);
    const double length = std::hypot(d.x(), d.y());
    const QPointF along = length < 1e-9 ? QPointF(1, 0) : d / length;
    const QPointF normal(-along.y(), along.x());
    const bool outward = direction == Direction::FactorToVariable;
    if (tangent) *tangent = outward ? along : -along;
    return curvePoint(t) + normal * (outward ? sideOffset : -sideOffset);
}

QPainterPath ConnectionItem::pathOf(Direction direction) const {
    // From the message's source to its target.
    QPainterPath path;
    constexpr int segments = 24;
    const bool outward = direction == Direction::FactorToVariable;
    const int pieces = bent_ ? segments : 1;
    for (int i = 0; i <= pieces; ++i) {
        const double s = static_cast<double>(i) / pieces;
        const QPointF p = pointOn(direction, outward ? s : 1.0 - s);
        if (i == 0)
            path.moveTo(p);
        else
            path.lineTo(p);
    }
    return path;
}

QRectF ConnectionItem::boxOf(Direction direction) const {
    // Each direction's box a little past the middle of the visible part in
    // its direction of travel (0.6 and 0.4 of it, counted from the factor),
    // so that the two stand apart.
    const double span = visibleTo_ - visibleFrom_;
    const double fromFactor = visibleFrom_ + (direction == Direction::FactorToVariable ? 0.6 : 0.4) * span;
    const QPointF c = pointOn(direction, fromFactor);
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
    // The curve lies within the triangle of its end and control points.
    const QPolygonF hull({from_, control_, to_});
    return hull.boundingRect().adjusted(-sideOffset - boxSize, -sideOffset - boxSize, sideOffset + boxSize,
                                        sideOffset + boxSize);
}

QPainterPath ConnectionItem::shape() const { return shape_; }

void ConnectionItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) {
    (void)option;
    (void)widget;
    painter->setRenderHint(QPainter::Antialiasing);
    const QColor colour = isSelected() ? QColor(0x1f, 0x6f, 0xd0) : QColor(0x55, 0x66, 0x77);
    for (Direction d : {Direction::FactorToVariable, Direction::VariableToFactor}) {
        painter->setPen(QPen(colour, isSelected() ? 2.0 : 1.1));
        painter->setBrush(Qt::NoBrush);
        painter->drawPath(pathOf(d));
        // The arrow box: a small square with a triangle pointing the way
        // the message travels.
        const QRectF box = boxOf(d);
        painter->setBrush(Qt::white);
        painter->drawRect(box);
        const double span = visibleTo_ - visibleFrom_;
        QPointF way;
        pointOn(d, visibleFrom_ + (d == Direction::FactorToVariable ? 0.6 : 0.4) * span, &way);
        const double angle = std::atan2(way.y(), way.x());
        const QPointF c = box.center();
        const QPointF tip = c + QPointF(std::cos(angle), std::sin(angle)) * 3.5;
        const QPointF back1 = c + QPointF(std::cos(angle + 2.4), std::sin(angle + 2.4)) * 3.5;
        const QPointF back2 = c + QPointF(std::cos(angle - 2.4), std::sin(angle - 2.4)) * 3.5;
        painter->setBrush(colour);
        painter->setPen(Qt::NoPen);
        painter->drawPolygon(QPolygonF({tip, back1, back2}));
    }
}
