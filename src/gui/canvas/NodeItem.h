#pragma once

#include <QColor>
#include <QGraphicsItem>
#include <QSizeF>

#include <vector>

class FactorGraphScene;
class Node;

// How a NodeItem draws its body.
enum class NodeShape { Rectangle, RoundedRectangle, Ellipse, Diamond };
struct NodeStyle {
    NodeShape shape = NodeShape::RoundedRectangle;
    QColor fill = QColor(0xf2, 0xf2, 0xf2);
    QSizeF minimumSize = QSizeF(80, 40);
    double z = 3;  // stacking order among node items
};

// A node on the factor-graph canvas. The base class draws a named shape with
// a second line of detail; which shape, colour and detail a node type gets
// is up to the item class registered for it in CanvasRegistry (factors are
// sharp-cornered rectangles, variables rounded ones, §2.3.1). A highlighted
// node (a variable with evidence) is filled orange with a thick border. An
// item that shows beliefs draws the current inference result as small bars.
// The item caches what it draws (syncFrom) so that painting never touches
// the model.
class NodeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };
    using Shape = NodeShape;
    using Style = NodeStyle;

    explicit NodeItem(qint64 nodeId, const Style& style = Style());

    int type() const override { return Type; }
    qint64 nodeId() const { return nodeId_; }
    const Style& style() const { return style_; }

    // Copies name and position from the model node, then the type's details.
    void syncFrom(Node* node);
    // Whether the scene should hand this item a belief (setBelief).
    virtual bool showsBelief() const { return false; }
    void setBelief(std::vector<double> belief);
    bool isHighlighted() const { return highlighted_; }
    QString name() const { return name_; }
    QString detail() const { return detail_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    // Called by syncFrom: sets detail and highlight from the node. The
    // default shows the node's type name.
    virtual void syncDetails(Node* node);
    void setDetail(const QString& detail) { detail_ = detail; }
    void setHighlighted(bool on) { highlighted_ = on; }
    // Draws the body outline; override for a look the shapes do not cover.
    virtual void paintShape(QPainter* painter, const QRectF& body);

    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;

private:
    QRectF body() const;

    qint64 nodeId_;
    Style style_;
    QString name_;
    QString detail_;
    bool highlighted_ = false;
    std::vector<double> belief_;
    double width_ = 0;  // grows with the name
};

// The built-in looks, registered for VariableNode and FactorNode.
class VariableNodeItem : public NodeItem {
public:
    explicit VariableNodeItem(qint64 nodeId);
    bool showsBelief() const override { return true; }

protected:
    void syncDetails(Node* node) override;
};

class FactorNodeItem : public NodeItem {
public:
    explicit FactorNodeItem(qint64 nodeId);

protected:
    void syncDetails(Node* node) override;
};
