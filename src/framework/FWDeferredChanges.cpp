#include "framework/FWDeferredChanges.h"

#include <algorithm>

namespace {
thread_local FWDeferredChanges* deferral = nullptr;
}

FWDeferredChanges::Scope::Scope(FWDeferredChanges& changes) : previous_(deferral) { deferral = &changes; }

FWDeferredChanges::Scope::~Scope() { deferral = previous_; }

FWDeferredChanges* FWDeferredChanges::current() { return deferral; }

void FWDeferredChanges::add(FWSerializable* object) {
    const std::lock_guard<std::mutex> lock(mutex_);
    // A step changes a handful of objects: a linear search beats a set.
    if (std::find(changed_.begin(), changed_.end(), object) == changed_.end()) changed_.push_back(object);
}

std::vector<FWSerializable*> FWDeferredChanges::take() {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<FWSerializable*> out;
    out.swap(changed_);
    return out;
}

namespace FWModelLock {
std::mutex& mutex() {
    static std::mutex lock;
    return lock;
}
}  // namespace FWModelLock
