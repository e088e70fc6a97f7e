#pragma once

#include <QString>
#include <QtGlobal>

class FWSerializable;

// A link to another object that survives saving and loading (§2.4.2): it is
// stored as the target's id and turned back into a pointer by resolve(),
// which objects call from establishConnections() once every object exists.
class FWSerializableReference {
public:
    FWSerializableReference() = default;
    explicit FWSerializableReference(FWSerializable* target) { set(target); }

    void set(FWSerializable* target);
    // The target, or nullptr when it was never set or has been deleted since.
    FWSerializable* target() const;
    bool isNull() const { return target() == nullptr && pendingId_ == 0; }

    // The id that is written to a file: the target's, or a loaded id not yet resolved; 0 = none.
    qint64 idForSaving() const;
    // Loaders store the id read from the file; the pointer is cleared until resolve().
    void setPendingId(qint64 id);
    qint64 pendingId() const { return pendingId_; }

    // Finds the pending id below `searchRoot`. Throws FWError when the id is
    // not there (a dangling reference) or the target is not a `requiredType`.
    // `owner` names the referring object in the message.
    FWSerializable* resolve(FWSerializable* searchRoot, const QString& requiredType, const FWSerializable* owner,
                            const QString& parameterName);

private:
    FWSerializable* target_ = nullptr;
    qint64 targetId_ = 0;  // guards against a new object at a freed address
    qint64 pendingId_ = 0;
};
