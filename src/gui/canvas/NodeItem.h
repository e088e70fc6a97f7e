#pragma once

#include <QGraphicsItem>

#include <vector>

class FactorGraphScene;
class Node;

// A node on the factor-graph canvas. Factors are drawn as sharp-cornered
// rectangles, variables with rounded corners (§2.3.1); a variable with
// evidence is filled orange with a thick border. With a current inference
// result a variable shows its belief as small bars. The item caches what it
// draws (syncFrom) so that painting never touches the model.
class NodeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };

    NodeItem(qint64 nodeId, bool isFactor);

    int type() const override { return Type; }
    qint64 nodeId() const { return nodeId_; }
    bool isFactor() const { return isFactor_; }

    // Copies name, evidence and position from the model node.
    void syncFrom(Node* node);
    void setBelief(std::vector<double> belief);
    bool hasEvidence() const { return hasEvidence_; }
    QString name() const { return name_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;

private:
    QRectF body() const;

    qint64 nodeId_;
    bool isFactor_;
    QString name_;
    QString detail_;  // states / dimensionality
    bool hasEvidence_ = false;
    std::vector<double> belief_;
    double width_ = 0;  // grows with the name
};
