#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

// A fixed set of worker threads that run one job per thread index and wait
// for all of them (fork/join). Used by the parallel (flooding) BP schedule:
// the work split is fixed per call, so results do not depend on timing.
// Hand-over and completion are first awaited by a short spin (BP sweeps on
// small graphs take well under a millisecond, a condition-variable wake-up
// tens of microseconds), then by blocking. The spinning hand-over uses
// atomics only; the mutex and condition variables are touched only when a
// thread has actually gone to sleep.
class ThreadPool {
public:
    explicit ThreadPool(int threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }

    // Calls job(t) for t = 0 .. size()-1 (t = 0 on the calling thread) and
    // returns when all have finished. If jobs throw, the exception of the
    // lowest thread index is rethrown here (the others are dropped).
    void run(const std::function<void(int)>& job);

private:
    void workerLoop(int index);

    std::vector<std::thread> workers_;
    std::vector<std::exception_ptr> errors_;  // per thread, written before it reports done
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(int)>* job_ = nullptr;
    // Written by the caller, polled by the workers (own cache line, so that
    // the workers' completion count does not share it).
    alignas(64) std::atomic<unsigned long> generation_{0};
    std::atomic<bool> stop_{false};
    std::atomic<int> sleepingWorkers_{0};
    alignas(64) std::atomic<int> pending_{0};
    std::atomic<bool> callerSleeping_{false};
};
