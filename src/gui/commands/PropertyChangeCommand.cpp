#include "gui/commands/PropertyChangeCommand.h"

#include "framework/FWPropertiesModel.h"
#include "framework/FWSerializable.h"

PropertyChangeCommand::PropertyChangeCommand(EditorContext* context, qint64 objectId, const QString& section,
                                             const QString& parameter, const QVariant& newValue)
    : EditorCommand(context, QStringLiteral("Change %1").arg(parameter)), objectId_(objectId), section_(section),
      parameter_(parameter), newValue_(newValue) {}

void PropertyChangeCommand::apply(const QVariant& value) {
    FWSerializable* object = find<FWSerializable>(objectId_);
    QString error;
    if (!FWPropertiesModel::applyEdit(object, section_, parameter_, value, &error)) throw FWError(error.toStdString());
    if (object->parent()) object->parent()->reportChange(FWChange::Kind::ParameterChanged, object);
}

void PropertyChangeCommand::redo() {
    FWSerializable* object = find<FWSerializable>(objectId_);
    checkNotBusy(object);
    oldValue_ = FWPropertiesModel::currentValue(object, section_, parameter_);
    apply(newValue_);
}

void PropertyChangeCommand::undo() { apply(oldValue_); }
