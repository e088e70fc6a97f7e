#pragma once

#include "framework/FWChange.h"
#include "framework/FWSerializableObserver.h"

#include <QHash>
#include <QList>
#include <QObject>
#include <QSet>
#include <QTimer>

#include <vector>

class FWSerializable;

// Turns a storm of change notifications into at most one delivery per
// interval (about 30 Hz). A training run may change a factor 10^4 times a
// second; the views only need to repaint what a person can see, so each
// change just sets a dirty flag and the timer delivers the set of changed
// objects once.
//
// Typed changes (FWSerializable::reportChange) are kept in order between
// deliveries and handed over with the delivery (changes()), so a view can
// update only what changed. A plain contentsChanged() of a watched object
// is listed in untyped(). When more than maxTypedChanges pile up, the list
// is dropped and the delivery says everything() changed instead.
class ChangeCoalescer : public QObject, public FWSerializableObserver {
    Q_OBJECT
public:
    static constexpr int intervalMs = 33;
    static constexpr std::size_t maxTypedChanges = 4096;

    // What one delivery carries.
    struct Batch {
        // Every object that changed, typed or not; all still alive.
        QList<FWSerializable*> objects;
        // The typed changes in the order they happened (empty when
        // `everything` is set). `object` is alive; `other` may not be.
        std::vector<FWChange> changes;
        // Objects that changed without saying what.
        QList<FWSerializable*> untyped;
        // Too many changes to list: treat everything as changed.
        bool everything = false;
    };

    explicit ChangeCoalescer(QObject* parent = nullptr);
    ~ChangeCoalescer() override;

    void watch(FWSerializable* object);
    void unwatch(FWSerializable* object);
    void unwatchAll();
    bool isWatching(FWSerializable* object) const { return watched_.contains(object); }

    // Delivers pending changes now (used after an undo command so that
    // gestures see their effect at once).
    void flush();
    int deliveries() const { return deliveries_; }
    bool hasPending() const { return !pending_.isEmpty(); }

    void serializableChanged(FWSerializable* serializable) override;
    void changeReported(const FWChange& change) override;
    void serializableDestroyed(FWSerializable* serializable) override;

signals:
    // The objects that changed since the last delivery; all still alive.
    void changed(const QList<FWSerializable*>& objects);
    // The same delivery with what changed; sent right after changed().
    void delivered(const ChangeCoalescer::Batch& batch);
    // Sent at once (not coalesced): the pointer must not be used any more.
    void watchedDestroyed(FWSerializable* object);

private:
    void arm();
    // Drops what an object that is no longer watched had pending.
    void forget(FWSerializable* object);

    QSet<FWSerializable*> watched_;
    QSet<FWSerializable*> pending_;
    QSet<FWSerializable*> untyped_;
    std::vector<FWChange> changes_;
    // How many entries of changes_ each object reports, so that a
    // destroyed object's entries are only searched for when there are some.
    QHash<FWSerializable*, int> changesBy_;
    bool overflow_ = false;
    QTimer timer_;
    int deliveries_ = 0;
};
