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
// tens of microseconds), then by blocking.
class ThreadPool {
public:
    explicit ThreadPool(int threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }

    // Calls job(t) for t = 0 .. size()-1 (t = 0 on the calling thread) and
    // returns when all have finished. The first exception thrown by a job
    // is rethrown here.
    void run(const std::function<void(int)>& job);

private:
    void workerLoop(int index);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(int)>* job_ = nullptr;
    std::atomic<unsigned long> generation_{0};
    std::atomic<int> pending_{0};
    std::atomic<bool> stop_{false};
    std::exception_ptr error_;
};
