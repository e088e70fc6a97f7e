#pragma once

#include <map>
#include <utility>
#include <vector>

#include "gui/app/ChangeCoalescer.h"
#include "gui/jobs/InferenceResults.h"

#include <QGraphicsScene>
#include <QHash>
#include <QMap>
#include <QPair>
#include <QPointF>
#include <QSet>

class ConnectionItem;
class EditorContext;
class FactorGraph;
class FactorNode;
class FWSerializable;
class MessageDisplayItem;
class Node;
class NodeItem;
class QGraphicsLineItem;
class QMenu;

// The factor-graph editing area (§2.3.1 "Factor graph editing"). The scene
// mirrors the canvas graph of the EditorContext: one NodeItem per node (of
// the class CanvasRegistry has for the node's type) and one ConnectionItem
// per connection. Every gesture becomes an undo command.
//
// The scene follows the graph through a ChangeCoalescer (at most ~30
// deliveries a second, flushed at once after each undo-stack change) and
// updates from the typed changes of each delivery: a node added or removed
// creates or deletes its item (and its connection items) only, a
// connection made or broken touches that factor's connection items only, a
// table or parameter edit re-reads that node's item only. sync(), the full
// rescan, runs when the delivery cannot be followed: too many changes, an
// untyped change of the graph itself, another graph, a new setup.
class FactorGraphScene : public QGraphicsScene {
    Q_OBJECT
public:
    // AddNode adds nodes of addNodeType(), one of CanvasRegistry::palette().
    enum class Mode { Select, AddNode, Connect };
    using Direction = InferenceResults::Direction;

    explicit FactorGraphScene(EditorContext* context, QObject* parent = nullptr);
    ~FactorGraphScene() override;

    FactorGraph* graph() const;
    Mode mode() const { return mode_; }
    void setMode(Mode mode);
    // Switches to "add node of this type" (a type name of the palette).
    void setAddMode(const QString& nodeType);
    QString addNodeType() const { return mode_ == Mode::AddNode ? addType_ : QString(); }
    bool showBeliefs() const { return showBeliefs_; }
    void setShowBeliefs(bool show);

    // The full rescan: every node and connection of the graph.
    void sync();
    // Counters for tests: full rescans so far, items created so far.
    int fullSyncs() const { return fullSyncs_; }
    int itemsCreated() const { return itemsCreated_; }
    NodeItem* itemFor(qint64 nodeId) const { return nodes_.value(nodeId); }
    ConnectionItem* connectionItem(qint64 factorId, qint64 variableId) const;
    QList<MessageDisplayItem*> messageDisplays() const;

    // One message display: of which graph, which message, where.
    struct MessageDisplaySpec {
        qint64 graphId = 0;
        qint64 factorId = 0;
        qint64 variableId = 0;
        Direction direction = Direction::FactorToVariable;
        QPointF position;
    };

    /// @name Operations behind the gestures (also used by tests and menus)
    /// @{
    // Any instantiable Node type, as one undo command; the type's palette
    // entry (CanvasRegistry) gives the name prefix and completes the node,
    // seeing the nodes selected now. An empty name picks a free one (x1, f2, ...).
    qint64 createNode(const QString& type, const QPointF& at, const QString& name = QString());
    bool connectNodes(qint64 a, qint64 b);
    // Deletes selected nodes, connections and message displays.
    void deleteSelection();
    // Deletes nodes and (factor id, variable id) connections of the shown
    // graph as one undo step (named `text`, else "Delete"), with `displays`
    // and every display of a message that goes with them; false (and the
    // status) when refused.
    bool deleteNodes(std::vector<qint64> nodeIds, std::vector<std::pair<qint64, qint64>> connections,
                     std::vector<MessageDisplaySpec> displays, const QString& text);
    // The selected nodes, in the graph's order.
    std::vector<qint64> selectedNodeIds() const;
    // The selected factor nodes, in the graph's order.
    std::vector<qint64> selectedFactorIds() const;
    // Edit -> Paste: the nodes of a clipboard fragment (NodeClipboard) added
    // as one undo command, renamed where their names are taken, their
    // arrangement centred on `centre` (moved on while that would put a node
    // right on top of one already there), and selected. Returns their ids;
    // empty when the edit was refused (busy graph, status message). Throws
    // FWError, changing nothing, when the fragment is not one.
    std::vector<qint64> pasteFragment(const QByteArray& fragment, const QPointF& centre);
    // A display of a message of the shown graph, as one undo step (nullptr
    // when there is no such connection).
    MessageDisplayItem* addMessageDisplay(qint64 factorId, qint64 variableId, Direction direction, const QPointF& at);
    // The right-click menu for what lies at scenePos (nullptr: none).
    QMenu* contextMenuAt(const QPointF& scenePos, QWidget* parent);
    /// @}

    /// @name For MessageDisplayCommand: a display in or out of its graph,
    /// on the canvas when that graph is shown, else among those kept aside.
    /// @{
    MessageDisplayItem* insertMessageDisplay(const MessageDisplaySpec& spec);
    // The display matching spec (the one at its position, else the last of
    // that message); false when there is none.
    bool takeMessageDisplay(const MessageDisplaySpec& spec);
    // Moves the display matching spec (as takeMessageDisplay finds it) to
    // `to`; false when there is none.
    bool placeMessageDisplay(const MessageDisplaySpec& spec, const QPointF& to);
    MessageDisplaySpec specOf(const MessageDisplayItem* display) const;
    /// @}

    // Message displays as text for the setup's GUI layout, and back: those
    // of the shown graph ("factor,variable,f2v|v2f,x,y", ';'-separated) and
    // those of the graphs not shown now, kept while another graph is on the
    // canvas (the same with the graph's id in front).
    QString messageDisplayLayout() const;
    void restoreMessageDisplays(const QString& layout);

    // Called by NodeItem.
    void nodeItemAboutToMove(NodeItem* item);
    void nodeItemMoved(NodeItem* item);
    void commitMoves();

signals:
    // nodeType: the type added in Mode::AddNode, else empty.
    void modeChanged(Mode mode, const QString& nodeType);
    // The context menu's "Create trainers..." on factors (the main window
    // asks which trainers, CreateTrainersDialog).
    void trainersRequested(const std::vector<qint64>& factorIds);

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    using ConnectionKey = QPair<qint64, qint64>;  // factor id, variable id

    // Follows one coalesced delivery (see the class comment).
    void apply(const ChangeCoalescer::Batch& batch);
    // After an undo-stack change: deliver what is pending now.
    void editFinished();
    NodeItem* ensureNodeItem(Node* node);
    void removeNodeItem(qint64 nodeId);
    // Makes the connection items of a factor of the graph match its variables.
    void relinkFactor(FactorNode* factor);
    void addConnection(const ConnectionKey& key);
    void removeConnection(const ConnectionKey& key);
    void adjustConnectionsOf(qint64 nodeId);
    void rerouteNearMovedNodes();
    // The shown display matching spec (the one at its position, else the
    // newest of that message), or nullptr.
    MessageDisplayItem* matchingDisplay(const MessageDisplaySpec& spec) const;
    void refreshResultsOf(NodeItem* item);
    NodeItem* nodeAt(const QPointF& scenePos) const;
    ConnectionItem* connectionAt(const QPointF& scenePos) const;
    void refreshResults();
    void fillVariableMenu(QMenu* menu, qint64 variableId);
    QString messageTitle(qint64 factorId, qint64 variableId, Direction direction) const;
    QString uniqueName(const QString& stem) const;
    // stem1, stem2, ...: the first that is not in `taken`.
    static QString firstFreeName(const QString& stem, const QSet<QString>& taken);
    bool refuseIfBusy(const QString& what);

    EditorContext* context_;
    ChangeCoalescer* coalescer_;
    Mode mode_ = Mode::Select;
    QString addType_;
    bool showBeliefs_ = true;
    bool syncing_ = false;
    QMap<qint64, NodeItem*> nodes_;
    QMap<ConnectionKey, ConnectionItem*> connections_;
    // Per node id, the connections that touch it.
    QHash<qint64, QSet<ConnectionKey>> linksOf_;
    // Where nodes were and are after moves not yet followed by a reroute.
    std::vector<QRectF> rerouteAreas_;
    // A display item on the canvas, without an undo step.
    MessageDisplayItem* placeMessageDisplay(qint64 factorId, qint64 variableId, Direction direction, const QPointF& at);

    // The graph sync() last showed; deliveries about another one rescan.
    FactorGraph* shownGraph_ = nullptr;
    // The message displays of graphs not on the canvas, by graph id.
    std::map<qint64, std::vector<MessageDisplaySpec>> hiddenMessageDisplays_;
    // Where the displays were when the left button went down: a drag that
    // moved some becomes one undoable move.
    QHash<MessageDisplayItem*, QPointF> displaysAtPress_;
    int fullSyncs_ = 0;
    int itemsCreated_ = 0;

    // Connect mode: the rubber line from the pressed node.
    QGraphicsLineItem* connectLine_ = nullptr;
    qint64 connectFrom_ = 0;
    // Right-drag from an arrow box: which message, and whether it moved.
    ConnectionItem* messageDragFrom_ = nullptr;
    Direction messageDragDirection_ = Direction::FactorToVariable;
    QPointF rightPressAt_;
    bool rightDragged_ = false;
};
