#pragma once

#include <QGraphicsScene>
#include <QMap>

class ChangeCoalescer;
class ConfigurationItem;
class EditorContext;
class FWSerializable;
class QMenu;

// The configuration window (§2.3.1) and the child inspector (Fig. 2.5):
// one movable item per child of an object (the setup's root, or any object
// for an inspector). Double-click on empty space creates an object,
// left-click selects, double-click opens the dialog, right-click offers
// "Create visualizer", "Show children" and what the object's views add,
// Delete removes the object and its children (undoable).
class ConfigurationScene : public QGraphicsScene {
    Q_OBJECT
public:
    // parentId 0: the setup's root (follows New/Open).
    ConfigurationScene(EditorContext* context, qint64 parentId, QObject* parent = nullptr);
    ~ConfigurationScene() override;

    FWSerializable* parentObject() const;
    ConfigurationItem* itemFor(qint64 id) const { return items_.value(id); }
    void sync();

    // What double-clicking empty space offers: node classes inside a factor
    // graph, every other FWConnectorClass elsewhere.
    QStringList creatableTypes() const;
    qint64 createObject(const QString& type, const QString& name);
    void deleteSelection();
    QMenu* contextMenuFor(qint64 objectId, QWidget* parent);

    // Item positions as "id:x,y;..." for the GUI layout, and back.
    QString positionsLayout() const;
    void restorePositions(const QString& layout);

protected:
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    ConfigurationItem* itemAt(const QPointF& scenePos) const;
    QPointF freeSpot() const;

    EditorContext* context_;
    qint64 parentId_;
    ChangeCoalescer* coalescer_;
    QMap<qint64, ConfigurationItem*> items_;
    QMap<qint64, QPointF> savedPositions_;
};
