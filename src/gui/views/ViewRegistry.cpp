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

bool ViewRegistry::registerVisualizer(const QString& type, const QString& kind, const QString& label,
                                      VisualizerFactory f, Suits suits) {
    visualizers_[type].push_back({kind, label, type, std::move(f), std::move(suits)});
    return true;
}

bool ViewRegistry::registerDialog(const QString& type, DialogFactory f) {
    dialogs_[type] = std::move(f);
    return true;
}

bool ViewRegistry::registerConfigurationItem(const QString& type, ItemFactory f) {
    items_[type] = std::move(f);
    return true;
}

bool ViewRegistry::registerMenuExtension(const QString& type, MenuExtension f) {
    menus_[type] = std::move(f);
    return true;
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
        auto it = visualizers_.find(t);
        if (it != visualizers_.end()) found.insert(found.end(), it->second.begin(), it->second.end());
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
        auto it = dialogs_.find(t);
        if (it == dialogs_.end()) continue;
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
        auto it = items_.find(t);
        if (it != items_.end()) return it->second(object, context);
    }
    return new ConfigurationItem(object, context);
}

void ViewRegistry::extendMenu(FWSerializable* object, EditorContext* context, QMenu* menu) const {
    // Every class of the hierarchy may add entries, the most specific first.
    for (const QString& t : lineage(object->getType())) {
        auto it = menus_.find(t);
        if (it != menus_.end()) it->second(object, context, menu);
    }
}
