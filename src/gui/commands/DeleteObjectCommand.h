#pragma once

#include "gui/commands/SubtreeSnapshot.h"
#include "gui/commands/EditorCommand.h"

// Deletes an object and its children; undo recreates them with the same
// ids, parameters, data and the links other objects had to them.
class DeleteObjectCommand : public EditorCommand {
public:
    DeleteObjectCommand(EditorContext* context, qint64 objectId);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {objectId_}; }

private:
    qint64 objectId_;
    SubtreeSnapshot snapshot_;
};
