#pragma once

#include <QGraphicsItem>

class EditorContext;
class FWSerializable;

// One object in the configuration window (§2.3.1): a movable box with its
// name and class. A view may register its own item class per model type
// (ViewRegistry::registerConfigurationItem) to draw more.
class ConfigurationItem : public QGraphicsItem {
public:
    enum { Type = UserType + 10 };

    ConfigurationItem(FWSerializable* object, EditorContext* context);
    int type() const override { return Type; }
    qint64 objectId() const { return objectId_; }

    // Copies what it draws from the object.
    virtual void syncFrom(FWSerializable* object);

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    EditorContext* context() const { return context_; }

private:
    qint64 objectId_;
    EditorContext* context_;
    QString name_;
    QString type_;
    int children_ = 0;
};
