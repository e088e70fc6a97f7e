#pragma once

#include "gui/jobs/InferenceResults.h"

#include <QGraphicsItem>

#include <vector>

// A message display dropped on the canvas (Fig. 2.3): a small bar chart of
// one message of the latest inference, redrawn whenever results arrive.
class MessageDisplayItem : public QGraphicsItem {
public:
    enum { Type = UserType + 3 };
    using Direction = InferenceResults::Direction;

    MessageDisplayItem(qint64 factorId, qint64 variableId, Direction direction, const QString& title);
    int type() const override { return Type; }

    qint64 factorId() const { return factorId_; }
    qint64 variableId() const { return variableId_; }
    Direction direction() const { return direction_; }
    const std::vector<double>& values() const { return values_; }
    void setValues(std::vector<double> values);
    void setTitle(const QString& title);
    // How often the shown values changed (tests).
    int updates() const { return updates_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    qint64 factorId_;
    qint64 variableId_;
    Direction direction_;
    QString title_;
    std::vector<double> values_;
    int updates_ = 0;
};
