#include "gui/configuration/ConfigurationItem.h"

#include "framework/FWSerializable.h"

#include <QPainter>

namespace {
constexpr double width = 150, height = 48;
}

ConfigurationItem::ConfigurationItem(FWSerializable* object, EditorContext* context)
    : objectId_(object->id()), context_(context) {
    setFlags(ItemIsMovable | ItemIsSelectable);
    syncFrom(object);
}

void ConfigurationItem::syncFrom(FWSerializable* object) {
    name_ = object->name();
    type_ = object->getType();
    children_ = static_cast<int>(object->children().size());
    update();
}

QRectF ConfigurationItem::boundingRect() const { return QRectF(-width / 2 - 2, -height / 2 - 2, width + 4, height + 4); }

void ConfigurationItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) {
    (void)option;
    (void)widget;
    painter->setRenderHint(QPainter::Antialiasing);
    const QRectF r(-width / 2, -height / 2, width, height);
    painter->setPen(QPen(isSelected() ? QColor(0x1f, 0x6f, 0xd0) : QColor(0x29, 0x48, 0x6b), isSelected() ? 2.5 : 1.3));
    QLinearGradient shade(r.topLeft(), r.bottomLeft());
    shade.setColorAt(0, QColor(0xf4, 0xf7, 0xfb));
    shade.setColorAt(1, QColor(0xdc, 0xe5, 0xf0));
    painter->setBrush(shade);
    painter->drawRoundedRect(r, 6, 6);
    QFont font = painter->font();
    font.setBold(true);
    font.setPointSizeF(9);
    painter->setFont(font);
    painter->setPen(Qt::black);
    painter->drawText(r.adjusted(6, 4, -6, -height / 2), Qt::AlignCenter,
                      painter->fontMetrics().elidedText(name_, Qt::ElideRight, static_cast<int>(width - 12)));
    font.setBold(false);
    font.setPointSizeF(7.5);
    painter->setFont(font);
    painter->setPen(QColor(0x44, 0x44, 0x44));
    const QString detail = children_ ? QStringLiteral("%1 \u00b7 %2 children").arg(type_).arg(children_) : type_;
    painter->drawText(r.adjusted(6, height / 2, -6, -4), Qt::AlignCenter, detail);
}
