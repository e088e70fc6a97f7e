#include "framework/FWSerializableReference.h"

#include "framework/FWError.h"
#include "framework/FWSerializable.h"

void FWSerializableReference::set(FWSerializable* target) {
    target_ = target;
    targetId_ = target ? target->id() : 0;
    pendingId_ = 0;
}

FWSerializable* FWSerializableReference::target() const {
    if (!target_ || !FWSerializable::isAlive(target_) || target_->id() != targetId_) return nullptr;
    return target_;
}

qint64 FWSerializableReference::idForSaving() const {
    if (FWSerializable* t = target()) return t->id();
    return pendingId_;
}

void FWSerializableReference::setPendingId(qint64 id) {
    target_ = nullptr;
    pendingId_ = id;
}

FWSerializable* FWSerializableReference::resolve(FWSerializable* searchRoot, const QString& requiredType,
                                                 const FWSerializable* owner, const QString& parameterName) {
    if (pendingId_ == 0) return target();
    FWError::Location where;
    if (owner) {
        where.objectId = owner->id();
        where.objectType = owner->getType().toStdString();
    }
    where.parameter = parameterName.toStdString();
    FWSerializable* found = searchRoot ? searchRoot->findById(pendingId_) : nullptr;
    if (!found)
        throw FWError("refers to object " + std::to_string(pendingId_) + ", which does not exist in the setup", where);
    if (!requiredType.isEmpty() && !found->inherits(requiredType))
        throw FWError("refers to object " + std::to_string(pendingId_) + " of type " + found->getType().toStdString() +
                          ", but a " + requiredType.toStdString() + " is required",
                      where);
    set(found);
    return found;
}
