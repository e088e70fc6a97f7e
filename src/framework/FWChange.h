#pragma once

#include <QtGlobal>

class FWSerializable;

// What kind of change an object reports (FWSerializable::reportChange).
// A plain contentsChanged() says only "something changed"; a typed change
// also says what, so that a view can update the part it shows instead of
// rescanning everything.
struct FWChange {
    enum class Kind {
        ChildAdded,        // `other` was attached to `object`
        ChildRemoved,      // `other` was detached from (or deleted under) `object`
        LinkChanged,       // a connection or link of `object` to `other` was made or broken
        DataChanged,       // bulk data of `object` changed: a factor's table, a graph's results
        ParameterChanged,  // a parameter of `object` (name, position, a property) changed
    };

    Kind kind;
    // The object that reports the change; valid while it is notified.
    FWSerializable* object;
    qint64 objectId;
    // The child or the linked object, or 0 when there is none or several
    // ("some link of this object changed"). `other` may be gone by the
    // time a delayed consumer looks at the change: check it with
    // FWSerializable::isAlive, or go by otherId.
    FWSerializable* other;
    qint64 otherId;

    // "ChildAdded", ... (for messages and tests).
    static const char* kindName(Kind kind);
};
