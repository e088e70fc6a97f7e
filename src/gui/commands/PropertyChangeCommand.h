#pragma once

#include "gui/commands/EditorCommand.h"

#include <QVariant>

// One parameter edited in the properties window or a dialog; applied and
// reverted through FWPropertiesModel::applyEdit (the tree archive), so it
// works for every parameter of every class.
class PropertyChangeCommand : public EditorCommand {
public:
    PropertyChangeCommand(EditorContext* context, qint64 objectId, const QString& section, const QString& parameter,
                          const QVariant& newValue);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {objectId_}; }

private:
    void apply(const QVariant& value);
    qint64 objectId_;
    QString section_;
    QString parameter_;
    QVariant newValue_;
    QVariant oldValue_;
};
