#include "gui/commands/SetLinkCommand.h"

#include "framework/ExtendedConnectorClass.h"

SetLinkCommand::SetLinkCommand(EditorContext* context, qint64 ownerId, const QString& linkName, qint64 targetId)
    : EditorCommand(context, QStringLiteral("Link %1").arg(linkName)), ownerId_(ownerId), linkName_(linkName),
      newTargetId_(targetId) {}

void SetLinkCommand::apply(qint64 targetId) {
    auto* owner = find<ExtendedConnectorClass>(ownerId_);
    owner->setConnectedSerializable(linkName_, targetId ? find<FWSerializable>(targetId) : nullptr);
}

void SetLinkCommand::redo() {
    auto* owner = find<ExtendedConnectorClass>(ownerId_);
    checkNotBusy(owner);
    oldTargetId_ = 0;
    for (const auto& link : owner->connectedSerializables())
        if (link.name == linkName_ && link.get()) oldTargetId_ = link.get()->id();
    apply(newTargetId_);
}

void SetLinkCommand::undo() { apply(oldTargetId_); }
