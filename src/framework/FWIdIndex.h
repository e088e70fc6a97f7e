#pragma once

#include <QtGlobal>

#include <unordered_map>

class FWSerializable;

// An id -> object table of one tree, in effect on this thread while it
// exists: FWSerializable::findById on that tree's root answers from it in
// constant time. Loaders hold one while they relink references and match
// .data blocks, which would otherwise search the tree once per link (time
// quadratic in the setup's size). The tree must not lose objects while the
// index exists.
class FWIdIndex {
public:
    explicit FWIdIndex(FWSerializable& root);
    ~FWIdIndex();
    FWIdIndex(const FWIdIndex&) = delete;
    FWIdIndex& operator=(const FWIdIndex&) = delete;

    // The index in effect for `root` on this thread, or nullptr.
    static const FWIdIndex* activeFor(const FWSerializable* root);
    FWSerializable* find(qint64 id) const;

private:
    FWSerializable* root_;
    std::unordered_map<qint64, FWSerializable*> objects_;
    FWIdIndex* outer_;
};
