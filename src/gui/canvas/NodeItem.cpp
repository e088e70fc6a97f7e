#include "gui/canvas/NodeItem.h"

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/app/EditorContext.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/FactorGraphScene.h"

#include <QFontMetricsF>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QStyleOptionGraphicsItem>

#include <algorithm>

namespace {
constexpr double beliefHeight = 22;
}  // namespace

NodeItem::NodeItem(qint64 nodeId, const Style& style) : nodeId_(nodeId), style_(style) {
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setZValue(style.z);
}

void NodeItem::syncFrom(Node* node) {
    prepareGeometryChange();
    name_ = node->name();
    syncDetails(node);
    QFont font;
    font.setPointSizeF(8.5);
    font.setBold(true);
    width_ = std::min(220.0, QFontMetricsF(font).horizontalAdvance(name_) + 16);
    if (pos() != node->position()) setPos(node->position());
    update();
}

void NodeItem::syncDetails(Node* node) { detail_ = node->getType(); }

void NodeItem::setBelief(std::vector<double> belief) {
    if (belief == belief_) return;
    prepareGeometryChange();
    belief_ = std::move(belief);
    update();
}

QRectF NodeItem::body() const {
    const double w = std::max(style_.minimumSize.width(), width_);
    const double h = style_.minimumSize.height();
    return QRectF(-w / 2, -h / 2, w, h);
}

void NodeItem::paintShape(QPainter* painter, const QRectF& r) {
    switch (style_.shape) {
    case Shape::Rectangle:
        painter->drawRect(r);
        break;
    case Shape::RoundedRectangle:
        painter->drawRoundedRect(r, 14, 14);
        break;
    case Shape::Ellipse:
        painter->drawEllipse(r);
        break;
    case Shape::Diamond:
        painter->drawPolygon(QPolygonF({QPointF(r.center().x(), r.top()), QPointF(r.right(), r.center().y()),
                                        QPointF(r.center().x(), r.bottom()), QPointF(r.left(), r.center().y())}));
        break;
    }
}

QRectF NodeItem::boundingRect() const {
    QRectF r = body().adjusted(-3, -3, 3, 3);
    if (!belief_.empty()) r.setBottom(r.bottom() + beliefHeight + 4);
    return r;
}

void NodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) {
    (void)option;
    (void)widget;
    painter->setRenderHint(QPainter::Antialiasing);
    const QRectF r = body();
    QPen pen(isSelected() ? QColor(0x1f, 0x6f, 0xd0) : QColor(0x29, 0x48, 0x6b), isSelected() ? 2.5 : 1.4);
    QColor fill = style_.fill;
    if (highlighted_) {
        fill = QColor(0xf6, 0xc2, 0x7a);
        pen.setWidthF(pen.widthF() + 1.5);
        pen.setColor(isSelected() ? pen.color() : QColor(0xa0, 0x5a, 0x10));
    }
    painter->setPen(pen);
    painter->setBrush(fill);
    paintShape(painter, r);

    painter->setPen(Qt::black);
    QFont font = painter->font();
    font.setPointSizeF(8.5);
    font.setBold(true);
    painter->setFont(font);
    const QRectF top(r.left() + 2, r.top() + 2, r.width() - 4, r.height() / 2);
    painter->drawText(top, Qt::AlignHCenter | Qt::AlignBottom,
                      painter->fontMetrics().elidedText(name_, Qt::ElideRight, static_cast<int>(top.width())));
    font.setBold(false);
    font.setPointSizeF(7.5);
    painter->setFont(font);
    painter->setPen(QColor(0x44, 0x44, 0x44));
    painter->drawText(QRectF(r.left(), r.center().y() + 1, r.width(), r.height() / 2 - 2), Qt::AlignHCenter | Qt::AlignTop,
                      detail_);

    if (belief_.empty()) return;
    // The belief as bars under the node: one bar per state, height = p.
    const QRectF area(r.left(), r.bottom() + 3, r.width(), beliefHeight);
    painter->setPen(QColor(0x99, 0x99, 0x99));
    painter->setBrush(QColor(0xfa, 0xfa, 0xfa));
    painter->drawRect(area);
    const double bar = area.width() / static_cast<double>(belief_.size());
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(0x3b, 0x8e, 0x4f));
    for (std::size_t i = 0; i < belief_.size(); ++i) {
        const double p = std::clamp(belief_[i], 0.0, 1.0);
        const double h = (area.height() - 2) * p;
        painter->drawRect(QRectF(area.left() + bar * static_cast<double>(i) + 1, area.bottom() - 1 - h,
                                 std::max(1.0, bar - 2), h));
    }
}

QVariant NodeItem::itemChange(GraphicsItemChange change, const QVariant& value) {
    if (change == ItemPositionChange)
        if (auto* s = dynamic_cast<FactorGraphScene*>(scene())) s->nodeItemAboutToMove(this);
    if (change == ItemPositionHasChanged)
        if (auto* s = dynamic_cast<FactorGraphScene*>(scene())) s->nodeItemMoved(this);
    return QGraphicsItem::itemChange(change, value);
}

void NodeItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    QGraphicsItem::mouseReleaseEvent(event);
    // A finished drag becomes one undoable move of every moved node.
    if (auto* s = dynamic_cast<FactorGraphScene*>(scene())) s->commitMoves();
}

REGISTER_CANVAS_ITEM(VariableNode, VariableNodeItem)
REGISTER_CANVAS_ITEM(FactorNode, FactorNodeItem)

VariableNodeItem::VariableNodeItem(qint64 nodeId)
    : NodeItem(nodeId, Style{Shape::RoundedRectangle, QColor(0xff, 0xff, 0xff), QSizeF(96, 44), 3}) {}

void VariableNodeItem::syncDetails(Node* node) {
    auto* v = dynamic_cast<VariableNode*>(node);
    if (!v) return NodeItem::syncDetails(node);
    const bool evidence = !v->evidence().empty();
    setHighlighted(evidence);
    const int clamped = v->clampedState();
    QString detail = QStringLiteral("%1 states").arg(v->states());
    if (clamped >= 0)
        detail += QStringLiteral(" = %1").arg(clamped);
    else if (evidence)
        detail += QStringLiteral(" (soft)");
    setDetail(detail);
}

FactorNodeItem::FactorNodeItem(qint64 nodeId)
    : NodeItem(nodeId, Style{Shape::Rectangle, QColor(0xdf, 0xe8, 0xf2), QSizeF(64, 40), 2}) {}

void FactorNodeItem::syncDetails(Node* node) {
    auto* f = dynamic_cast<FactorNode*>(node);
    if (!f) return NodeItem::syncDetails(node);
    setDetail(QStringLiteral("%1-D%2").arg(f->dimensionality()).arg(f->cpdMode() ? QStringLiteral(" CPD") : QString()));
}

namespace {
// New variables start with two states, whatever the class default.
CanvasRegistry::PaletteEntry variableEntry() {
    CanvasRegistry::PaletteEntry e;
    e.label = QStringLiteral("Add variable nodes");
    e.tooltip = QStringLiteral("Click on the canvas to add a variable with two states");
    e.iconName = QStringLiteral("add-variable");
    e.shortcut = QStringLiteral("V");
    e.namePrefix = QStringLiteral("x");
    e.order = 10;
    e.initialize = [](Node* node, const CanvasRegistry::Creation&) {
        if (auto* v = dynamic_cast<VariableNode*>(node)) v->setStates(2);
    };
    return e;
}

// A new factor is connected to the variables selected when it was added.
CanvasRegistry::PaletteEntry factorEntry() {
    CanvasRegistry::PaletteEntry e;
    e.label = QStringLiteral("Add factor nodes");
    e.tooltip = QStringLiteral("Click on the canvas to add a factor, connected to the selected variables");
    e.iconName = QStringLiteral("add-factor");
    e.shortcut = QStringLiteral("F");
    e.namePrefix = QStringLiteral("f");
    e.order = 20;
    e.initialize = [](Node* node, const CanvasRegistry::Creation& creation) {
        auto* f = dynamic_cast<FactorNode*>(node);
        if (!f || !creation.context) return;
        for (qint64 id : creation.selectedNodeIds) {
            auto* v = dynamic_cast<VariableNode*>(creation.context->findById(id));
            if (v && v->graph() == f->graph() && f->axisOf(v) < 0) f->connect(v);
        }
    };
    return e;
}
}  // namespace

REGISTER_PALETTE_ENTRY(VariableNode, variableEntry)
REGISTER_PALETTE_ENTRY(FactorNode, factorEntry)
