#include "factorgraph/engine/ThreadPool.h"

#include <chrono>

namespace {

// A waiting thread first polls with the pause instruction only, then
// polls and yields, then blocks on the condition variable. On a quiet
// machine the other thread is running and done within microseconds; a
// sched_yield is a system call (over a microsecond on this project's
// virtual machines) that delays noticing it by about that much, so it
// starts only after kPausePhase. Yielding at all matters when the machine
// is oversubscribed and the thread waited for may need this core.
constexpr std::chrono::microseconds kPausePhase{5};
constexpr std::chrono::microseconds kSpin{200};

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

template <class Ready>
bool spinUntil(Ready ready) {
    const auto t0 = std::chrono::steady_clock::now();
    bool yielding = false;
    for (unsigned i = 1;; ++i) {
        if (ready()) return true;
        if (yielding)
            std::this_thread::yield();
        else
            cpuRelax();
        // Reading the clock costs tens of ns: while pausing only every 128 polls.
        if (yielding || (i & 127) == 0) {
            const auto waited = std::chrono::steady_clock::now() - t0;
            if (waited > kSpin) return false;
            yielding = waited > kPausePhase;
        }
    }
}

}  // namespace

ThreadPool::ThreadPool(int threads) : errors_(static_cast<std::size_t>(threads > 1 ? threads : 1)) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_.store(true);
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::run(const std::function<void(int)>& job) {
    if (workers_.empty()) {
        job(0);
        return;
    }
    job_ = &job;
    pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    // Sequentially consistent, as the sleeping-worker count below: either a
    // worker that is about to sleep sees the new generation, or we see that
    // it sleeps and wake it (the lock closes the gap before its wait).
    generation_.fetch_add(1);
    if (sleepingWorkers_.load() > 0) {
        { std::lock_guard<std::mutex> lock(mutex_); }
        wake_.notify_all();
    }
    try {
        job(0);
    } catch (...) {
        errors_[0] = std::current_exception();
    }
    auto finished = [this] { return pending_.load(std::memory_order_acquire) == 0; };
    if (!spinUntil(finished)) {
        std::unique_lock<std::mutex> lock(mutex_);
        callerSleeping_.store(true);
        done_.wait(lock, finished);
        callerSleeping_.store(false);
    }
    job_ = nullptr;
    for (std::exception_ptr& e : errors_) {
        if (!e) continue;
        const std::exception_ptr first = e;
        for (std::exception_ptr& x : errors_) x = nullptr;
        std::rethrow_exception(first);
    }
}

void ThreadPool::workerLoop(int index) {
    unsigned long seen = 0;
    for (;;) {
        auto ready = [&] { return stop_.load() || generation_.load() != seen; };
        if (!spinUntil(ready)) {
            std::unique_lock<std::mutex> lock(mutex_);
            sleepingWorkers_.fetch_add(1);
            wake_.wait(lock, ready);
            sleepingWorkers_.fetch_sub(1);
        }
        if (stop_.load()) return;
        seen = generation_.load();
        // job_ was written before the generation was bumped and is reset
        // only after every worker has reported back.
        try {
            (*job_)(index);
        } catch (...) {
            errors_[static_cast<std::size_t>(index)] = std::current_exception();
        }
        // The caller reads errors_ after it has seen the count reach zero.
        if (pending_.fetch_sub(1) == 1 && callerSleeping_.load()) {
            { std::lock_guard<std::mutex> lock(mutex_); }
            done_.notify_one();
        }
    }
}
