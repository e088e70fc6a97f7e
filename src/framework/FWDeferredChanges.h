#pragma once

#include <mutex>
#include <vector>

class FWSerializable;

// Change notifications of objects that a thread other than the GUI thread
// drives (the control loop): observers are views that live on the GUI
// thread, so while a Scope is active on a thread, contentsChanged() there
// does not call observers but records the object here; the GUI thread
// later takes the objects and notifies for them (FWSerializable::
// contentsChanged on its own thread). The objects must outlive the
// deferral: the driving job keeps them busy, so the editor cannot delete
// them meanwhile.
class FWDeferredChanges {
public:
    // Defers this thread's notifications into `changes` for its lifetime.
    class Scope {
    public:
        explicit Scope(FWDeferredChanges& changes);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        FWDeferredChanges* previous_;
    };

    // Called by FWSerializable::contentsChanged: the deferral of this
    // thread, or nullptr.
    static FWDeferredChanges* current();

    void add(FWSerializable* object);
    // The objects changed since the last call, each once, in first-change order.
    std::vector<FWSerializable*> take();

private:
    std::mutex mutex_;
    std::vector<FWSerializable*> changed_;
};

// The lock a thread that drives model objects outside the GUI thread holds
// while it changes them. GUI code that reads such objects while the job
// runs takes it without waiting (try_lock) and tries again later, so the
// GUI thread never blocks on a step: ChangeCoalescer does so for every view.
namespace FWModelLock {
std::mutex& mutex();
}
