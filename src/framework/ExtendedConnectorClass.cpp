#include "framework/ExtendedConnectorClass.h"

#include "framework/FWError.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <mutex>
#include <unordered_set>

REGISTER_ABSTRACT_SERIALIZABLE(FWConnectorClass, FWSerializable)
REGISTER_ABSTRACT_SERIALIZABLE(ExtendedConnectorClass, FWConnectorClass)

namespace {
// Every live ExtendedConnectorClass, so that a deleted object can be unlinked
// even when a link was set by plain pointer assignment (as Listing 2.2 allows).
struct LinkOwners {
    std::mutex mutex;
    std::unordered_set<ExtendedConnectorClass*> owners;
};
LinkOwners& linkOwners() {
    static LinkOwners registry;
    return registry;
}
}  // namespace

ExtendedConnectorClass::ExtendedConnectorClass(const QString& name, FWSerializable* parent)
    : FWConnectorClass(name, parent) {
    std::lock_guard<std::mutex> lock(linkOwners().mutex);
    linkOwners().owners.insert(this);
}

ExtendedConnectorClass::~ExtendedConnectorClass() {
    std::lock_guard<std::mutex> lock(linkOwners().mutex);
    linkOwners().owners.erase(this);
}

void ExtendedConnectorClass::nullLinksIntoSubtree(FWSerializable* top) {
    std::unordered_set<const FWSerializable*> doomed;
    std::vector<const FWSerializable*> pending{top};
    while (!pending.empty()) {
        const FWSerializable* object = pending.back();
        pending.pop_back();
        doomed.insert(object);
        pending.insert(pending.end(), object->children().begin(), object->children().end());
    }
    std::vector<ExtendedConnectorClass*> changed;
    {
        std::lock_guard<std::mutex> lock(linkOwners().mutex);
        for (ExtendedConnectorClass* owner : linkOwners().owners) {
            bool hit = false;
            for (ConnectedSerializable& link : owner->links_) {
                FWSerializable* target = link.get();
                if (target && doomed.count(target)) {
                    link.set(nullptr);
                    hit = true;
                }
            }
            // Owners that go too need no notification.
            if (hit && !doomed.count(owner)) changed.push_back(owner);
        }
    }
    for (ExtendedConnectorClass* owner : changed) owner->reportChange(FWChange::Kind::LinkChanged);
}

ExtendedConnectorClass::ConnectedSerializable* ExtendedConnectorClass::findLink(const QString& name) {
    for (ConnectedSerializable& link : links_)
        if (link.name == name) return &link;
    return nullptr;
}

void ExtendedConnectorClass::setConnectedSerializable(const QString& linkName, FWSerializable* target) {
    ConnectedSerializable* link = findLink(linkName);
    FWError::Location where = errorLocation(linkName.toStdString());
    if (!link) throw FWError("no such link", where);
    if (target && !target->inherits(link->type))
        throw FWError("cannot link to a " + target->getType().toStdString() + ", a " + link->type.toStdString() +
                          " is required",
                      where);
    link->set(target);
    link->reference.set(target);
    reportChange(FWChange::Kind::LinkChanged, target);
}

std::vector<FWSerializable*> ExtendedConnectorClass::candidatesFor(const QString& linkName) {
    ConnectedSerializable* link = findLink(linkName);
    if (!link) return {};
    std::vector<FWSerializable*> found = root()->findByType(link->type);
    found.erase(std::remove(found.begin(), found.end(), static_cast<FWSerializable*>(this)), found.end());
    return found;
}

void ExtendedConnectorClass::synchronizeLink(FWParameterSynchronizationInterface& archive, const void* address) {
    auto it = std::find_if(links_.begin(), links_.end(),
                           [address](const ConnectedSerializable& l) { return l.address == address; });
    if (it == links_.end()) return;  // not declared: nothing to synchronise
    if (archive.isSaving()) it->reference.set(it->get());
    archive.synchronize(it->name, it->reference);
    // A loading archive leaves a pending id; establishConnections relinks it.
    // The tree archive (properties window) may also set a pointer directly.
    if (archive.isLoading() && it->reference.pendingId() == 0) it->set(it->reference.target());
}

void ExtendedConnectorClass::establishConnections() {
    FWConnectorClass::establishConnections();
    for (ConnectedSerializable& link : links_) {
        if (link.reference.pendingId() == 0) continue;
        FWSerializable* target = link.reference.resolve(root(), link.type, this, link.name);
        if (!link.set(target)) {
            FWError::Location where = errorLocation(link.name.toStdString());
            throw FWError("target " + std::to_string(target->id()) + " has the wrong class", where);
        }
    }
}
