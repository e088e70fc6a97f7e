#pragma once

#include "framework/FWChange.h"

#include <vector>

class FWSerializable;

// Anything that watches an object: visualizers, links between objects, the
// properties model. Observers register with FWSerializable::addObserver.
// An observer that is destroyed first unregisters itself from everything it
// watches, so neither side can call the other after it is gone.
class FWSerializableObserver {
public:
    FWSerializableObserver() = default;
    FWSerializableObserver(const FWSerializableObserver&) = delete;
    FWSerializableObserver& operator=(const FWSerializableObserver&) = delete;
    virtual ~FWSerializableObserver();

    // Called by FWSerializable::contentsChanged().
    virtual void serializableChanged(FWSerializable* serializable) = 0;
    // Called by FWSerializable::reportChange() with what changed. The
    // default forwards to serializableChanged(change.object), so an
    // observer that does not care what changed sees every change as before.
    // An observer that overrides this one gets typed changes here and
    // untyped ones (contentsChanged()) in serializableChanged.
    virtual void changeReported(const FWChange& change);
    // Called while `serializable` is being destroyed; only its address is
    // still meaningful. The observer is unregistered afterwards.
    virtual void serializableDestroyed(FWSerializable* serializable) { (void)serializable; }

private:
    friend class FWSerializable;
    std::vector<FWSerializable*> watched_;
};
