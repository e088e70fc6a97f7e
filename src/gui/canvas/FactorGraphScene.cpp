#include "gui/canvas/FactorGraphScene.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWSerializableFactory.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/configuration/CreateObjectDialog.h"
#include "gui/dialogs/SoftEvidenceDialog.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/ConnectionItem.h"
#include "gui/canvas/MessageDisplayItem.h"
#include "gui/canvas/NodeClipboard.h"
#include "gui/canvas/NodeItem.h"
#include "gui/commands/ConnectCommand.h"
#include "gui/commands/CreateNodeCommand.h"
#include "gui/commands/DeleteNodesCommand.h"
#include "gui/commands/DisconnectCommand.h"
#include "gui/commands/EvidenceCommand.h"
#include "gui/commands/MessageDisplayCommand.h"
#include "gui/commands/MoveMessageDisplaysCommand.h"
#include "gui/commands/MoveNodesCommand.h"
#include "gui/commands/PasteNodesCommand.h"

#include <QGraphicsLineItem>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QKeyEvent>
#include <QMenu>
#include <QRegularExpression>
#include <QUndoStack>

#include <map>
#include <set>

FactorGraphScene::FactorGraphScene(EditorContext* context, QObject* parent)
    : QGraphicsScene(parent), context_(context), coalescer_(new ChangeCoalescer(this)) {
    setSceneRect(-2000, -2000, 4000, 4000);
    connect(coalescer_, &ChangeCoalescer::delivered, this, &FactorGraphScene::apply);
    connect(coalescer_, &ChangeCoalescer::watchedDestroyed, this, [this](FWSerializable* object) {
        // A deleted node is reported by its graph (ChildRemoved). The graph
        // itself: called from inside its destructor, so look at the tree
        // only once the deletion is complete.
        if (object != shownGraph_) return;
        shownGraph_ = nullptr;
        QMetaObject::invokeMethod(this, [this] { sync(); }, Qt::QueuedConnection);
    });
    connect(context_, &EditorContext::modelEdited, this, &FactorGraphScene::editFinished);
    connect(context_, &EditorContext::canvasGraphChanged, this, [this] {
        // The displays belong to their graph: kept aside while another
        // graph is shown, back when it returns.
        if (shownGraph_) {
            std::vector<MessageDisplaySpec> shown;
            for (MessageDisplayItem* m : messageDisplays()) shown.push_back(specOf(m));
            if (shown.empty()) hiddenMessageDisplays_.erase(shownGraph_->id());
            else hiddenMessageDisplays_[shownGraph_->id()] = std::move(shown);
        }
        for (MessageDisplayItem* m : messageDisplays()) delete m;
        sync();
        if (shownGraph_) {
            const auto kept = hiddenMessageDisplays_.find(shownGraph_->id());
            if (kept != hiddenMessageDisplays_.end()) {
                const std::vector<MessageDisplaySpec> specs = std::move(kept->second);
                hiddenMessageDisplays_.erase(kept);
                for (const MessageDisplaySpec& spec : specs)
                    placeMessageDisplay(spec.factorId, spec.variableId, spec.direction, spec.position);
            }
        }
    });
    connect(context_, &EditorContext::setupReplaced, this, [this] {
        coalescer_->unwatchAll();
        for (MessageDisplayItem* m : messageDisplays()) delete m;
        hiddenMessageDisplays_.clear();
        sync();
    });
    connect(context_->results(), &InferenceResults::updated, this, [this] { refreshResults(); });
    connect(this, &QGraphicsScene::selectionChanged, this, [this] {
        if (syncing_) return;
        const QList<QGraphicsItem*> chosen = selectedItems();
        for (QGraphicsItem* item : chosen)
            if (auto* n = dynamic_cast<NodeItem*>(item)) {
                context_->select(context_->findById(n->nodeId()));
                return;
            }
    });
    sync();
}

FactorGraphScene::~FactorGraphScene() {
    coalescer_->unwatchAll();
    // ~QGraphicsScene removes the items and would report a selection change
    // to handlers of this (by then destroyed) class.
    blockSignals(true);
    clear();
}

FactorGraph* FactorGraphScene::graph() const { return context_->canvasGraph(); }

void FactorGraphScene::setMode(Mode mode) {
    if (mode == mode_) return;
    if (mode == Mode::AddNode && addType_.isEmpty()) return;  // setAddMode names the type
    mode_ = mode;
    for (NodeItem* n : nodes_) n->setFlag(QGraphicsItem::ItemIsMovable, mode == Mode::Select);
    for (QGraphicsView* v : views()) v->setDragMode(mode == Mode::Select ? QGraphicsView::RubberBandDrag : QGraphicsView::NoDrag);
    emit modeChanged(mode, addNodeType());
}

void FactorGraphScene::setAddMode(const QString& nodeType) {
    if (!FWSerializableFactory::instance().isA(nodeType, QStringLiteral("Node")) ||
        FWSerializableFactory::instance().isAbstract(nodeType))
        return;
    if (mode_ == Mode::AddNode && addType_ == nodeType) return;
    addType_ = nodeType;
    if (mode_ == Mode::AddNode) {
        emit modeChanged(mode_, addType_);
        return;
    }
    setMode(Mode::AddNode);
}

void FactorGraphScene::setShowBeliefs(bool show) {
    showBeliefs_ = show;
    refreshResults();
}

ConnectionItem* FactorGraphScene::connectionItem(qint64 factorId, qint64 variableId) const {
    return connections_.value(qMakePair(factorId, variableId));
}

QList<MessageDisplayItem*> FactorGraphScene::messageDisplays() const {
    QList<MessageDisplayItem*> displays;
    for (QGraphicsItem* item : items())
        if (auto* m = dynamic_cast<MessageDisplayItem*>(item)) displays << m;
    return displays;
}

void FactorGraphScene::sync() {
    ++fullSyncs_;
    syncing_ = true;
    FactorGraph* g = graph();
    shownGraph_ = g;
    std::set<qint64> alive;
    if (g) {
        coalescer_->watch(g);
        for (FWSerializable* child : g->children()) {
            auto* node = dynamic_cast<Node*>(child);
            if (!node) continue;
            alive.insert(node->id());
            ensureNodeItem(node)->syncFrom(node);
        }
    }
    std::vector<qint64> gone;
    for (auto it = nodes_.begin(); it != nodes_.end(); ++it)
        if (!alive.count(it.key())) gone.push_back(it.key());
    for (qint64 id : gone) removeNodeItem(id);
    std::set<ConnectionKey> liveConnections;
    if (g)
        for (FactorNode* f : g->factors())
            for (VariableNode* v : f->variables()) {
                const ConnectionKey key = qMakePair(f->id(), v->id());
                liveConnections.insert(key);
                addConnection(key);
                if (ConnectionItem* c = connections_.value(key)) c->adjust();
            }
    std::vector<ConnectionKey> broken;
    for (auto it = connections_.begin(); it != connections_.end(); ++it)
        if (!liveConnections.count(it.key())) broken.push_back(it.key());
    for (const ConnectionKey& key : broken) removeConnection(key);
    for (MessageDisplayItem* m : messageDisplays()) {
        if (!liveConnections.count(qMakePair(m->factorId(), m->variableId())))
            delete m;
        else
            m->setTitle(messageTitle(m->factorId(), m->variableId(), m->direction()));
    }
    rerouteAreas_.clear();  // every connection was adjusted above
    syncing_ = false;
    refreshResults();
}

void FactorGraphScene::editFinished() {
    // What the edit changed is pending in the coalescer; an edit that
    // reported nothing (a refused gesture, say) rescans, so that items a
    // gesture moved ahead of the model go back.
    if (coalescer_->hasPending())
        coalescer_->flush();
    else
        sync();
}

void FactorGraphScene::apply(const ChangeCoalescer::Batch& batch) {
    FactorGraph* g = graph();
    if (!g || g != shownGraph_ || batch.everything || batch.untyped.contains(g)) {
        sync();
        return;
    }
    // Membership per node id: the last word of the graph wins (a node
    // added and removed within one delivery is not shown).
    std::map<qint64, bool> membership;  // true: added
    std::map<qint64, FWSerializable*> addedAs;
    // Node id -> the node when the report gave a live pointer, else null
    // (looked up by id below).
    std::map<qint64, FWSerializable*> refresh;
    std::map<qint64, FWSerializable*> relink;
    auto isOurNode = [g](FWSerializable* o) { return o && o->parent() == g && dynamic_cast<Node*>(o); };
    auto note = [](std::map<qint64, FWSerializable*>& into, qint64 id, FWSerializable* known) {
        FWSerializable*& slot = into[id];
        if (known) slot = known;
    };
    // `other` of a graph's report may be gone by now.
    auto otherOf = [](const FWChange& c) { return FWSerializable::isAlive(c.other) ? c.other : nullptr; };
    for (const FWChange& c : batch.changes) {
        if (c.object == g) {
            switch (c.kind) {
            case FWChange::Kind::ChildAdded:
                membership[c.otherId] = true;
                addedAs[c.otherId] = c.other;
                break;
            case FWChange::Kind::ChildRemoved:
                membership[c.otherId] = false;
                break;
            case FWChange::Kind::LinkChanged:
                // A link among the children, at `other` (a factor) if named.
                if (c.otherId) note(relink, c.otherId, otherOf(c));
                break;
            case FWChange::Kind::DataChanged:
            case FWChange::Kind::ParameterChanged:
                // The graph's own settings or results; or, when a child is
                // named, that child.
                if (c.otherId) note(refresh, c.otherId, otherOf(c));
                break;
            }
            continue;
        }
        if (!isOurNode(c.object)) continue;
        // A node's own report: its object is alive (the coalescer drops
        // the reports of a deleted object).
        if (c.kind == FWChange::Kind::LinkChanged) note(relink, c.objectId, c.object);
        if (c.kind == FWChange::Kind::ChildAdded || c.kind == FWChange::Kind::ChildRemoved) continue;
        note(refresh, c.objectId, c.object);
    }
    for (FWSerializable* o : batch.untyped) {
        if (!isOurNode(o)) continue;
        note(refresh, o->id(), o);
        note(relink, o->id(), o);
    }

    syncing_ = true;
    std::vector<NodeItem*> touched;
    bool displaysAffected = false;
    for (const auto& [id, added] : membership) {
        if (!added) {
            if (nodes_.contains(id)) {
                removeNodeItem(id);
                displaysAffected = true;
            }
            continue;
        }
        // The pointer of the report is only trusted while it is alive and
        // still the child with that id; else look the id up.
        FWSerializable* candidate = addedAs[id];
        if (!FWSerializable::isAlive(candidate) || candidate->id() != id) candidate = g->findById(id);
        if (!isOurNode(candidate)) continue;
        auto* node = static_cast<Node*>(candidate);
        NodeItem* item = ensureNodeItem(node);
        item->syncFrom(node);
        touched.push_back(item);
        refresh.erase(id);
        note(relink, id, node);
    }
    for (const auto& [id, known] : refresh) {
        NodeItem* item = nodes_.value(id);
        if (!item) continue;
        FWSerializable* found = known && known->id() == id ? known : g->findById(id);
        if (!isOurNode(found)) continue;
        auto* node = static_cast<Node*>(found);
        item->syncFrom(node);
        adjustConnectionsOf(id);
        touched.push_back(item);
        displaysAffected = true;  // a name in a title may have changed
    }
    const std::size_t before = static_cast<std::size_t>(connections_.size());
    for (const auto& [id, known] : relink) {
        if (!nodes_.contains(id)) continue;
        FWSerializable* found = known && known->id() == id ? known : g->findById(id);
        if (auto* f = dynamic_cast<FactorNode*>(found); f && f->parent() == g) relinkFactor(f);
    }
    displaysAffected = displaysAffected || static_cast<std::size_t>(connections_.size()) < before;
    if (displaysAffected)
        for (MessageDisplayItem* m : messageDisplays()) {
            if (!connections_.contains(qMakePair(m->factorId(), m->variableId())))
                delete m;
            else
                m->setTitle(messageTitle(m->factorId(), m->variableId(), m->direction()));
        }
    syncing_ = false;
    rerouteNearMovedNodes();
    for (NodeItem* item : touched) refreshResultsOf(item);
}

NodeItem* FactorGraphScene::ensureNodeItem(Node* node) {
    // Watched even when the item exists: a node deleted and restored
    // within one delivery is a new object under the old id.
    coalescer_->watch(node);
    NodeItem* item = nodes_.value(node->id());
    if (item) return item;
    item = CanvasRegistry::instance().createItem(node->getType(), node->id());
    item->setFlag(QGraphicsItem::ItemIsMovable, mode_ == Mode::Select);
    addItem(item);
    nodes_.insert(node->id(), item);
    ++itemsCreated_;
    return item;
}

void FactorGraphScene::removeNodeItem(qint64 nodeId) {
    const QSet<ConnectionKey> links = linksOf_.value(nodeId);
    for (const ConnectionKey& key : links) removeConnection(key);
    linksOf_.remove(nodeId);
    delete nodes_.take(nodeId);
}

void FactorGraphScene::relinkFactor(FactorNode* f) {
    const qint64 factorId = f->id();
    QSet<ConnectionKey> now;
    for (VariableNode* v : f->variables()) now.insert(qMakePair(factorId, v->id()));
    const QSet<ConnectionKey> shown = linksOf_.value(factorId);
    for (const ConnectionKey& key : shown)
        if (!now.contains(key)) removeConnection(key);
    for (const ConnectionKey& key : now) addConnection(key);
}

void FactorGraphScene::addConnection(const ConnectionKey& key) {
    if (connections_.contains(key)) return;
    NodeItem* factor = nodes_.value(key.first);
    NodeItem* variable = nodes_.value(key.second);
    if (!factor || !variable) return;
    auto* c = new ConnectionItem(factor, variable);
    addItem(c);
    connections_.insert(key, c);
    linksOf_[key.first].insert(key);
    linksOf_[key.second].insert(key);
    ++itemsCreated_;
    c->adjust();
}

void FactorGraphScene::removeConnection(const ConnectionKey& key) {
    ConnectionItem* c = connections_.take(key);
    if (!c) return;
    if (messageDragFrom_ == c) messageDragFrom_ = nullptr;
    for (qint64 end : {key.first, key.second}) {
        auto it = linksOf_.find(end);
        if (it == linksOf_.end()) continue;
        it->remove(key);
        if (it->isEmpty()) linksOf_.erase(it);
    }
    delete c;
}

void FactorGraphScene::adjustConnectionsOf(qint64 nodeId) {
    const auto it = linksOf_.constFind(nodeId);
    if (it == linksOf_.constEnd()) return;
    for (const ConnectionKey& key : *it)
        if (ConnectionItem* c = connections_.value(key)) c->adjust();
}

void FactorGraphScene::refreshResultsOf(NodeItem* item) {
    FactorGraph* g = graph();
    item->setBelief(showBeliefs_ && item->showsBelief() ? context_->results()->marginal(g ? g->id() : 0, item->nodeId())
                                                          : std::vector<double>());
    adjustConnectionsOf(item->nodeId());  // belief bars change the node's outline
}

void FactorGraphScene::refreshResults() {
    FactorGraph* g = graph();
    const qint64 graphId = g ? g->id() : 0;
    InferenceResults* results = context_->results();
    for (NodeItem* n : nodes_) {
        n->setBelief(showBeliefs_ && n->showsBelief() ? results->marginal(graphId, n->nodeId()) : std::vector<double>());
        adjustConnectionsOf(n->nodeId());  // belief bars change the node's outline
    }
    for (MessageDisplayItem* m : messageDisplays())
        m->setValues(results->message(graphId, m->factorId(), m->variableId(), m->direction()));
}

void FactorGraphScene::nodeItemAboutToMove(NodeItem* item) { rerouteAreas_.push_back(item->sceneBoundingRect()); }

void FactorGraphScene::nodeItemMoved(NodeItem* item) {
    adjustConnectionsOf(item->nodeId());
    rerouteAreas_.push_back(item->sceneBoundingRect());
    if (!syncing_) rerouteNearMovedNodes();
}

void FactorGraphScene::rerouteNearMovedNodes() {
    // Connections whose area holds a moved node's old or new place: they may
    // bend around it now, or straighten.
    QSet<ConnectionItem*> near;
    for (const QRectF& area : rerouteAreas_)
        for (QGraphicsItem* item : items(area, Qt::IntersectsItemBoundingRect))
            if (item->type() == ConnectionItem::Type) near.insert(static_cast<ConnectionItem*>(item));
    rerouteAreas_.clear();
    for (ConnectionItem* c : near) c->adjust();
}

void FactorGraphScene::commitMoves() {
    std::map<qint64, MoveNodesCommand::Move> moves;
    for (NodeItem* item : nodes_) {
        auto* node = dynamic_cast<Node*>(context_->findById(item->nodeId()));
        if (node && node->position() != item->pos()) moves[item->nodeId()] = {node->position(), item->pos()};
    }
    if (moves.empty()) return;
    if (refuseIfBusy(tr("move nodes"))) {
        sync();
        return;
    }
    context_->push(new MoveNodesCommand(context_, std::move(moves)));
}

bool FactorGraphScene::refuseIfBusy(const QString& what) {
    FactorGraph* g = graph();
    return g && context_->refuseIfBusy(g, what);
}

QString FactorGraphScene::firstFreeName(const QString& stem, const QSet<QString>& taken) {
    for (int i = 1;; ++i) {
        const QString name = stem + QString::number(i);
        if (!taken.contains(name)) return name;
    }
}

QString FactorGraphScene::uniqueName(const QString& stem) const {
    QSet<QString> taken;
    if (FactorGraph* g = graph())
        for (FWSerializable* c : g->children()) taken.insert(c->name());
    return firstFreeName(stem, taken);
}

std::vector<qint64> FactorGraphScene::selectedNodeIds() const {
    std::vector<qint64> ids;
    FactorGraph* g = graph();
    if (!g) return ids;
    for (FWSerializable* child : g->children())
        if (NodeItem* item = nodes_.value(child->id()); item && item->isSelected()) ids.push_back(child->id());
    return ids;
}

std::vector<qint64> FactorGraphScene::selectedFactorIds() const {
    std::vector<qint64> ids;
    for (qint64 id : selectedNodeIds())
        if (dynamic_cast<FactorNode*>(context_->findById(id))) ids.push_back(id);
    return ids;
}

std::vector<qint64> FactorGraphScene::pasteFragment(const QByteArray& bytes, const QPointF& centre) {
    FactorGraph* g = graph();
    if (!g) throw FWError("there is no factor graph on the canvas to paste into");
    NodeClipboard::Fragment fragment = NodeClipboard::read(bytes);
    if (refuseIfBusy(tr("paste"))) return {};

    std::vector<Node*> pasted = fragment.graph->childrenOfType<Node>();
    // Names: a taken one becomes the first free stem1, stem2, ... (trailing
    // digits are the counter: a copy of x1 is x2 when that is free).
    QSet<QString> taken;
    for (FWSerializable* c : g->children()) taken.insert(c->name());
    static const QRegularExpression counter(QStringLiteral("\\d+$"));
    for (Node* node : pasted) {
        if (taken.contains(node->name())) {
            QString stem = node->name();
            stem.remove(counter);
            if (stem.isEmpty()) stem = QStringLiteral("n");
            node->setName(firstFreeName(stem, taken));
        }
        taken.insert(node->name());
    }
    // Place: the arrangement's centre on `centre`, then a step down-right
    // while a pasted node would land on a node already there (pasting twice
    // at the same spot fans out instead of stacking).
    QRectF box;
    for (Node* node : pasted) box |= QRectF(node->position(), QSizeF(1, 1));
    QPointF shift = centre - box.center();
    auto landsOnAnother = [&] {
        for (Node* node : pasted)
            for (Node* other : g->childrenOfType<Node>())
                if (QLineF(node->position() + shift, other->position()).length() < 12) return true;
        return false;
    };
    for (int tries = 0; tries < 100 && landsOnAnother(); ++tries) shift += QPointF(40, 40);
    for (Node* node : pasted) node->setPosition(node->position() + shift);

    std::vector<SubtreeSnapshot> snapshots;
    for (Node* node : pasted) snapshots.push_back(SubtreeSnapshot::capture(node));
    std::vector<PasteNodesCommand::Link> links;
    // Links to objects outside the nodes mean something only in the setup
    // they were copied from.
    if (context_->root() && fragment.setupUid == context_->root()->setupUid())
        for (const NodeClipboard::Fragment::Link& l : fragment.outsideLinks) links.push_back({l.ownerId, l.name, l.targetId});
    auto* command = new PasteNodesCommand(context_, g->id(), std::move(snapshots), std::move(links));
    const std::vector<qint64> ids = command->nodeIds();
    if (!context_->push(command)) return {};
    clearSelection();
    for (qint64 id : ids)
        if (NodeItem* item = nodes_.value(id)) item->setSelected(true);
    return ids;
}

qint64 FactorGraphScene::createNode(const QString& type, const QPointF& at, const QString& name) {
    FactorGraph* g = graph();
    if (!g || refuseIfBusy(tr("add a node"))) return 0;
    const CanvasRegistry::PaletteEntry* entry = CanvasRegistry::instance().paletteEntryFor(type);
    const QString prefix = entry && !entry->namePrefix.isEmpty() ? entry->namePrefix : QStringLiteral("n");
    const QString chosen = name.isEmpty() ? uniqueName(prefix) : name;
    CreateNodeCommand::Initializer initialize;
    if (entry && entry->initialize) {
        CanvasRegistry::Creation creation;
        creation.context = context_;
        for (QGraphicsItem* item : selectedItems())
            if (auto* n = dynamic_cast<NodeItem*>(item)) creation.selectedNodeIds.push_back(n->nodeId());
        initialize = [init = entry->initialize, creation](Node* node) { init(node, creation); };
    }
    auto* command = new CreateNodeCommand(context_, g->id(), type, chosen, at, std::move(initialize));
    if (!context_->push(command)) return 0;
    return command->nodeId();
}

bool FactorGraphScene::connectNodes(qint64 a, qint64 b) {
    auto* first = context_->findById(a);
    auto* second = context_->findById(b);
    auto* f = dynamic_cast<FactorNode*>(first);
    auto* v = dynamic_cast<VariableNode*>(second);
    if (!f || !v) {
        f = dynamic_cast<FactorNode*>(second);
        v = dynamic_cast<VariableNode*>(first);
    }
    if (!f || !v) {
        context_->showStatus(tr("Connect a variable to a factor (or a factor to a variable)"));
        return false;
    }
    if (f->axisOf(v) >= 0) {
        context_->showStatus(tr("'%1' is already connected to '%2'").arg(v->name(), f->name()));
        return false;
    }
    if (refuseIfBusy(tr("connect"))) return false;
    return context_->push(new ConnectCommand(context_, f->id(), v->id()));
}

namespace {
bool sameMessage(const FactorGraphScene::MessageDisplaySpec& a, const FactorGraphScene::MessageDisplaySpec& b) {
    return a.factorId == b.factorId && a.variableId == b.variableId && a.direction == b.direction;
}
}  // namespace

void FactorGraphScene::deleteSelection() {
    std::vector<qint64> nodeIds;
    std::vector<DeleteNodesCommand::Connection> connections;
    std::vector<MessageDisplaySpec> displays;
    for (QGraphicsItem* item : selectedItems()) {
        if (auto* n = dynamic_cast<NodeItem*>(item)) nodeIds.push_back(n->nodeId());
        if (auto* c = dynamic_cast<ConnectionItem*>(item))
            connections.emplace_back(c->factorItem()->nodeId(), c->variableItem()->nodeId());
        if (auto* m = dynamic_cast<MessageDisplayItem*>(item)) displays.push_back(specOf(m));
    }
    deleteNodes(std::move(nodeIds), std::move(connections), std::move(displays), QString());
}

bool FactorGraphScene::deleteNodes(std::vector<qint64> nodeIds, std::vector<std::pair<qint64, qint64>> connections,
                                   std::vector<MessageDisplaySpec> displays, const QString& text) {
    FactorGraph* g = graph();
    if (!g) return false;
    const bool structural = !nodeIds.empty() || !connections.empty();
    if (structural && refuseIfBusy(tr("delete"))) return false;
    // The displays of the messages that go with the nodes and connections
    // go too, in the same undo step, so that undo brings them back.
    auto goes = [&](const MessageDisplaySpec& d) {
        for (qint64 id : nodeIds)
            if (d.factorId == id || d.variableId == id) return true;
        for (const auto& [f, v] : connections)
            if (d.factorId == f && d.variableId == v) return true;
        return false;
    };
    for (MessageDisplayItem* m : messageDisplays()) {
        const MessageDisplaySpec d = specOf(m);
        const bool listed = std::any_of(displays.begin(), displays.end(), [&](const MessageDisplaySpec& e) {
            return sameMessage(e, d) && e.position == d.position;
        });
        if (!listed && goes(d)) displays.push_back(d);
    }
    QUndoStack* stack = context_->undoStack();
    const bool together = structural && !displays.empty();
    if (together) stack->beginMacro(text.isEmpty() ? tr("Delete") : text);
    bool done = true;
    if (!displays.empty())
        done = context_->push(new MessageDisplayCommand(context_, this, MessageDisplayCommand::Action::Remove, std::move(displays)));
    if (structural && done) {
        auto* command = new DeleteNodesCommand(context_, g->id(), std::move(nodeIds), std::move(connections));
        if (!text.isEmpty()) command->setText(text);
        done = context_->push(command);
    }
    if (together) stack->endMacro();
    return done;
}

QString FactorGraphScene::messageTitle(qint64 factorId, qint64 variableId, Direction direction) const {
    FWSerializable* f = context_->findById(factorId);
    FWSerializable* v = context_->findById(variableId);
    if (!f || !v) return QString();
    return direction == Direction::FactorToVariable ? QStringLiteral("%1 \u2192 %2").arg(f->name(), v->name())
                                                    : QStringLiteral("%1 \u2192 %2").arg(v->name(), f->name());
}

MessageDisplayItem* FactorGraphScene::addMessageDisplay(qint64 factorId, qint64 variableId, Direction direction,
                                                        const QPointF& at) {
    FactorGraph* g = graph();
    if (!g || !connections_.contains(qMakePair(factorId, variableId))) return nullptr;
    MessageDisplaySpec spec;
    spec.graphId = g->id();
    spec.factorId = factorId;
    spec.variableId = variableId;
    spec.direction = direction;
    spec.position = at;
    auto* command = new MessageDisplayCommand(context_, this, MessageDisplayCommand::Action::Add, {spec});
    if (!context_->push(command)) return nullptr;
    return command->added();
}

MessageDisplayItem* FactorGraphScene::placeMessageDisplay(qint64 factorId, qint64 variableId, Direction direction,
                                                          const QPointF& at) {
    if (!connections_.contains(qMakePair(factorId, variableId))) return nullptr;
    auto* display = new MessageDisplayItem(factorId, variableId, direction, messageTitle(factorId, variableId, direction));
    display->setPos(at);
    addItem(display);
    FactorGraph* g = graph();
    display->setValues(context_->results()->message(g ? g->id() : 0, factorId, variableId, direction));
    return display;
}

FactorGraphScene::MessageDisplaySpec FactorGraphScene::specOf(const MessageDisplayItem* display) const {
    MessageDisplaySpec spec;
    spec.graphId = shownGraph_ ? shownGraph_->id() : 0;
    spec.factorId = display->factorId();
    spec.variableId = display->variableId();
    spec.direction = display->direction();
    spec.position = display->pos();
    return spec;
}



MessageDisplayItem* FactorGraphScene::insertMessageDisplay(const MessageDisplaySpec& spec) {
    if (shownGraph_ && spec.graphId == shownGraph_->id()) {
        // Undoing a delete restores the nodes first; their items must be
        // here before a display of their connection can be.
        coalescer_->flush();
        return placeMessageDisplay(spec.factorId, spec.variableId, spec.direction, spec.position);
    }
    if (FWSerializable* f = context_->findById(spec.factorId); f && f->parent() && f->parent()->id() == spec.graphId)
        hiddenMessageDisplays_[spec.graphId].push_back(spec);
    return nullptr;
}

namespace {
// Of the kept-aside displays, the one matching spec (see matchingDisplay);
// -1 when none.
int matchingSpec(const std::vector<FactorGraphScene::MessageDisplaySpec>& specs,
                 const FactorGraphScene::MessageDisplaySpec& spec) {
    int match = -1;
    for (int i = 0; i < static_cast<int>(specs.size()); ++i) {
        if (!sameMessage(specs[i], spec)) continue;
        match = i;
        if (specs[i].position == spec.position) break;
    }
    return match;
}
}  // namespace

MessageDisplayItem* FactorGraphScene::matchingDisplay(const MessageDisplaySpec& spec) const {
    // The display at the recorded position; else (the user moved it since)
    // the newest display of the same message.
    MessageDisplayItem* match = nullptr;
    for (MessageDisplayItem* m : messageDisplays()) {
        const MessageDisplaySpec s = specOf(m);
        if (!sameMessage(s, spec)) continue;
        if (s.position == spec.position) return m;
        if (!match) match = m;
    }
    return match;
}

bool FactorGraphScene::takeMessageDisplay(const MessageDisplaySpec& spec) {
    if (shownGraph_ && spec.graphId == shownGraph_->id()) {
        MessageDisplayItem* match = matchingDisplay(spec);
        delete match;
        return match != nullptr;
    }
    const auto kept = hiddenMessageDisplays_.find(spec.graphId);
    if (kept == hiddenMessageDisplays_.end()) return false;
    std::vector<MessageDisplaySpec>& specs = kept->second;
    const int match = matchingSpec(specs, spec);
    if (match < 0) return false;
    specs.erase(specs.begin() + match);
    if (specs.empty()) hiddenMessageDisplays_.erase(kept);
    return true;
}

bool FactorGraphScene::placeMessageDisplay(const MessageDisplaySpec& spec, const QPointF& to) {
    if (shownGraph_ && spec.graphId == shownGraph_->id()) {
        MessageDisplayItem* match = matchingDisplay(spec);
        if (match) match->setPos(to);
        return match != nullptr;
    }
    const auto kept = hiddenMessageDisplays_.find(spec.graphId);
    if (kept == hiddenMessageDisplays_.end()) return false;
    const int match = matchingSpec(kept->second, spec);
    if (match < 0) return false;
    kept->second[static_cast<std::size_t>(match)].position = to;
    return true;
}

namespace {
// One display in the setup's layout text: "factor,variable,f2v|v2f,x,y".
QString displayText(const FactorGraphScene::MessageDisplaySpec& spec) {
    return QStringLiteral("%1,%2,%3,%4,%5")
        .arg(spec.factorId)
        .arg(spec.variableId)
        .arg(spec.direction == InferenceResults::Direction::FactorToVariable ? QStringLiteral("f2v") : QStringLiteral("v2f"))
        .arg(spec.position.x())
        .arg(spec.position.y());
}
}  // namespace

QString FactorGraphScene::messageDisplayLayout() const {
    QStringList parts;
    for (MessageDisplayItem* m : messageDisplays()) parts << displayText(specOf(m));
    for (const auto& [graphId, specs] : hiddenMessageDisplays_)
        for (const MessageDisplaySpec& spec : specs) parts << QStringLiteral("%1,%2").arg(graphId).arg(displayText(spec));
    return parts.join(QLatin1Char(';'));
}

void FactorGraphScene::restoreMessageDisplays(const QString& layout) {
    // Six fields: a display of the graph with that id (kept aside unless it
    // is the one shown); five: of the shown graph (as older setups wrote).
    const qint64 shownId = shownGraph_ ? shownGraph_->id() : 0;
    for (const QString& part : layout.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        QStringList f = part.split(QLatin1Char(','));
        MessageDisplaySpec spec;
        if (f.size() == 6) spec.graphId = f.takeFirst().toLongLong();
        else if (f.size() == 5) spec.graphId = shownId;
        else continue;
        spec.factorId = f[0].toLongLong();
        spec.variableId = f[1].toLongLong();
        spec.direction = f[2] == QLatin1String("v2f") ? Direction::VariableToFactor : Direction::FactorToVariable;
        spec.position = QPointF(f[3].toDouble(), f[4].toDouble());
        insertMessageDisplay(spec);
    }
}

NodeItem* FactorGraphScene::nodeAt(const QPointF& scenePos) const {
    for (QGraphicsItem* item : items(scenePos))
        if (auto* n = dynamic_cast<NodeItem*>(item)) return n;
    return nullptr;
}

ConnectionItem* FactorGraphScene::connectionAt(const QPointF& scenePos) const {
    for (QGraphicsItem* item : items(scenePos))
        if (auto* c = dynamic_cast<ConnectionItem*>(item)) return c;
    return nullptr;
}

void FactorGraphScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
    const QPointF at = event->scenePos();
    if (event->button() == Qt::RightButton) {
        rightPressAt_ = at;
        rightDragged_ = false;
        messageDragFrom_ = nullptr;
        for (QGraphicsItem* item : items(at))
            if (auto* c = dynamic_cast<ConnectionItem*>(item))
                if (c->arrowBoxAt(at, &messageDragDirection_)) {
                    messageDragFrom_ = c;
                    break;
                }
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton) {
        displaysAtPress_.clear();
        if (mode_ == Mode::Select)
            for (MessageDisplayItem* m : messageDisplays()) displaysAtPress_.insert(m, m->pos());
        if (mode_ == Mode::AddNode) {
            if (!nodeAt(at)) createNode(addType_, at);
            event->accept();
            return;
        }
        if (mode_ == Mode::Connect) {
            if (NodeItem* from = nodeAt(at)) {
                connectFrom_ = from->nodeId();
                connectLine_ = addLine(QLineF(from->pos(), at), QPen(QColor(0x1f, 0x6f, 0xd0), 1.5, Qt::DashLine));
                connectLine_->setZValue(10);
            }
            event->accept();
            return;
        }
    }
    QGraphicsScene::mousePressEvent(event);
}

void FactorGraphScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
    if (connectLine_) {
        QLineF line = connectLine_->line();
        line.setP2(event->scenePos());
        connectLine_->setLine(line);
        return;
    }
    if (event->buttons() & Qt::RightButton) {
        if (QLineF(rightPressAt_, event->scenePos()).length() > 4) rightDragged_ = true;
        return;
    }
    QGraphicsScene::mouseMoveEvent(event);
}

void FactorGraphScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    const QPointF at = event->scenePos();
    if (event->button() == Qt::LeftButton && connectLine_) {
        delete connectLine_;
        connectLine_ = nullptr;
        NodeItem* to = nodeAt(at);
        const qint64 from = connectFrom_;
        connectFrom_ = 0;
        if (to && to->nodeId() != from) connectNodes(from, to->nodeId());
        return;
    }
    if (event->button() == Qt::RightButton) {
        if (messageDragFrom_ && rightDragged_) {
            addMessageDisplay(messageDragFrom_->factorItem()->nodeId(), messageDragFrom_->variableItem()->nodeId(),
                              messageDragDirection_, at);
        } else if (!rightDragged_) {
            QWidget* parent = views().isEmpty() ? nullptr : views().first();
            if (QMenu* menu = contextMenuAt(at, parent)) {
                menu->exec(event->screenPos());
                delete menu;
            }
        }
        messageDragFrom_ = nullptr;
        return;
    }
    QGraphicsScene::mouseReleaseEvent(event);
    if (event->button() == Qt::LeftButton && !displaysAtPress_.isEmpty()) {
        std::vector<MoveMessageDisplaysCommand::Move> moves;
        for (MessageDisplayItem* m : messageDisplays()) {
            const auto before = displaysAtPress_.constFind(m);
            if (before == displaysAtPress_.constEnd() || *before == m->pos()) continue;
            MessageDisplaySpec from = specOf(m);
            from.position = *before;
            moves.push_back({from, m->pos()});
        }
        displaysAtPress_.clear();
        if (!moves.empty()) context_->push(new MoveMessageDisplaysCommand(context_, this, std::move(moves)));
    }
}

void FactorGraphScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    if (NodeItem* n = nodeAt(event->scenePos())) {
        context_->requestDialog(context_->findById(n->nodeId()));
        return;
    }
    if (!graph() || connectionAt(event->scenePos())) return;
    // Only node classes can live in a graph (§2.3.1): offer those of the palette.
    QStringList types;
    for (const CanvasRegistry::PaletteEntry& e : CanvasRegistry::instance().palette()) types << e.type;
    CreateObjectDialog dialog(types, {},
                              views().isEmpty() ? nullptr : views().first());
    if (dialog.exec() != QDialog::Accepted || dialog.chosenType().isEmpty()) return;
    createNode(dialog.chosenType(), event->scenePos(), dialog.chosenName());
}

void FactorGraphScene::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        deleteSelection();
        return;
    }
    QGraphicsScene::keyPressEvent(event);
}

void FactorGraphScene::fillVariableMenu(QMenu* menu, qint64 variableId) {
    auto* v = dynamic_cast<VariableNode*>(context_->findById(variableId));
    if (!v) return;
    QMenu* clampMenu = menu->addMenu(tr("Clamp to state"));
    for (int s = 0; s < v->states() && s < 64; ++s)
        clampMenu->addAction(QString::number(s), this, [this, variableId, s] {
            auto* var = dynamic_cast<VariableNode*>(context_->findById(variableId));
            if (var && !refuseIfBusy(tr("set evidence")))
                context_->push(EvidenceCommand::clamp(context_, variableId, s, var->states()));
        });
    menu->addAction(tr("Soft evidence..."), this, [this, variableId] {
        if (!dynamic_cast<VariableNode*>(context_->findById(variableId))) return;
        SoftEvidenceDialog dialog(context_, variableId, views().isEmpty() ? nullptr : views().first());
        dialog.exec();
    });
    QAction* clear = menu->addAction(tr("Clear evidence"), this, [this, variableId] {
        if (!refuseIfBusy(tr("clear evidence"))) context_->push(new EvidenceCommand(context_, variableId, {}));
    });
    clear->setEnabled(!v->localEvidence().empty());
}

QMenu* FactorGraphScene::contextMenuAt(const QPointF& scenePos, QWidget* parent) {
    auto* menu = new QMenu(parent);
    if (NodeItem* n = nodeAt(scenePos)) {
        const qint64 id = n->nodeId();
        menu->addAction(tr("Open dialog..."), this, [this, id] { context_->requestDialog(context_->findById(id)); });
        menu->addAction(tr("Create visualizer"), this,
                        [this, id] { context_->requestVisualizer(context_->findById(id), QString()); });
        if (dynamic_cast<VariableNode*>(context_->findById(id))) {
            menu->addSeparator();
            fillVariableMenu(menu, id);
        }
        if (dynamic_cast<FactorNode*>(context_->findById(id))) {
            // The selected factors when the clicked one is among them, else it alone.
            std::vector<qint64> factors = selectedFactorIds();
            if (!n->isSelected()) factors = {id};
            menu->addSeparator();
            QAction* train = menu->addAction(tr("Create trainers for %n factor(s)...", nullptr, static_cast<int>(factors.size())),
                                             this, [this, factors] { emit trainersRequested(factors); });
            train->setObjectName(QStringLiteral("createTrainers"));
        }
        menu->addSeparator();
        ViewRegistry::instance().extendMenu(context_->findById(id), context_, menu);
        return menu;
    }
    if (ConnectionItem* c = connectionAt(scenePos)) {
        const qint64 f = c->factorItem()->nodeId(), v = c->variableItem()->nodeId();
        menu->addAction(tr("Show message factor \u2192 variable"), this,
                        [this, f, v, scenePos] { addMessageDisplay(f, v, Direction::FactorToVariable, scenePos); });
        menu->addAction(tr("Show message variable \u2192 factor"), this,
                        [this, f, v, scenePos] { addMessageDisplay(f, v, Direction::VariableToFactor, scenePos); });
        menu->addAction(tr("Disconnect"), this, [this, f, v] {
            if (!refuseIfBusy(tr("disconnect"))) context_->push(new DisconnectCommand(context_, f, v));
        });
        return menu;
    }
    if (!graph()) {
        delete menu;
        return nullptr;
    }
    for (const CanvasRegistry::PaletteEntry& e : CanvasRegistry::instance().palette()) {
        const QString type = e.type;
        QAction* add = menu->addAction(tr("Add %1 here").arg(type), this, [this, type, scenePos] { createNode(type, scenePos); });
        add->setToolTip(e.tooltip);
    }
    return menu;
}
