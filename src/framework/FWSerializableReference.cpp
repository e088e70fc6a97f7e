#include "framework/FWSerializableReference.h"

#include "framework/FWError.h"
#include "framework/FWSerializable.h"

void FWSerializableReference::set(FWSerializable* target) {
    target_ = target;
    pendingId_ = 0;
}

qint64 FWSerializableReference::idForSaving() const { return target_ ? target_->id() : pendingId_; }

void FWSerializableReference::setPendingId(qint64 id) {
    target_ = nullptr;
    pendingId_ = id;
}

FWSerializable* FWSerializableReference::resolve(FWSerializable* searchRoot, const QString& requiredType,
                                                 const FWSerializable* owner, const QString& parameterName) {
    if (pendingId_ == 0) return target_;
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
    target_ = found;
    pendingId_ = 0;
    return found;
}
