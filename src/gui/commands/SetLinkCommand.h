#pragma once

#include "gui/commands/EditorCommand.h"

// Points a declared link of an ExtendedConnectorClass at another object
// (or at nothing: targetId 0), as chosen in the object's dialog.
class SetLinkCommand : public EditorCommand {
public:
    SetLinkCommand(EditorContext* context, qint64 ownerId, const QString& linkName, qint64 targetId);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {ownerId_}; }

private:
    void apply(qint64 targetId);
    qint64 ownerId_;
    QString linkName_;
    qint64 newTargetId_;
    qint64 oldTargetId_ = 0;
};
