#pragma once

#include "gui/commands/EditorCommand.h"

// Creates an object of any instantiable class under a parent (the setup's
// root for the configuration window, any object for a child inspector).
class CreateObjectCommand : public EditorCommand {
public:
    CreateObjectCommand(EditorContext* context, qint64 parentId, const QString& type, const QString& name);
    void redo() override;
    void undo() override;
    qint64 objectId() const { return objectId_; }

    std::vector<qint64> objects() const override { return {parentId_}; }

private:
    qint64 parentId_;
    QString type_;
    QString name_;
    qint64 objectId_ = 0;
};
