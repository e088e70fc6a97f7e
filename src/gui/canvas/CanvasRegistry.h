#pragma once

#include <QIcon>
#include <QString>
#include <QStringList>

#include <functional>
#include <map>
#include <optional>
#include <vector>

class EditorContext;
class Node;
class NodeItem;

// The canvas side of the view registry: for each node type (a subclass of
// Node known to FWSerializableFactory), how the factor-graph canvas draws it
// and how the user adds it. The scene and the main window know no node type
// by name; they ask this registry.
//
// * A canvas item factory makes the NodeItem (or subclass) that draws a
//   node. Lookup walks up the class hierarchy, so a subclass of
//   VariableNode without an item of its own looks like a variable.
// * A palette entry puts the type into the "add" modes of the canvas
//   (toolbar, Canvas menu, right-click menu, double-click dialog). Only types
//   with an entry of their own appear, and only instantiable ones.
class CanvasRegistry {
public:
    using ItemFactory = std::function<NodeItem*(qint64 nodeId)>;

    // What the gesture that adds a node knew: the nodes selected on the
    // canvas at that moment (by id; the command may run again after undo).
    struct Creation {
        EditorContext* context = nullptr;
        std::vector<qint64> selectedNodeIds;
    };
    // Completes a freshly created node (states, connections, ...). Runs inside
    // the undoable create command, on every redo, before the graph reports
    // the change.
    using Initializer = std::function<void(Node* node, const Creation& creation)>;

    struct PaletteEntry {
        QString type;        // the node's model type name
        QString label;       // menu and toolbar text, e.g. "Add variable nodes"
        QString tooltip;
        QString iconName;    // an icon of the resources (:/icons/NAME.svg); empty: drawn from the item
        QString shortcut;    // a single key, e.g. "V"; may be empty
        QString namePrefix;  // new nodes are called PREFIX1, PREFIX2, ...
        int order = 100;     // position in the palette, smaller first
        Initializer initialize;  // may be empty
    };

    static CanvasRegistry& instance();

    bool registerItem(const QString& type, ItemFactory factory);
    bool registerPaletteEntry(PaletteEntry entry);

    // The item for a node of this type (most specific registration; a plain
    // NodeItem when none fits).
    NodeItem* createItem(const QString& type, qint64 nodeId) const;
    // Instantiable Node subclasses with a palette entry, in palette order.
    std::vector<PaletteEntry> palette() const;
    // The entry registered for exactly this type, or for its nearest
    // ancestor (nullptr: none).
    const PaletteEntry* paletteEntryFor(const QString& type) const;
    // The entry's icon: the named resource, else the type's canvas item
    // drawn small. Needs a running QGuiApplication.
    QIcon iconFor(const PaletteEntry& entry) const;

    // A plugin's canvas items and palette entries are one transaction (see
    // ViewRegistry): a type that had an item or entry at begin is a
    // conflict; rollback restores the state at begin.
    void beginTransaction();
    QStringList transactionConflicts() const { return conflicts_; }
    void commitTransaction();
    void rollbackTransaction();

private:
    struct Registrations {
        std::map<QString, ItemFactory> items;
        std::map<QString, PaletteEntry> palette;
    };
    Registrations registered_;
    std::optional<Registrations> before_;
    QStringList conflicts_;
};

#define FGC_CANVAS_NAME2(a, b) a##b
#define FGC_CANVAS_NAME(a, b) FGC_CANVAS_NAME2(a, b)

// Registers ItemClass (a NodeItem subclass constructed from a node id) as the
// canvas look of ModelClass.
#define REGISTER_CANVAS_ITEM(ModelClass, ItemClass)                                                             \
    namespace {                                                                                                 \
    const bool FGC_CANVAS_NAME(fgcCanvasItem_, ItemClass) = CanvasRegistry::instance().registerItem(            \
        QStringLiteral(#ModelClass), [](qint64 nodeId) -> NodeItem* { return new ItemClass(nodeId); });         \
    }

// Registers the palette entry returned by a function `CanvasRegistry::PaletteEntry f()`
// for ModelClass (the entry's type is set to ModelClass).
#define REGISTER_PALETTE_ENTRY(ModelClass, entryFunction)                                                       \
    namespace {                                                                                                 \
    const bool FGC_CANVAS_NAME(fgcPalette_, ModelClass) = [] {                                                  \
        CanvasRegistry::PaletteEntry entry = entryFunction();                                                   \
        entry.type = QStringLiteral(#ModelClass);                                                               \
        return CanvasRegistry::instance().registerPaletteEntry(std::move(entry));                               \
    }();                                                                                                        \
    }
