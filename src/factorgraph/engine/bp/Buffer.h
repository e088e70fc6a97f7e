#pragma once

#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace bp {
// An allocator whose value-less construct leaves doubles uninitialised, so
// that vector::resize does not zero-fill: the big message and belief
// buffers are first written by the worker threads that use them
// (BPCore::resetMessages, BetheFreeEnergy), which then take the page faults
// side by side instead of the calling thread taking all of them in turn.
template <class T>
struct NoZeroFillAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = NoZeroFillAllocator<U>;
    };
    NoZeroFillAllocator() = default;
    template <class U>
    NoZeroFillAllocator(const NoZeroFillAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
using Buffer = std::vector<double, NoZeroFillAllocator<double>>;
}  // namespace bp
