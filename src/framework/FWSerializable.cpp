#include "framework/FWSerializable.h"

#include "framework/FWDeferredChanges.h"

#include "framework/ExtendedConnectorClass.h"
#include "framework/FWIdIndex.h"
#include "framework/FWSerializableFactory.h"

#include "framework/FWSerializableReference.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <iterator>
#include <mutex>
#include <unordered_set>

namespace {
struct LiveObjects {
    std::mutex mutex;
    std::unordered_set<const FWSerializable*> objects;
};
LiveObjects& liveObjects() {
    static LiveObjects live;
    return live;
}

std::atomic<qint64>& nextId() {
    static std::atomic<qint64> next{FWSerializable::firstId};
    return next;
}
}  // namespace

FWSerializable::FWSerializable(const QString& name, FWSerializable* parent)
    : name_(name), id_(nextId().fetch_add(1)) {
    {
        std::lock_guard<std::mutex> lock(liveObjects().mutex);
        liveObjects().objects.insert(this);
    }
    if (parent) attachTo(parent);
}

bool FWSerializable::isAlive(const FWSerializable* object) {
    std::lock_guard<std::mutex> lock(liveObjects().mutex);
    return liveObjects().objects.count(object) > 0;
}

FWSerializable::~FWSerializable() {
    // The top of a deletion nulls every link into its whole subtree in one
    // pass over the link owners; the objects below it skip that (their
    // parent is being destroyed), so closing a setup takes linear time.
    const bool topOfDeletion = !parent_ || !parent_->destroying_;
    destroying_ = true;
    if (topOfDeletion) ExtendedConnectorClass::nullLinksIntoSubtree(this);
    // Children newest first: each is then the last of its siblings.
    while (!children_.empty()) {
        FWSerializable* child = children_.back();
        delete child;  // removes itself from children_
    }
    const std::vector<FWSerializableObserver*> watchers = observers_;
    observers_.clear();
    for (FWSerializableObserver* o : watchers) {
        auto& w = o->watched_;
        w.erase(std::remove(w.begin(), w.end(), this), w.end());
        o->serializableDestroyed(this);
    }
    detachFromParent();
    std::lock_guard<std::mutex> lock(liveObjects().mutex);
    liveObjects().objects.erase(this);
}

void FWSerializable::serializeParameters(FWParameterSynchronizationInterface&) {}
void FWSerializable::serializeData(FWParameterSynchronizationInterface&) {}
void FWSerializable::establishConnections() {}

FWErrorLocation FWSerializable::errorLocation(const std::string& parameter) const {
    FWErrorLocation where;
    where.objectId = id_;
    where.objectType = getType().toStdString();
    where.parameter = parameter;
    return where;
}

FWSerializableReference FWSerializable::createReference() { return FWSerializableReference(this); }

void FWSerializable::setId(qint64 id) {
    const qint64 old = id_;
    id_ = id;
    reserveIdsUpTo(id);
    if (old != id && parent_ && parent_->hasObservers()) {
        // To a watcher that goes by id, the child under the old id went
        // away and one under the new id came.
        parent_->reportChange(FWChange::Kind::ChildRemoved, old);
        parent_->reportChange(FWChange::Kind::ChildAdded, this);
    }
}

qint64 FWSerializable::allocateId() { return nextId().fetch_add(1); }

void FWSerializable::reserveIdsUpTo(qint64 id) {
    qint64 current = nextId().load();
    while (current <= id && !nextId().compare_exchange_weak(current, id + 1)) {
    }
}

void FWSerializable::setName(const QString& name) {
    if (name == name_) return;
    name_ = name;
    reportChange(FWChange::Kind::ParameterChanged);
}

void FWSerializable::setParent(FWSerializable* newParent) {
    if (newParent == parent_) return;
    detachFromParent();
    if (newParent) attachTo(newParent);
}

FWSerializable* FWSerializable::takeChild(FWSerializable* child) {
    if (!child || child->parent_ != this) return nullptr;
    child->detachFromParent();
    return child;
}

void FWSerializable::moveChild(FWSerializable* child, std::size_t index) {
    const auto from = std::find(children_.begin(), children_.end(), child);
    if (from == children_.end()) return;
    children_.erase(from);
    children_.insert(children_.begin() + static_cast<std::ptrdiff_t>(std::min(index, children_.size())), child);
    childrenChanged();
}

int FWSerializable::indexOfChild(const FWSerializable* child) const {
    const auto it = std::find(children_.begin(), children_.end(), child);
    return it == children_.end() ? -1 : static_cast<int>(it - children_.begin());
}

void FWSerializable::attachTo(FWSerializable* parent) {
    parent_ = parent;
    parent->children_.push_back(this);
    parent->childrenChanged();
    // During the base-class constructor only the id and the address of
    // this object are meaningful to the observers.
    parent->reportChange(FWChange::Kind::ChildAdded, this);
}

void FWSerializable::detachFromParent() {
    if (!parent_) return;
    FWSerializable* p = parent_;
    parent_ = nullptr;
    auto& siblings = p->children_;
    // From the back: a parent deletes its children newest first.
    const auto it = std::find(siblings.rbegin(), siblings.rend(), this);
    if (it != siblings.rend()) siblings.erase(std::next(it).base());
    if (!p->destroying_) {
        p->childrenChanged();
        p->reportChange(FWChange::Kind::ChildRemoved, this);
    }
}

FWSerializable* FWSerializable::root() {
    FWSerializable* r = this;
    while (r->parent_) r = r->parent_;
    return r;
}

const FWSerializable* FWSerializable::root() const {
    const FWSerializable* r = this;
    while (r->parent_) r = r->parent_;
    return r;
}

void FWSerializable::forEachDescendant(const std::function<void(FWSerializable*)>& visit) {
    visit(this);
    // Copy: a visitor may add children.
    const std::vector<FWSerializable*> kids = children_;
    for (FWSerializable* c : kids) c->forEachDescendant(visit);
}

FWSerializable* FWSerializable::findById(qint64 id) {
    if (const FWIdIndex* index = FWIdIndex::activeFor(this)) return index->find(id);
    if (id_ == id) return this;
    for (FWSerializable* c : children_)
        if (FWSerializable* f = c->findById(id)) return f;
    return nullptr;
}

FWSerializable* FWSerializable::findByName(const QString& name) {
    if (name_ == name) return this;
    for (FWSerializable* c : children_)
        if (FWSerializable* f = c->findByName(name)) return f;
    return nullptr;
}

std::vector<FWSerializable*> FWSerializable::findByType(const QString& type) {
    std::vector<FWSerializable*> found;
    forEachDescendant([&](FWSerializable* s) {
        if (s->inherits(type)) found.push_back(s);
    });
    return found;
}

bool FWSerializable::inherits(const QString& type) const {
    return FWSerializableFactory::instance().isA(getType(), type);
}

void FWSerializable::addObserver(FWSerializableObserver* observer) {
    if (observer && std::find(observers_.begin(), observers_.end(), observer) == observers_.end()) {
        observers_.push_back(observer);
        observer->watched_.push_back(this);
    }
}

void FWSerializable::removeObserver(FWSerializableObserver* observer) {
    if (!observer) return;
    observers_.erase(std::remove(observers_.begin(), observers_.end(), observer), observers_.end());
    auto& w = observer->watched_;
    w.erase(std::remove(w.begin(), w.end(), this), w.end());
}

FWSerializableObserver::~FWSerializableObserver() {
    const std::vector<FWSerializable*> watched = watched_;
    for (FWSerializable* s : watched) s->removeObserver(this);
}

void FWSerializableObserver::changeReported(const FWChange& change) { serializableChanged(change.object); }

void FWSerializable::contentsChanged() { deliver(nullptr); }

void FWSerializable::reportChange(FWChange::Kind kind, FWSerializable* other) {
    if (observers_.empty()) return;
    const FWChange change{kind, this, id_, other, other ? other->id_ : 0};
    deliver(&change);
}

void FWSerializable::reportChange(FWChange::Kind kind, qint64 otherId) {
    if (observers_.empty()) return;
    const FWChange change{kind, this, id_, nullptr, otherId};
    deliver(&change);
}

void FWSerializable::deliver(const FWChange* change) {
    // Off the GUI thread (the control loop): observers hear of it later, there.
    if (FWDeferredChanges* deferred = FWDeferredChanges::current()) {
        deferred->add(this);
        return;
    }
    if (observers_.empty()) return;
    // Copy: an observer may unregister itself (or others) while notified.
    // The usual handful of observers is copied onto the stack.
    std::array<FWSerializableObserver*, 8> local{};
    std::vector<FWSerializableObserver*> heap;
    FWSerializableObserver* const* watchers = local.data();
    const std::size_t count = observers_.size();
    if (count <= local.size()) {
        std::copy(observers_.begin(), observers_.end(), local.begin());
    } else {
        heap = observers_;
        watchers = heap.data();
    }
    for (std::size_t i = 0; i < count; ++i) {
        FWSerializableObserver* o = watchers[i];
        if (std::find(observers_.begin(), observers_.end(), o) == observers_.end()) continue;
        if (change)
            o->changeReported(*change);
        else
            o->serializableChanged(this);
    }
}

const char* FWChange::kindName(Kind kind) {
    switch (kind) {
    case FWChange::Kind::ChildAdded: return "ChildAdded";
    case FWChange::Kind::ChildRemoved: return "ChildRemoved";
    case FWChange::Kind::LinkChanged: return "LinkChanged";
    case FWChange::Kind::DataChanged: return "DataChanged";
    case FWChange::Kind::ParameterChanged: return "ParameterChanged";
    }
    return "?";
}
