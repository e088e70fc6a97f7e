#include "gui/canvas/NodeItem.h"

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/canvas/FactorGraphScene.h"

#include <QFontMetricsF>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>

namespace {
constexpr double factorWidth = 64, factorHeight = 40;
constexpr double variableWidth = 96, variableHeight = 44;
constexpr double beliefHeight = 22;
}  // namespace

NodeItem::NodeItem(qint64 nodeId, bool isFactor) : nodeId_(nodeId), isFactor_(isFactor) {
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setZValue(isFactor ? 2 : 3);
}

void NodeItem::syncFrom(Node* node) {
    prepareGeometryChange();
    name_ = node->name();
    if (auto* v = dynamic_cast<VariableNode*>(node)) {
        hasEvidence_ = !v->evidence().empty();
        const int clamped = v->clampedState();
        detail_ = QStringLiteral("%1 states").arg(v->states());
        if (clamped >= 0)
            detail_ += QStringLiteral(" = %1").arg(clamped);
        else if (hasEvidence_)
            detail_ += QStringLiteral(" (soft)");
    } else if (auto* f = dynamic_cast<FactorNode*>(node)) {
        detail_ = QStringLiteral("%1-D%2").arg(f->dimensionality()).arg(f->cpdMode() ? QStringLiteral(" CPD") : QString());
    }
    QFont font;
    font.setPointSizeF(8.5);
    font.setBold(true);
    width_ = std::min(220.0, QFontMetricsF(font).horizontalAdvance(name_) + 16);
    if (pos() != node->position()) setPos(node->position());
    update();
}

void NodeItem::setBelief(std::vector<double> belief) {
    if (belief == belief_) return;
    prepareGeometryChange();
    belief_ = std::move(belief);
    update();
}

QRectF NodeItem::body() const {
    const double w = std::max(isFactor_ ? factorWidth : variableWidth, width_);
    const double h = isFactor_ ? factorHeight : variableHeight;
    return QRectF(-w / 2, -h / 2, w, h);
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
    QColor fill = isFactor_ ? QColor(0xdf, 0xe8, 0xf2) : QColor(0xff, 0xff, 0xff);
    if (!isFactor_ && hasEvidence_) {
        fill = QColor(0xf6, 0xc2, 0x7a);
        pen.setWidthF(pen.widthF() + 1.5);
        pen.setColor(isSelected() ? pen.color() : QColor(0xa0, 0x5a, 0x10));
    }
    painter->setPen(pen);
    painter->setBrush(fill);
    if (isFactor_)
        painter->drawRect(r);
    else
        painter->drawRoundedRect(r, 14, 14);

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
    if (change == ItemPositionHasChanged)
        if (auto* s = dynamic_cast<FactorGraphScene*>(scene())) s->nodeItemMoved(this);
    return QGraphicsItem::itemChange(change, value);
}

void NodeItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    QGraphicsItem::mouseReleaseEvent(event);
    // A finished drag becomes one undoable move of every moved node.
    if (auto* s = dynamic_cast<FactorGraphScene*>(scene())) s->commitMoves();
}
