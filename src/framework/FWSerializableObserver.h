#pragma once

class FWSerializable;

// Anything that watches an object: visualizers, links between objects, the
// properties model. Observers register with FWSerializable::addObserver.
class FWSerializableObserver {
public:
    virtual ~FWSerializableObserver() = default;
    // Called by FWSerializable::contentsChanged().
    virtual void serializableChanged(FWSerializable* serializable) = 0;
    // Called while `serializable` is being destroyed; only its address is
    // still meaningful. The observer is unregistered afterwards.
    virtual void serializableDestroyed(FWSerializable* serializable) { (void)serializable; }
};
