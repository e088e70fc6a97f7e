#include "gui/canvas/MessageDisplayItem.h"

#include <QPainter>

#include <algorithm>

namespace {
constexpr double width = 120, height = 70, titleHeight = 14;
}

MessageDisplayItem::MessageDisplayItem(qint64 factorId, qint64 variableId, Direction direction, const QString& title)
    : factorId_(factorId), variableId_(variableId), direction_(direction), title_(title) {
    setFlags(ItemIsMovable | ItemIsSelectable);
    setZValue(5);
}

void MessageDisplayItem::setValues(std::vector<double> values) {
    if (values == values_) return;
    values_ = std::move(values);
    ++updates_;
    update();
}

void MessageDisplayItem::setTitle(const QString& title) {
    title_ = title;
    update();
}

QRectF MessageDisplayItem::boundingRect() const { return QRectF(0, 0, width, height).adjusted(-2, -2, 2, 2); }

void MessageDisplayItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) {
    (void)option;
    (void)widget;
    const QRectF frame(0, 0, width, height);
    painter->setPen(QPen(isSelected() ? QColor(0x1f, 0x6f, 0xd0) : QColor(0x88, 0x88, 0x88), isSelected() ? 2 : 1));
    painter->setBrush(QColor(0xff, 0xff, 0xf4));
    painter->drawRect(frame);
    QFont font = painter->font();
    font.setPointSizeF(7);
    painter->setFont(font);
    painter->setPen(Qt::black);
    painter->drawText(QRectF(3, 1, width - 6, titleHeight), Qt::AlignLeft | Qt::AlignVCenter,
                      painter->fontMetrics().elidedText(title_, Qt::ElideMiddle, static_cast<int>(width - 6)));
    const QRectF area(4, titleHeight + 2, width - 8, height - titleHeight - 6);
    if (values_.empty()) {
        painter->setPen(QColor(0x88, 0x88, 0x88));
        painter->drawText(area, Qt::AlignCenter, QStringLiteral("run inference (F5)"));
        return;
    }
    // Bars scaled to the largest entry, so the shape is visible even for
    // flat messages; the peak value is printed.
    const double peak = *std::max_element(values_.begin(), values_.end());
    const double bar = area.width() / static_cast<double>(values_.size());
    painter->setPen(Qt::NoPen);
    painter->setBrush(direction_ == Direction::FactorToVariable ? QColor(0x2e, 0x6f, 0xb5) : QColor(0xc0, 0x6a, 0x1e));
    for (std::size_t i = 0; i < values_.size(); ++i) {
        const double h = peak > 0 ? area.height() * values_[i] / peak : 0.0;
        painter->drawRect(QRectF(area.left() + bar * static_cast<double>(i) + 0.5, area.bottom() - h,
                                 std::max(0.8, bar - 1), h));
    }
    painter->setPen(QColor(0x44, 0x44, 0x44));
    painter->drawText(area, Qt::AlignRight | Qt::AlignTop, QString::number(peak, 'g', 3));
}
