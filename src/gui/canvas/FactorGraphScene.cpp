#include "gui/canvas/FactorGraphScene.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWSerializableFactory.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/configuration/CreateObjectDialog.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/ConnectionItem.h"
#include "gui/canvas/MessageDisplayItem.h"
#include "gui/canvas/NodeItem.h"
#include "gui/commands/ConnectCommand.h"
#include "gui/commands/CreateNodeCommand.h"
#include "gui/commands/DeleteNodesCommand.h"
#include "gui/commands/DisconnectCommand.h"
#include "gui/commands/EvidenceCommand.h"
#include "gui/commands/MoveNodesCommand.h"

#include <QGraphicsLineItem>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QInputDialog>
#include <QKeyEvent>
#include <QMenu>
#include <QRegularExpression>
#include <QUndoStack>

#include <set>

FactorGraphScene::FactorGraphScene(EditorContext* context, QObject* parent)
    : QGraphicsScene(parent), context_(context), coalescer_(new ChangeCoalescer(this)) {
    setSceneRect(-2000, -2000, 4000, 4000);
    connect(coalescer_, &ChangeCoalescer::changed, this, &FactorGraphScene::sync);
    connect(coalescer_, &ChangeCoalescer::watchedDestroyed, this, [this](FWSerializable*) {
        // Called from inside the object's destructor: look at the tree
        // only once the deletion is complete.
        QMetaObject::invokeMethod(this, [this] { sync(); }, Qt::QueuedConnection);
    });
    connect(context_, &EditorContext::modelEdited, this, &FactorGraphScene::sync);
    connect(context_, &EditorContext::canvasGraphChanged, this, [this] {
        for (MessageDisplayItem* m : messageDisplays()) delete m;
        sync();
    });
    connect(context_, &EditorContext::setupReplaced, this, [this] {
        coalescer_->unwatchAll();
        for (MessageDisplayItem* m : messageDisplays()) delete m;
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
    syncing_ = true;
    FactorGraph* g = graph();
    std::set<qint64> alive;
    if (g) {
        coalescer_->watch(g);
        for (FWSerializable* child : g->children()) {
            auto* node = dynamic_cast<Node*>(child);
            if (!node) continue;
            alive.insert(node->id());
            coalescer_->watch(node);
            NodeItem* item = nodes_.value(node->id());
            if (!item) {
                item = CanvasRegistry::instance().createItem(node->getType(), node->id());
                item->setFlag(QGraphicsItem::ItemIsMovable, mode_ == Mode::Select);
                addItem(item);
                nodes_.insert(node->id(), item);
            }
            item->syncFrom(node);
        }
    }
    for (auto it = nodes_.begin(); it != nodes_.end();) {
        if (alive.count(it.key())) {
            ++it;
            continue;
        }
        delete it.value();
        it = nodes_.erase(it);
    }
    std::set<QPair<qint64, qint64>> liveConnections;
    if (g)
        for (FactorNode* f : g->factors())
            for (VariableNode* v : f->variables()) {
                const auto key = qMakePair(f->id(), v->id());
                liveConnections.insert(key);
                ConnectionItem* c = connections_.value(key);
                if (!c) {
                    c = new ConnectionItem(nodes_.value(f->id()), nodes_.value(v->id()));
                    addItem(c);
                    connections_.insert(key, c);
                }
                c->adjust();
            }
    for (auto it = connections_.begin(); it != connections_.end();) {
        if (liveConnections.count(it.key())) {
            ++it;
            continue;
        }
        delete it.value();
        it = connections_.erase(it);
    }
    for (MessageDisplayItem* m : messageDisplays()) {
        if (!liveConnections.count(qMakePair(m->factorId(), m->variableId())))
            delete m;
        else
            m->setTitle(messageTitle(m->factorId(), m->variableId(), m->direction()));
    }
    syncing_ = false;
    refreshResults();
}

void FactorGraphScene::refreshResults() {
    FactorGraph* g = graph();
    const qint64 graphId = g ? g->id() : 0;
    InferenceResults* results = context_->results();
    for (NodeItem* n : nodes_)
        n->setBelief(showBeliefs_ && n->showsBelief() ? results->marginal(graphId, n->nodeId()) : std::vector<double>());
    for (MessageDisplayItem* m : messageDisplays())
        m->setValues(results->message(graphId, m->factorId(), m->variableId(), m->direction()));
}

void FactorGraphScene::nodeItemMoved(NodeItem* item) {
    for (ConnectionItem* c : connections_)
        if (c->factorItem() == item || c->variableItem() == item) c->adjust();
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

QString FactorGraphScene::uniqueName(const QString& stem) const {
    FactorGraph* g = graph();
    for (int i = 1;; ++i) {
        const QString name = stem + QString::number(i);
        bool taken = false;
        if (g)
            for (FWSerializable* c : g->children()) taken = taken || c->name() == name;
        if (!taken) return name;
    }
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

void FactorGraphScene::deleteSelection() {
    FactorGraph* g = graph();
    if (!g) return;
    std::vector<qint64> nodeIds;
    std::vector<DeleteNodesCommand::Connection> connections;
    const QList<QGraphicsItem*> chosen = selectedItems();
    bool displaysRemoved = false;
    for (QGraphicsItem* item : chosen) {
        if (auto* n = dynamic_cast<NodeItem*>(item)) nodeIds.push_back(n->nodeId());
        if (auto* c = dynamic_cast<ConnectionItem*>(item))
            connections.emplace_back(c->factorItem()->nodeId(), c->variableItem()->nodeId());
    }
    for (QGraphicsItem* item : chosen)
        if (auto* m = dynamic_cast<MessageDisplayItem*>(item)) {
            delete m;
            displaysRemoved = true;
        }
    if (nodeIds.empty() && connections.empty()) {
        if (displaysRemoved) context_->showStatus(tr("Message display removed"));
        return;
    }
    if (refuseIfBusy(tr("delete"))) return;
    context_->push(new DeleteNodesCommand(context_, g->id(), std::move(nodeIds), std::move(connections)));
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
    if (!connections_.contains(qMakePair(factorId, variableId))) return nullptr;
    auto* display = new MessageDisplayItem(factorId, variableId, direction, messageTitle(factorId, variableId, direction));
    display->setPos(at);
    addItem(display);
    FactorGraph* g = graph();
    display->setValues(context_->results()->message(g ? g->id() : 0, factorId, variableId, direction));
    return display;
}

QString FactorGraphScene::messageDisplayLayout() const {
    QStringList parts;
    for (MessageDisplayItem* m : messageDisplays())
        parts << QStringLiteral("%1,%2,%3,%4,%5")
                     .arg(m->factorId())
                     .arg(m->variableId())
                     .arg(m->direction() == Direction::FactorToVariable ? QStringLiteral("f2v") : QStringLiteral("v2f"))
                     .arg(m->pos().x())
                     .arg(m->pos().y());
    return parts.join(QLatin1Char(';'));
}

void FactorGraphScene::restoreMessageDisplays(const QString& layout) {
    for (const QString& part : layout.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const QStringList f = part.split(QLatin1Char(','));
        if (f.size() != 5) continue;
        addMessageDisplay(f[0].toLongLong(), f[1].toLongLong(),
                          f[2] == QLatin1String("v2f") ? Direction::VariableToFactor : Direction::FactorToVariable,
                          QPointF(f[3].toDouble(), f[4].toDouble()));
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
        auto* var = dynamic_cast<VariableNode*>(context_->findById(variableId));
        if (!var) return;
        bool ok = false;
        const QString text = QInputDialog::getText(views().isEmpty() ? nullptr : views().first(), tr("Soft evidence"),
                                                   tr("One likelihood per state (%1 values):").arg(var->states()),
                                                   QLineEdit::Normal, QString(), &ok);
        if (!ok) return;
        std::vector<double> e;
        for (const QString& part : text.split(QRegularExpression(QStringLiteral("[\\s,;]+")), Qt::SkipEmptyParts))
            e.push_back(part.toDouble());
        if (!refuseIfBusy(tr("set evidence"))) context_->push(new EvidenceCommand(context_, variableId, e));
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
