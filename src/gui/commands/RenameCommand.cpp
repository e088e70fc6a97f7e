#include "gui/commands/RenameCommand.h"

#include "framework/FWSerializable.h"

RenameCommand::RenameCommand(EditorContext* context, qint64 objectId, const QString& newName)
    : EditorCommand(context, QStringLiteral("Rename to '%1'").arg(newName)), objectId_(objectId), newName_(newName) {}

void RenameCommand::rename(const QString& name) {
    FWSerializable* object = find<FWSerializable>(objectId_);
    object->setName(name);
    // The parent shows its children's names (canvas, configuration window).
    if (object->parent()) object->parent()->reportChange(FWChange::Kind::ParameterChanged, object);
}

void RenameCommand::redo() {
    oldName_ = find<FWSerializable>(objectId_)->name();
    rename(newName_);
}

void RenameCommand::undo() { rename(oldName_); }
