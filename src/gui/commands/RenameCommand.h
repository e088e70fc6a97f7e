#pragma once

#include "gui/commands/EditorCommand.h"

// Renames any object of the setup.
class RenameCommand : public EditorCommand {
public:
    RenameCommand(EditorContext* context, qint64 objectId, const QString& newName);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {objectId_}; }

private:
    void rename(const QString& name);
    qint64 objectId_;
    QString newName_;
    QString oldName_;
};
