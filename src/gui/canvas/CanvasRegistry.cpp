#include "gui/canvas/CanvasRegistry.h"

#include "framework/FWSerializableFactory.h"
#include "gui/canvas/NodeItem.h"

#include <QPainter>
#include <QPixmap>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <memory>

CanvasRegistry& CanvasRegistry::instance() {
    static CanvasRegistry registry;
    return registry;
}

bool CanvasRegistry::registerItem(const QString& type, ItemFactory factory) {
    if (before_ && before_->items.count(type)) conflicts_ << QStringLiteral("canvas item of %1").arg(type);
    registered_.items[type] = std::move(factory);
    return true;
}

bool CanvasRegistry::registerPaletteEntry(PaletteEntry entry) {
    const QString type = entry.type;
    if (before_ && before_->palette.count(type)) conflicts_ << QStringLiteral("palette entry of %1").arg(type);
    registered_.palette[type] = std::move(entry);
    return true;
}

void CanvasRegistry::beginTransaction() {
    before_ = registered_;
    conflicts_.clear();
}

void CanvasRegistry::commitTransaction() {
    before_.reset();
    conflicts_.clear();
}

void CanvasRegistry::rollbackTransaction() {
    if (before_) registered_ = std::move(*before_);
    commitTransaction();
}

NodeItem* CanvasRegistry::createItem(const QString& type, qint64 nodeId) const {
    QStringList chain = FWSerializableFactory::instance().hierarchyOf(type);
    if (chain.isEmpty()) chain << type;
    for (auto t = chain.crbegin(); t != chain.crend(); ++t) {
        auto it = registered_.items.find(*t);
        if (it != registered_.items.end())
            if (NodeItem* item = it->second(nodeId)) return item;
    }
    return new NodeItem(nodeId);
}

std::vector<CanvasRegistry::PaletteEntry> CanvasRegistry::palette() const {
    std::vector<PaletteEntry> entries;
    for (const QString& type : FWSerializableFactory::instance().subclassesOf(QStringLiteral("Node"), true)) {
        auto it = registered_.palette.find(type);
        if (it != registered_.palette.end()) entries.push_back(it->second);
    }
    std::stable_sort(entries.begin(), entries.end(), [](const PaletteEntry& a, const PaletteEntry& b) {
        return a.order != b.order ? a.order < b.order : a.label < b.label;
    });
    return entries;
}

const CanvasRegistry::PaletteEntry* CanvasRegistry::paletteEntryFor(const QString& type) const {
    const QStringList chain = FWSerializableFactory::instance().hierarchyOf(type);
    for (auto t = chain.crbegin(); t != chain.crend(); ++t) {
        auto it = registered_.palette.find(*t);
        if (it != registered_.palette.end()) return &it->second;
    }
    auto it = registered_.palette.find(type);
    return it != registered_.palette.end() ? &it->second : nullptr;
}

QIcon CanvasRegistry::iconFor(const PaletteEntry& entry) const {
    if (!entry.iconName.isEmpty()) return QIcon(QStringLiteral(":/icons/%1.svg").arg(entry.iconName));
    std::unique_ptr<NodeItem> item(createItem(entry.type, 0));
    QPixmap pixmap(32, 32);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    const QRectF r = item->boundingRect();
    const double scale = 30.0 / std::max(r.width(), r.height());
    painter.translate(16, 16);
    painter.scale(scale, scale);
    QStyleOptionGraphicsItem option;
    item->paint(&painter, &option, nullptr);
    painter.end();
    return QIcon(pixmap);
}
