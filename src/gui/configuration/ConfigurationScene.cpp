#include "gui/configuration/ConfigurationScene.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/Node.h"
#include "framework/FWSerializable.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/configuration/ConfigurationItem.h"
#include "gui/configuration/CreateObjectDialog.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"
#include "gui/commands/CreateObjectCommand.h"
#include "gui/commands/DeleteNodesCommand.h"
#include "gui/commands/DeleteObjectCommand.h"

#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QKeyEvent>
#include <QMenu>

#include <set>

ConfigurationScene::ConfigurationScene(EditorContext* context, qint64 parentId, QObject* parent)
    : QGraphicsScene(parent), context_(context), parentId_(parentId), coalescer_(new ChangeCoalescer(this)) {
    setSceneRect(-1000, -1000, 2000, 2000);
    connect(coalescer_, &ChangeCoalescer::changed, this, &ConfigurationScene::sync);
    connect(coalescer_, &ChangeCoalescer::watchedDestroyed, this, [this](FWSerializable*) {
        // Called from inside the object's destructor: look at the tree
        // only once the deletion is complete.
        QMetaObject::invokeMethod(this, [this] { sync(); }, Qt::QueuedConnection);
    });
    connect(context_, &EditorContext::modelEdited, this, &ConfigurationScene::sync);
    connect(context_, &EditorContext::setupReplaced, this, [this] {
        coalescer_->unwatchAll();
        qDeleteAll(items_);
        items_.clear();
        savedPositions_.clear();
        sync();
    });
    connect(this, &QGraphicsScene::selectionChanged, this, [this] {
        for (QGraphicsItem* item : selectedItems())
            if (auto* c = dynamic_cast<ConfigurationItem*>(item)) {
                context_->select(context_->findById(c->objectId()));
                return;
            }
    });
    sync();
}

ConfigurationScene::~ConfigurationScene() {
    coalescer_->unwatchAll();
    // ~QGraphicsScene removes the items and would report a selection change
    // to handlers of this (by then destroyed) class.
    blockSignals(true);
    clear();
}

FWSerializable* ConfigurationScene::parentObject() const {
    return parentId_ ? context_->findById(parentId_) : context_->root();
}

QPointF ConfigurationScene::freeSpot() const {
    for (int i = 0;; ++i) {
        const QPointF p(-240 + 180.0 * (i % 4), -150 + 70.0 * (i / 4));
        bool taken = false;
        for (ConfigurationItem* item : items_) taken = taken || QLineF(item->pos(), p).length() < 40;
        if (!taken) return p;
    }
}

void ConfigurationScene::sync() {
    FWSerializable* parentObj = parentObject();
    std::set<qint64> alive;
    if (parentObj) {
        coalescer_->watch(parentObj);
        for (FWSerializable* child : parentObj->children()) {
            alive.insert(child->id());
            coalescer_->watch(child);
            ConfigurationItem* item = items_.value(child->id());
            if (!item) {
                item = ViewRegistry::instance().createConfigurationItem(child, context_);
                item->setPos(savedPositions_.contains(child->id()) ? savedPositions_.value(child->id()) : freeSpot());
                addItem(item);
                items_.insert(child->id(), item);
            }
            item->syncFrom(child);
        }
    }
    for (auto it = items_.begin(); it != items_.end();) {
        if (alive.count(it.key())) {
            ++it;
            continue;
        }
        savedPositions_[it.key()] = it.value()->pos();  // an undone deletion comes back where it was
        delete it.value();
        it = items_.erase(it);
    }
}

QStringList ConfigurationScene::creatableTypes() const {
    if (dynamic_cast<FactorGraph*>(parentObject()))
        return CreateObjectDialog::offeredTypes({QStringLiteral("FactorNode"), QStringLiteral("VariableNode")}, {});
    return CreateObjectDialog::offeredTypes({QStringLiteral("FWConnectorClass")}, {QStringLiteral("Node")});
}

qint64 ConfigurationScene::createObject(const QString& type, const QString& name) {
    FWSerializable* parentObj = parentObject();
    if (!parentObj || !creatableTypes().contains(type)) return 0;
    auto* command = new CreateObjectCommand(context_, parentObj->id(), type, name.isEmpty() ? type : name);
    if (!context_->push(command)) return 0;
    return command->objectId();
}

void ConfigurationScene::deleteSelection() {
    std::vector<qint64> ids;
    for (QGraphicsItem* item : selectedItems())
        if (auto* c = dynamic_cast<ConfigurationItem*>(item)) ids.push_back(c->objectId());
    if (ids.empty()) return;
    if (ids.size() > 1) context_->undoStack()->beginMacro(tr("Delete %1 objects").arg(ids.size()));
    for (qint64 id : ids) {
        FWSerializable* object = context_->findById(id);
        if (!object || context_->refuseIfBusy(object, tr("delete"))) continue;
        // A node in a child inspector is deleted like on the canvas, so that
        // undo also reconnects its factors and restores their tables.
        auto* node = dynamic_cast<Node*>(object);
        if (node && node->graph())
            context_->push(new DeleteNodesCommand(context_, node->graph()->id(), {id}, {}));
        else
            context_->push(new DeleteObjectCommand(context_, id));
    }
    if (ids.size() > 1) context_->undoStack()->endMacro();
}

QMenu* ConfigurationScene::contextMenuFor(qint64 objectId, QWidget* parent) {
    FWSerializable* object = context_->findById(objectId);
    if (!object) return nullptr;
    auto* menu = new QMenu(parent);
    QMenu* visualizers = menu->addMenu(tr("Create visualizer"));
    for (const ViewRegistry::VisualizerKind& kind : ViewRegistry::instance().visualizersFor(object)) {
        const QString key = kind.kind;
        visualizers->addAction(kind.label, this,
                               [this, objectId, key] { context_->requestVisualizer(context_->findById(objectId), key); });
    }
    menu->addAction(tr("Show children"), this,
                    [this, objectId] { context_->requestChildren(context_->findById(objectId)); });
    menu->addAction(tr("Open dialog..."), this,
                    [this, objectId] { context_->requestDialog(context_->findById(objectId)); });
    menu->addAction(QIcon(QStringLiteral(":/icons/delete.svg")), tr("Delete"), this, [this, objectId] {
        ConfigurationItem* item = items_.value(objectId);
        if (!item) return;
        clearSelection();
        item->setSelected(true);
        deleteSelection();
    });
    menu->addSeparator();
    ViewRegistry::instance().extendMenu(object, context_, menu);
    return menu;
}

QString ConfigurationScene::positionsLayout() const {
    QStringList parts;
    for (auto it = items_.begin(); it != items_.end(); ++it)
        parts << QStringLiteral("%1:%2,%3").arg(it.key()).arg(it.value()->pos().x()).arg(it.value()->pos().y());
    return parts.join(QLatin1Char(';'));
}

void ConfigurationScene::restorePositions(const QString& layout) {
    for (const QString& part : layout.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const QStringList idAndPos = part.split(QLatin1Char(':'));
        if (idAndPos.size() != 2) continue;
        const QStringList xy = idAndPos[1].split(QLatin1Char(','));
        if (xy.size() != 2) continue;
        const qint64 id = idAndPos[0].toLongLong();
        const QPointF p(xy[0].toDouble(), xy[1].toDouble());
        savedPositions_[id] = p;
        if (ConfigurationItem* item = items_.value(id)) item->setPos(p);
    }
}

ConfigurationItem* ConfigurationScene::itemAt(const QPointF& scenePos) const {
    for (QGraphicsItem* item : items(scenePos))
        if (auto* c = dynamic_cast<ConfigurationItem*>(item)) return c;
    return nullptr;
}

void ConfigurationScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    if (ConfigurationItem* item = itemAt(event->scenePos())) {
        context_->requestDialog(context_->findById(item->objectId()));
        return;
    }
    const bool inGraph = dynamic_cast<FactorGraph*>(parentObject()) != nullptr;
    CreateObjectDialog dialog(inGraph ? QStringList{QStringLiteral("FactorNode"), QStringLiteral("VariableNode")}
                                      : QStringList{QStringLiteral("FWConnectorClass")},
                              inGraph ? QStringList() : QStringList{QStringLiteral("Node")},
                              views().isEmpty() ? nullptr : views().first());
    if (dialog.exec() != QDialog::Accepted) return;
    const qint64 id = createObject(dialog.chosenType(), dialog.chosenName());
    if (ConfigurationItem* item = items_.value(id)) item->setPos(event->scenePos());
}

void ConfigurationScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    if (event->button() == Qt::RightButton) {
        if (ConfigurationItem* item = itemAt(event->scenePos())) {
            if (QMenu* menu = contextMenuFor(item->objectId(), views().isEmpty() ? nullptr : views().first())) {
                menu->exec(event->screenPos());
                delete menu;
            }
        }
        return;
    }
    QGraphicsScene::mouseReleaseEvent(event);
}

void ConfigurationScene::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Delete) {
        deleteSelection();
        return;
    }
    QGraphicsScene::keyPressEvent(event);
}
