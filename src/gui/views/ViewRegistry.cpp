#include "gui/views/ViewRegistry.h"

#include "framework/FWSerializable.h"
#include "framework/FWSerializableFactory.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/configuration/ConfigurationItem.h"
#include "gui/dialogs/SerializableDialog.h"

#include <QMenu>

ViewRegistry& ViewRegistry::instance() {
    static ViewRegistry registry;
    return registry;
}

template <class Map>
void ViewRegistry::noteConflict(const Map Views::*map, const QString& type, const QString& what) {
    if (before_ && ((*before_).*map).count(type)) conflicts_ << QStringLiteral("%1 of %2").arg(what, type);
}

bool ViewRegistry::registerVisualizer(const QString& type, const QString& kind, const QString& label,
                                      VisualizerFactory f, Suits suits) {
    if (before_) {
        auto old = before_->visualizers.find(type);
        if (old != before_->visualizers.end())
            for (const VisualizerKind& v : old->second)
                if (v.kind == kind) conflicts_ << QStringLiteral("visualizer '%1' of %2").arg(kind, type);
    }
    views_.visualizers[type].push_back({kind, label, type, std::move(f), std::move(suits)});
    return true;
}

bool ViewRegistry::registerDialog(const QString& type, DialogFactory f) {
    noteConflict(&Views::dialogs, type, QStringLiteral("dialog"));
    views_.dialogs[type] = std::move(f);
    return true;
}

bool ViewRegistry::registerConfigurationItem(const QString& type, ItemFactory f) {
    noteConflict(&Views::items, type, QStringLiteral("configuration item"));
    views_.items[type] = std::move(f);
    return true;
}

bool ViewRegistry::registerMenuExtension(const QString& type, MenuExtension f) {
    noteConflict(&Views::menus, type, QStringLiteral("menu extension"));
    views_.menus[type] = std::move(f);
    return true;
}

void ViewRegistry::beginTransaction() {
    before_ = views_;
    conflicts_.clear();
}

void ViewRegistry::commitTransaction() {
    before_.reset();
    conflicts_.clear();
}

void ViewRegistry::rollbackTransaction() {
    if (before_) views_ = std::move(*before_);
    commitTransaction();
}

QStringList ViewRegistry::lineage(const QString& type) {
    QStringList chain = FWSerializableFactory::instance().hierarchyOf(type);
    std::reverse(chain.begin(), chain.end());
    if (!chain.contains(QStringLiteral("FWSerializable"))) chain << QStringLiteral("FWSerializable");
    return chain;
}

std::vector<ViewRegistry::VisualizerKind> ViewRegistry::visualizersFor(const QString& type) const {
    std::vector<VisualizerKind> found;
    for (const QString& t : lineage(type)) {
        auto it = views_.visualizers.find(t);
        if (it != views_.visualizers.end()) found.insert(found.end(), it->second.begin(), it->second.end());
    }
    return found;
}

std::vector<ViewRegistry::VisualizerKind> ViewRegistry::visualizersFor(const FWSerializable* object) const {
    std::vector<VisualizerKind> suiting;
    if (!object) return suiting;
    for (VisualizerKind& v : visualizersFor(object->getType()))
        if (!v.suits || v.suits(object)) suiting.push_back(std::move(v));
    return suiting;
}

BasicSerializableVisualizer* ViewRegistry::createVisualizer(FWSerializable* object, const QString& kind,
                                                            EditorContext* context, QWidget* parent) const {
    if (!object) return nullptr;
    for (const VisualizerKind& v : visualizersFor(object))
        if (kind.isEmpty() || v.kind == kind) {
            BasicSerializableVisualizer* visualizer = v.create(object, context, parent);
            if (visualizer) {
                visualizer->setKind(v.kind);
                visualizer->setContext(context);
            }
            return visualizer;
        }
    return nullptr;
}

SerializableDialog* ViewRegistry::createDialog(FWSerializable* object, EditorContext* context,
                                               QWidget* parent) const {
    if (!object) return nullptr;
    for (const QString& t : lineage(object->getType())) {
        auto it = views_.dialogs.find(t);
        if (it == views_.dialogs.end()) continue;
        SerializableDialog* dialog = it->second(object, context, parent);
        // Views written like Listing 2.4 take no context: give it here, so
        // that their edits become undo commands.
        if (dialog) dialog->setContext(context);
        return dialog;
    }
    return nullptr;
}

ConfigurationItem* ViewRegistry::createConfigurationItem(FWSerializable* object, EditorContext* context) const {
    for (const QString& t : lineage(object->getType())) {
        auto it = views_.items.find(t);
        if (it != views_.items.end()) return it->second(object, context);
    }
    return new ConfigurationItem(object, context);
}

void ViewRegistry::extendMenu(FWSerializable* object, EditorContext* context, QMenu* menu) const {
    // Every class of the hierarchy may add entries, the most specific first.
    for (const QString& t : lineage(object->getType())) {
        auto it = views_.menus.find(t);
        if (it != views_.menus.end()) it->second(object, context, menu);
    }
}
