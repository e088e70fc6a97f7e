#pragma once

#include "framework/FWError.h"
#include "framework/FWRoot.h"

#include <pybind11/pybind11.h>

#include <QString>

#include <memory>

// How Python holds the C++ objects. A setup (its FWRoot and every object
// below it) belongs to one SetupHandle, which Python shares; a Python
// object for a node, trainer, ... is an ObjectHandle: the shared setup plus
// the object's address and id. The tree owns the object, so every use
// checks that it is still alive and still in that setup; a deleted or
// moved-out object raises fgcontrol.Error instead of crashing.
struct SetupHandle {
    std::unique_ptr<FWRoot> root;
    QString path;  // the .xml last loaded or saved; empty for a new setup
    // Set while a long operation runs on this setup with the GIL released;
    // read and written only with the GIL held, so a plain bool suffices.
    bool busy = false;
    std::string busyWith;

    // Throws FWError when a long operation is running on the setup.
    void checkIdle() const;
};

using SetupPtr = std::shared_ptr<SetupHandle>;

class ObjectHandle {
public:
    ObjectHandle(SetupPtr setup, FWSerializable* object);
    virtual ~ObjectHandle() = default;

    // The object, after checking it is alive, in this setup, and the
    // setup idle; throws FWError otherwise.
    FWSerializable& object() const;
    // The object as the type the handle was made for (see wrap()).
    template <class T>
    T& as() const {
        return static_cast<T&>(object());
    }
    const SetupPtr& setup() const { return setup_; }
    qint64 id() const { return id_; }
    bool refersTo(const FWSerializable* object) const { return object_ == object; }

private:
    SetupPtr setup_;
    FWSerializable* object_;
    qint64 id_;
};

// One Python class per kind of object the module has methods for; each is
// an ObjectHandle made by wrap() only for an object of that kind.
class GraphHandle : public ObjectHandle {
    using ObjectHandle::ObjectHandle;
};
class VariableHandle : public ObjectHandle {
    using ObjectHandle::ObjectHandle;
};
class FactorHandle : public ObjectHandle {
    using ObjectHandle::ObjectHandle;
};
class TrainerHandle : public ObjectHandle {
    using ObjectHandle::ObjectHandle;
};
class DataModelHandle : public ObjectHandle {
    using ObjectHandle::ObjectHandle;
};
class PendulumHandle : public DataModelHandle {
    using DataModelHandle::DataModelHandle;
};
class ExperimentHandle : public ObjectHandle {
    using ObjectHandle::ObjectHandle;
};

// The Python object for `object` (None for null), of the most specific
// class above.
pybind11::object wrap(const SetupPtr& setup, FWSerializable* object);

// Marks a setup busy for the lifetime of the scope (construct it with the
// GIL held, before releasing it). Throws FWError when it already is.
class BusyScope {
public:
    BusyScope(SetupHandle& setup, const std::string& what);
    ~BusyScope();
    BusyScope(const BusyScope&) = delete;
    BusyScope& operator=(const BusyScope&) = delete;

private:
    SetupHandle& setup_;
};
