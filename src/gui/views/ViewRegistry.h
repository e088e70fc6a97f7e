#pragma once

#include <QString>
#include <QStringList>

#include <functional>
#include <map>
#include <optional>
#include <type_traits>
#include <vector>

class BasicSerializableVisualizer;
class ConfigurationItem;
class EditorContext;
class FWSerializable;
class QMenu;
class QWidget;
class SerializableDialog;

// The GUI side of §2.4.3 (Table 2.2): how each model type looks in the
// editor. Model classes stay headless; each view class registers itself here
// by model type name with the REGISTER_* macros below, and a lookup walks up
// the class hierarchy (FWSerializableFactory::hierarchyOf) so that a
// subclass without views of its own gets its parent's.
class ViewRegistry {
public:
    using VisualizerFactory = std::function<BasicSerializableVisualizer*(FWSerializable*, EditorContext*, QWidget*)>;
    using DialogFactory = std::function<SerializableDialog*(FWSerializable*, EditorContext*, QWidget*)>;
    using ItemFactory = std::function<ConfigurationItem*(FWSerializable*, EditorContext*)>;
    // Adds the object's own entries to its right-click menu.
    using MenuExtension = std::function<void(FWSerializable*, EditorContext*, QMenu*)>;
    // Whether a view suits one object of its type (a panel that needs a
    // particular kind of content); an empty one suits every object.
    using Suits = std::function<bool(const FWSerializable*)>;

    struct VisualizerKind {
        QString kind;   // stable key, saved in the layout
        QString label;  // for menus
        QString type;   // the model type it was registered for
        VisualizerFactory create;
        Suits suits;    // empty: every object of the type
    };

    static ViewRegistry& instance();

    bool registerVisualizer(const QString& type, const QString& kind, const QString& label, VisualizerFactory f,
                            Suits suits = Suits());
    bool registerDialog(const QString& type, DialogFactory f);
    bool registerConfigurationItem(const QString& type, ItemFactory f);
    bool registerMenuExtension(const QString& type, MenuExtension f);

    // Every visualizer that fits the type, most specific first.
    std::vector<VisualizerKind> visualizersFor(const QString& type) const;
    // Those of the object's type that suit this object (what menus offer).
    std::vector<VisualizerKind> visualizersFor(const FWSerializable* object) const;
    // The first (most specific) visualizer that suits the object when kind
    // is empty.
    BasicSerializableVisualizer* createVisualizer(FWSerializable* object, const QString& kind, EditorContext* context,
                                                  QWidget* parent) const;
    SerializableDialog* createDialog(FWSerializable* object, EditorContext* context, QWidget* parent) const;
    ConfigurationItem* createConfigurationItem(FWSerializable* object, EditorContext* context) const;
    void extendMenu(FWSerializable* object, EditorContext* context, QMenu* menu) const;

    // A plugin's views are one transaction, like its classes in
    // FWSerializableFactory: a view registered for a type (visualizers: type
    // and kind) that had one at begin is a conflict, and rollback restores
    // the registry as it was at begin.
    void beginTransaction();
    QStringList transactionConflicts() const { return conflicts_; }
    void commitTransaction();
    void rollbackTransaction();

private:
    // Most specific first: [type, parent, ..., FWSerializable].
    static QStringList lineage(const QString& type);

    struct Views {
        std::map<QString, std::vector<VisualizerKind>> visualizers;
        std::map<QString, DialogFactory> dialogs;
        std::map<QString, ItemFactory> items;
        std::map<QString, MenuExtension> menus;
    };
    template <class Map>
    void noteConflict(const Map Views::*map, const QString& type, const QString& what);

    Views views_;
    std::optional<Views> before_;
    QStringList conflicts_;
};

namespace ViewRegistryDetail {
// Views take (Model*, EditorContext*, QWidget*) or, like Listing 2.3,
// just (Model*, QWidget*).
template <class View, class Model>
View* make(FWSerializable* object, EditorContext* context, QWidget* parent) {
    Model* model = dynamic_cast<Model*>(object);
    if constexpr (std::is_constructible_v<View, Model*, EditorContext*, QWidget*>)
        return new View(model, context, parent);
    else {
        (void)context;
        return new View(model, parent);
    }
}
}  // namespace ViewRegistryDetail

#define FGC_VIEW_NAME2(a, b) a##b
#define FGC_VIEW_NAME(a, b) FGC_VIEW_NAME2(a, b)

// Registers VisualizerClass as the `kind` visualizer of ModelClass.
#define REGISTER_VISUALIZER(ModelClass, VisualizerClass, kind, label)                                          \
    namespace {                                                                                                \
    const bool FGC_VIEW_NAME(fgcVisualizer_, VisualizerClass) = ViewRegistry::instance().registerVisualizer(    \
        QStringLiteral(#ModelClass), QStringLiteral(kind), QStringLiteral(label),                              \
        &ViewRegistryDetail::make<VisualizerClass, ModelClass>);                                               \
    }

// Registers VisualizerClass as the `kind` visualizer of those ModelClass
// objects for which `suits` (a bool(const FWSerializable*)) holds.
#define REGISTER_VISUALIZER_IF(ModelClass, VisualizerClass, kind, label, suits)                               \
    namespace {                                                                                                \
    const bool FGC_VIEW_NAME(fgcVisualizer_, VisualizerClass) = ViewRegistry::instance().registerVisualizer(    \
        QStringLiteral(#ModelClass), QStringLiteral(kind), QStringLiteral(label),                              \
        &ViewRegistryDetail::make<VisualizerClass, ModelClass>, suits);                                        \
    }

// Registers DialogClass as the dialog of ModelClass (double-click).
#define REGISTER_DIALOG(ModelClass, DialogClass)                                                               \
    namespace {                                                                                                \
    const bool FGC_VIEW_NAME(fgcDialog_, DialogClass) = ViewRegistry::instance().registerDialog(                \
        QStringLiteral(#ModelClass), [](FWSerializable* o, EditorContext* c, QWidget* p) -> SerializableDialog* { \
            return ViewRegistryDetail::make<DialogClass, ModelClass>(o, c, p);                                 \
        });                                                                                                    \
    }
