#include "gui/commands/DeleteObjectCommand.h"

#include "framework/FWSerializable.h"

DeleteObjectCommand::DeleteObjectCommand(EditorContext* context, qint64 objectId)
    : EditorCommand(context, QStringLiteral("Delete object")), objectId_(objectId) {}

void DeleteObjectCommand::redo() {
    FWSerializable* object = find<FWSerializable>(objectId_);
    checkNotBusy(object);
    if (!object->parent()) throw FWError("the setup's root cannot be deleted");
    setText(QStringLiteral("Delete '%1'").arg(object->name()));
    snapshot_ = SubtreeSnapshot::capture(object);
    FWSerializable* parent = object->parent();
    if (context()->selected() && (context()->selected() == object || object->findById(context()->selected()->id())))
        context()->select(nullptr);
    delete object;
    parent->contentsChanged();
}

void DeleteObjectCommand::undo() {
    FWSerializable* parent = find<FWSerializable>(snapshot_.parentId());
    snapshot_.restore(parent);
    parent->contentsChanged();
}
