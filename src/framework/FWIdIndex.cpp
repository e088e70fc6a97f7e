#include "framework/FWIdIndex.h"

#include "framework/FWSerializable.h"

namespace {
thread_local FWIdIndex* active = nullptr;
}

FWIdIndex::FWIdIndex(FWSerializable& root) : root_(&root), outer_(active) {
    // Built before it becomes active, so that building uses the plain search.
    root.forEachDescendant([this](FWSerializable* object) { objects_.emplace(object->id(), object); });
    active = this;
}

FWIdIndex::~FWIdIndex() { active = outer_; }

const FWIdIndex* FWIdIndex::activeFor(const FWSerializable* root) {
    for (const FWIdIndex* index = active; index; index = index->outer_)
        if (index->root_ == root) return index;
    return nullptr;
}

FWSerializable* FWIdIndex::find(qint64 id) const {
    const auto it = objects_.find(id);
    return it == objects_.end() ? nullptr : it->second;
}
