#include "gui/commands/SubtreeSnapshot.h"

#include "framework/ExtendedConnectorClass.h"
#include "framework/FWBinaryArchive.h"
#include "framework/FWError.h"
#include "framework/FWQDomLoadingArchive.h"
#include "framework/FWQDomSavingArchive.h"
#include "framework/FWSerializable.h"
#include "framework/FWSerializableFactory.h"

#include <set>

namespace {
const char snapshotName[] = "(undo snapshot)";

void saveElement(QDomDocument& doc, QDomNode parentNode, FWSerializable* object, std::map<qint64, QByteArray>& data,
                 std::set<qint64>& ids) {
    QDomElement e = doc.createElement(QStringLiteral("object"));
    e.setAttribute(QStringLiteral("type"), object->getType());
    e.setAttribute(QStringLiteral("name"), object->name());
    e.setAttribute(QStringLiteral("id"), QString::number(object->id()));
    parentNode.appendChild(e);
    FWQDomSavingArchive parameters(doc, e);
    object->serializeParameters(parameters);
    FWBinarySavingArchive bulk;
    object->serializeData(bulk);
    data[object->id()] = bulk.payload();
    ids.insert(object->id());
    for (FWSerializable* child : object->children()) saveElement(doc, e, child, data, ids);
}

FWSerializable* createElement(const QDomElement& e, FWSerializable* parent) {
    const QString type = e.attribute(QStringLiteral("type"));
    const qint64 id = e.attribute(QStringLiteral("id")).toLongLong();
    FWSerializable* object = FWSerializableFactory::instance().create(type, e.attribute(QStringLiteral("name")), parent);
    if (!object) throw FWError("cannot recreate an object of type " + type.toStdString());
    object->setId(id);
    FWQDomLoadingArchive archive(e, snapshotName, id, type);
    object->serializeParameters(archive);
    for (QDomElement child = e.firstChildElement(QStringLiteral("object")); !child.isNull();
         child = child.nextSiblingElement(QStringLiteral("object")))
        createElement(child, object);
    return object;
}
}  // namespace

SubtreeSnapshot SubtreeSnapshot::capture(FWSerializable* object) {
    SubtreeSnapshot snapshot;
    // A named document: a default-constructed QDomDocument is null and
    // silently drops every appended node.
    snapshot.document_ = QDomDocument(QStringLiteral("fgcontrol-undo-snapshot"));
    snapshot.id_ = object->id();
    snapshot.parentId_ = object->parent() ? object->parent()->id() : 0;
    if (object->parent()) snapshot.indexInParent_ = static_cast<std::size_t>(object->parent()->indexOfChild(object));
    std::set<qint64> ids;
    saveElement(snapshot.document_, snapshot.document_, object, snapshot.data_, ids);
    // Links from objects outside the subtree are nulled by the deletion;
    // remember them so that undo puts them back.
    object->root()->forEachDescendant([&](FWSerializable* other) {
        if (ids.count(other->id())) return;
        auto* owner = dynamic_cast<ExtendedConnectorClass*>(other);
        if (!owner) return;
        for (const ExtendedConnectorClass::ConnectedSerializable& link : owner->connectedSerializables()) {
            FWSerializable* target = link.get();
            if (target && ids.count(target->id())) snapshot.incoming_.push_back({other->id(), link.name, target->id()});
        }
    });
    return snapshot;
}

void SubtreeSnapshot::loadData(FWSerializable* object) const {
    object->forEachDescendant([this](FWSerializable* o) {
        auto it = data_.find(o->id());
        if (it == data_.end()) return;
        FWBinaryLoadingArchive archive(it->second, snapshotName, 0, o->id(), o->getType());
        o->serializeData(archive);
    });
}

void SubtreeSnapshot::relinkIncoming(FWSerializable* root) const {
    for (const IncomingLink& link : incoming_) {
        auto* owner = dynamic_cast<ExtendedConnectorClass*>(root->findById(link.ownerId));
        FWSerializable* target = root->findById(link.targetId);
        if (owner && target) owner->setConnectedSerializable(link.linkName, target);
    }
}

FWSerializable* SubtreeSnapshot::restore(FWSerializable* parent) const {
    const QDomElement top = document_.firstChildElement(QStringLiteral("object"));
    FWSerializable* object = createElement(top, parent);
    if (parent) parent->moveChild(object, indexInParent_);
    try {
        object->forEachDescendant([](FWSerializable* o) { o->establishConnections(); });
        loadData(object);
    } catch (...) {
        delete object;
        throw;
    }
    relinkIncoming(object->root());
    object->forEachDescendant([](FWSerializable* o) { o->contentsChanged(); });
    return object;
}

std::vector<FWSerializable*> SubtreeSnapshot::restoreAppended(const std::vector<SubtreeSnapshot>& snapshots,
                                                              FWSerializable* parent) {
    std::vector<FWSerializable*> made;
    try {
        for (const SubtreeSnapshot& s : snapshots)
            made.push_back(createElement(s.document_.firstChildElement(QStringLiteral("object")), parent));
        for (FWSerializable* object : made)
            object->forEachDescendant([](FWSerializable* o) { o->establishConnections(); });
        for (std::size_t i = 0; i < made.size(); ++i) snapshots[i].loadData(made[i]);
    } catch (...) {
        // Latest first: nothing made here outlives what it points to.
        for (auto it = made.rbegin(); it != made.rend(); ++it) delete *it;
        throw;
    }
    for (const SubtreeSnapshot& s : snapshots) s.relinkIncoming(parent->root());
    for (FWSerializable* object : made) object->forEachDescendant([](FWSerializable* o) { o->contentsChanged(); });
    return made;
}
