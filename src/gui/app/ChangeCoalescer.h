#pragma once

#include "framework/FWSerializableObserver.h"

#include <QList>
#include <QObject>
#include <QSet>
#include <QTimer>


class FWSerializable;

// Turns a storm of contentsChanged() calls into at most one delivery per
// interval (about 30 Hz). A training run may change a factor 10^4 times a
// second; the views only need to repaint what a person can see, so each
// change just sets a dirty flag and the timer delivers the set of changed
// objects once.
class ChangeCoalescer : public QObject, public FWSerializableObserver {
    Q_OBJECT
public:
    static constexpr int intervalMs = 33;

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

    void serializableChanged(FWSerializable* serializable) override;
    void serializableDestroyed(FWSerializable* serializable) override;

signals:
    // The objects that changed since the last delivery; all still alive.
    void changed(const QList<FWSerializable*>& objects);
    // Sent at once (not coalesced): the pointer must not be used any more.
    void watchedDestroyed(FWSerializable* object);

private:
    QSet<FWSerializable*> watched_;
    QSet<FWSerializable*> pending_;
    QTimer timer_;
    int deliveries_ = 0;
};
