#pragma once

#include "framework/FWError.h"
#include "framework/FWSerializableObserver.h"

#include <QString>
#include <QtGlobal>

#include <functional>
#include <vector>

class FWParameterSynchronizationInterface;
class FWSerializableReference;

// The base class of every object of a setup (§2.4.2). An object has a type
// (its registered class name), a user-visible name, an id that stays the same
// across saves and loads, one parent and any number of children. A parent
// owns its children: deleting it deletes them.
class FWSerializable {
public:
    explicit FWSerializable(const QString& name = QString(), FWSerializable* parent = nullptr);
    virtual ~FWSerializable();

    FWSerializable(const FWSerializable&) = delete;
    FWSerializable& operator=(const FWSerializable&) = delete;

    /// @name What subclasses reimplement (Table 2.1)
    /// @{
    // The registered class name; must equal the name given to REGISTER_SERIALIZABLE.
    virtual QString getType() const = 0;
    // Structural parameters: XML file and properties window. Call the base
    // class first, then open a section named after your class.
    virtual void serializeParameters(FWParameterSynchronizationInterface& archive);
    // Bulk data: the binary .data file.
    virtual void serializeData(FWParameterSynchronizationInterface& archive);
    // Called after every object of a loaded setup exists: resolve references.
    // Throws FWError when a reference cannot be resolved.
    virtual void establishConnections();
    // May this object live under `parent`? Loaders refuse a file that puts
    // it elsewhere (a variable outside a graph, a graph inside a node).
    virtual bool acceptsParent(const FWSerializable& parent) const {
        (void)parent;
        return true;
    }
    /// @}

    /// @name Identity
    /// @{
    qint64 id() const { return id_; }
    // Only loaders call this; ids must stay unique within a setup. An
    // object that already has a parent reports itself to the parent's
    // observers as removed under the old id and added under the new one.
    void setId(qint64 id);
    // "object ID (TYPE), parameter 'NAME'" for an FWError about this object.
    FWErrorLocation errorLocation(const std::string& parameter = std::string()) const;

    // A link to this object that can be saved and restored (§2.4.2).
    FWSerializableReference createReference();
    const QString& name() const { return name_; }
    void setName(const QString& name);
    /// @}

    /// @name Tree
    /// @{
    FWSerializable* parent() const { return parent_; }
    const std::vector<FWSerializable*>& children() const { return children_; }
    // Moves this object under `newParent` (which takes ownership); nullptr detaches.
    void setParent(FWSerializable* newParent);
    // Detaches and returns the child; the caller owns it afterwards.
    FWSerializable* takeChild(FWSerializable* child);
    // Moves a child to position `index` among the children (the end if
    // index is past it); the others keep their order. Undo uses it to put
    // a re-created object back where it was.
    void moveChild(FWSerializable* child, std::size_t index);
    // The child's position, or -1 if it is not a child of this object.
    int indexOfChild(const FWSerializable* child) const;
    FWSerializable* root();
    const FWSerializable* root() const;

    // Searches this object and everything below it.
    FWSerializable* findById(qint64 id);
    FWSerializable* findByName(const QString& name);
    // Every object below (and including) this one whose class is `type` or derives from it.
    std::vector<FWSerializable*> findByType(const QString& type);
    void forEachDescendant(const std::function<void(FWSerializable*)>& visit);
    // Is this object's class `type` or a subclass of it (per the factory)?
    bool inherits(const QString& type) const;
    /// @}

    /// @name Change notification
    /// @{
    void addObserver(FWSerializableObserver* observer);
    void removeObserver(FWSerializableObserver* observer);
    // Tells every observer that this object changed (serializableChanged),
    // without saying what.
    void contentsChanged();
    // Tells every observer what changed (changeReported; observers that do
    // not override it get serializableChanged). `other` is the child or the
    // linked object, if any. Costs nothing beyond a size check when nobody
    // watches this object; never allocates for up to eight observers.
    void reportChange(FWChange::Kind kind, FWSerializable* other = nullptr);
    // The same with an id only, for a link whose target is already gone.
    void reportChange(FWChange::Kind kind, qint64 otherId);
    bool hasObservers() const { return !observers_.empty(); }
    /// @}

    // Ids handed to new objects start here (as in Fig. 2.4) and always stay
    // above every id loaded so far in this process.
    static constexpr qint64 firstId = 1000000;
    static void reserveIdsUpTo(qint64 id);
    // An id never handed out before in this process: for an object built
    // aside that is to join a tree which may already use its current id
    // (pasted nodes).
    static qint64 allocateId();

    // Whether `object` is a live FWSerializable (constructed and not yet
    // destroyed). References use it so that a link to a deleted object
    // reads as empty instead of dangling.
    static bool isAlive(const FWSerializable* object);

    // True while this object's destructor runs (its children are going too).
    bool isBeingDestroyed() const { return destroying_; }

    // The children that are a T (or derive from it), in order.
    template <class T>
    std::vector<T*> childrenOfType() const {
        std::vector<T*> typed;
        for (FWSerializable* c : children_)
            if (T* t = dynamic_cast<T*>(c)) typed.push_back(t);
        return typed;
    }

protected:
    // Called whenever a child is attached or detached. A child attaches in
    // its base-class constructor, when its own type is not known yet: use
    // this hook to invalidate caches, not to inspect the child.
    virtual void childrenChanged() {}

private:
    void deliver(const FWChange* change);
    void attachTo(FWSerializable* parent);
    void detachFromParent();

    QString name_;
    qint64 id_;
    FWSerializable* parent_ = nullptr;
    std::vector<FWSerializable*> children_;
    std::vector<FWSerializableObserver*> observers_;
    bool destroying_ = false;
};
