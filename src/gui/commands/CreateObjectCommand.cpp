#include "gui/commands/CreateObjectCommand.h"

#include "framework/FWSerializableFactory.h"

CreateObjectCommand::CreateObjectCommand(EditorContext* context, qint64 parentId, const QString& type,
                                         const QString& name)
    : EditorCommand(context, QStringLiteral("Create %1 '%2'").arg(type, name)), parentId_(parentId), type_(type),
      name_(name) {}

void CreateObjectCommand::redo() {
    FWSerializable* parent = find<FWSerializable>(parentId_);
    checkNotBusy(parent);
    FWSerializable* object = FWSerializableFactory::instance().create(type_, name_, parent);
    if (!object) throw FWError("cannot create an object of type " + type_.toStdString());
    if (objectId_)
        object->setId(objectId_);
    else
        objectId_ = object->id();
    parent->contentsChanged();
}

void CreateObjectCommand::undo() {
    FWSerializable* parent = find<FWSerializable>(parentId_);
    delete find<FWSerializable>(objectId_);
    parent->contentsChanged();
}
