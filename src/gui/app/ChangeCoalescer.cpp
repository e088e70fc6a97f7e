#include "gui/app/ChangeCoalescer.h"

#include "framework/FWDeferredChanges.h"
#include "framework/FWSerializable.h"

#include <mutex>

ChangeCoalescer::ChangeCoalescer(QObject* parent) : QObject(parent) {
    timer_.setSingleShot(true);
    timer_.setInterval(intervalMs);
    connect(&timer_, &QTimer::timeout, this, &ChangeCoalescer::flush);
}

ChangeCoalescer::~ChangeCoalescer() { unwatchAll(); }

void ChangeCoalescer::watch(FWSerializable* object) {
    if (!object || watched_.contains(object)) return;
    watched_.insert(object);
    object->addObserver(this);
}

void ChangeCoalescer::unwatch(FWSerializable* object) {
    if (!watched_.remove(object)) return;
    pending_.remove(object);
    object->removeObserver(this);
}

void ChangeCoalescer::unwatchAll() {
    for (FWSerializable* object : watched_) object->removeObserver(this);
    watched_.clear();
    pending_.clear();
    timer_.stop();
}

void ChangeCoalescer::flush() {
    timer_.stop();
    if (pending_.isEmpty()) return;
    // Views read the objects in their slots: not while a control loop is
    // changing them. Never wait for the loop's step: try at the next tick.
    std::unique_lock<std::mutex> lock(FWModelLock::mutex(), std::try_to_lock);
    if (!lock.owns_lock()) {
        timer_.start();
        return;
    }
    const QList<FWSerializable*> objects = pending_.values();
    pending_.clear();
    ++deliveries_;
    emit changed(objects);
}

void ChangeCoalescer::serializableChanged(FWSerializable* serializable) {
    pending_.insert(serializable);
    // Only the first change of a burst arms the timer: that bounds the
    // delivery rate whatever the change rate.
    if (!timer_.isActive()) timer_.start();
}

void ChangeCoalescer::serializableDestroyed(FWSerializable* serializable) {
    watched_.remove(serializable);
    pending_.remove(serializable);
    emit watchedDestroyed(serializable);
}
