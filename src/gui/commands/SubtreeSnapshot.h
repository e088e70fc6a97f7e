#pragma once

#include <QByteArray>
#include <QDomDocument>
#include <QString>

#include <cstddef>
#include <map>
#include <vector>

class FWSerializable;

// A deleted object kept for undo: the object and everything below it, with
// their ids, parameters (as the XML file would hold them), bulk data (as the
// .data file would) and the links other objects had to them. restore()
// recreates the subtree through the factory, exactly as loading a setup
// would, so an undone deletion gives back the same ids and the same data.
class SubtreeSnapshot {
public:
    SubtreeSnapshot() = default;
    // Call before deleting `object`.
    static SubtreeSnapshot capture(FWSerializable* object);

    bool isEmpty() const { return document_.isNull(); }
    qint64 id() const { return id_; }
    qint64 parentId() const { return parentId_; }
    // The object's position among its parent's children when captured.
    std::size_t indexInParent() const { return indexInParent_; }

    // Recreates the subtree under `parent`, at its old position among the
    // children, and relinks incoming links. Throws FWError when something
    // can no longer be restored. (Restoring several siblings: restore them
    // all, then put each back with FWSerializable::moveChild in increasing
    // indexInParent order.)
    FWSerializable* restore(FWSerializable* parent) const;
    // Recreates several subtrees under `parent`, appended after its
    // children in the given order, as one step: every object exists before
    // any link is resolved, so the subtrees may refer to each other (pasted
    // factors to pasted variables). All or nothing: throws FWError and
    // leaves the parent as it was.
    static std::vector<FWSerializable*> restoreAppended(const std::vector<SubtreeSnapshot>& snapshots,
                                                        FWSerializable* parent);

private:
    struct IncomingLink {
        qint64 ownerId;
        QString linkName;
        qint64 targetId;
    };

    void loadData(FWSerializable* object) const;
    void relinkIncoming(FWSerializable* root) const;

    QDomDocument document_;
    std::map<qint64, QByteArray> data_;  // serializeData payload by id
    std::vector<IncomingLink> incoming_;
    qint64 id_ = 0;
    qint64 parentId_ = 0;
    std::size_t indexInParent_ = 0;
};
