#include "gui/app/ChangeCoalescer.h"

#include "framework/FWDeferredChanges.h"
#include "framework/FWSerializable.h"

#include <algorithm>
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
    forget(object);
    object->removeObserver(this);
}

void ChangeCoalescer::unwatchAll() {
    for (FWSerializable* object : watched_) object->removeObserver(this);
    watched_.clear();
    pending_.clear();
    untyped_.clear();
    changes_.clear();
    changesBy_.clear();
    overflow_ = false;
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
    Batch batch;
    batch.objects = pending_.values();
    batch.untyped = untyped_.values();
    batch.everything = overflow_;
    batch.changes.swap(changes_);
    pending_.clear();
    untyped_.clear();
    changesBy_.clear();
    overflow_ = false;
    ++deliveries_;
    emit changed(batch.objects);
    emit delivered(batch);
}

void ChangeCoalescer::arm() {
    // Only the first change of a burst arms the timer: that bounds the
    // delivery rate whatever the change rate.
    if (!timer_.isActive()) timer_.start();
}

void ChangeCoalescer::serializableChanged(FWSerializable* serializable) {
    pending_.insert(serializable);
    untyped_.insert(serializable);
    arm();
}

void ChangeCoalescer::changeReported(const FWChange& change) {
    pending_.insert(change.object);
    if (!overflow_) {
        if (changes_.size() >= maxTypedChanges) {
            // A list this long is no cheaper to follow than a rescan.
            overflow_ = true;
            changes_.clear();
            changes_.shrink_to_fit();
            changesBy_.clear();
        } else {
            changes_.push_back(change);
            ++changesBy_[change.object];
        }
    }
    arm();
}

void ChangeCoalescer::serializableDestroyed(FWSerializable* serializable) {
    watched_.remove(serializable);
    forget(serializable);
    emit watchedDestroyed(serializable);
}

void ChangeCoalescer::forget(FWSerializable* object) {
    pending_.remove(object);
    untyped_.remove(object);
    if (changesBy_.remove(object) > 0)
        changes_.erase(std::remove_if(changes_.begin(), changes_.end(),
                                      [object](const FWChange& c) { return c.object == object; }),
                       changes_.end());
}
