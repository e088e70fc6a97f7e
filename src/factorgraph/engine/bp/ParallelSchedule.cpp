#include "factorgraph/engine/ThreadPool.h"
#include "factorgraph/engine/bp/BPCore.h"
#include "factorgraph/engine/bp/LoopySchedule.h"

#include <algorithm>
#include <exception>
#include <functional>

using namespace bp;

namespace {

// Per thread the first error of its chunk in one pass; the chunks are in
// model order, so the lowest thread's error is the one a single thread
// would have met first.
void rethrowFirst(const std::vector<std::exception_ptr>& errors) {
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

// Flooding: every new factor->variable message from the previous sweep's
// messages (into a second buffer, swapped in after the sweep). With
// threads each worker takes a fixed chunk of factors; results do not
// depend on the thread count.
class ParallelSchedule : public SweepSchedule {
public:
    int threads(const BPOptions& o) const override { return o.threads; }
    bool needsParallelBuffers() const override { return true; }
    void run(BPCore& core, InferenceResult& result) override {
        if (core.pool())
            runPooled(core, result);
        else
            SweepSchedule::run(core, result);
    }

protected:
    void sweep(BPCore& core) override {
        core.updateFactorsParallel(core.work(0), 0, core.graph().factorCount());
        core.swapParallelBuffers();
    }

private:
    static void runPooled(BPCore& core, InferenceResult& result);
};

}  // namespace

// The sweep loop with fewer fork/joins. SweepSchedule::run makes three passes
// per sweep, which with threads are three hand-overs to the pool: factor
// messages (reading v2f_), variables (f2v_ -> v2f_ and variable beliefs),
// factor beliefs (reading v2f_). On grids a pass takes only tens of
// microseconds, so each hand-over and each wait for the slower thread
// shows. The factor beliefs of sweep k and the factor messages of sweep
// k + 1 read the same v2f_ and write different buffers, so one pass does both, block by
// block (a block's messages and tables are still in cache for the second
// half). Whether sweep k converged is known only after that pass: if it
// did, the new messages in f2vNew_ are dropped (not swapped in) and so are
// any errors they raised, which leaves results, iteration counts, final
// messages and thrown errors as in the unthreaded loop.
void ParallelSchedule::runPooled(BPCore& core, InferenceResult& result) {
    const BPOptions& options = core.options();
    ThreadPool& pool = *core.pool();
    const int threads = pool.size();
    std::vector<std::exception_ptr> beliefError(us(threads)), updateError(us(threads));
    // Errors of the variable pass go through ThreadPool::run (lowest thread first).
    auto variables = [&core](int t) { core.updateVariableChunk(t); };
    bool update = true;  // whether the pass also computes the next sweep's messages
    constexpr int kBlock = 256;  // factors: a block's data stays in cache between the two halves
    auto factors = [&](int t) {
        BPCore::Work& w = core.work(t);
        double m = core.threadDiff(t);
        bool updating = update;
        const int end = core.factorChunkEnd(t);
        for (int b = core.factorChunkBegin(t); b < end; b += kBlock) {
            const int e = std::min(end, b + kBlock);
            if (options.factorBeliefs) {
                try {
                    for (int f = b; f < e; ++f) m = std::max(m, core.updateFactorBeliefAny(f, w));
                } catch (...) {
                    beliefError[us(t)] = std::current_exception();
                    return;
                }
            }
            if (updating) {
                try {
                    core.updateFactorsParallel(w, b, e);
                } catch (...) {
                    // Matters only if this sweep does not converge; the
                    // beliefs of the remaining blocks are still needed.
                    updateError[us(t)] = std::current_exception();
                    updating = false;
                }
            }
        }
        core.threadDiff(t) = m;
    };
    const std::function<void(int)> variablesJob = variables, factorsJob = factors;
    // Beliefs of the initial messages (as libDAI; their change is not
    // tested) together with the first sweep's messages.
    core.setSweepsDone(0);
    pool.run(variablesJob);
    pool.run(factorsJob);
    rethrowFirst(beliefError);
    rethrowFirst(updateError);
    core.swapParallelBuffers();
    result.converged = false;
    double diff = 0.0;
    int it = 1;  // sweeps whose messages are in f2v_
    for (;;) {
        pool.run(variablesJob);
        const bool last = it >= options.maxIterations;
        if (!options.factorBeliefs) {
            // The stopping rule is known already: nothing to drop.
            diff = core.largestThreadDiff();
            const bool goOn = !options.onSweep || options.onSweep(it, diff);
            if (diff <= options.tolerance) {
                result.converged = true;
                break;
            }
            if (last) break;
            if (!goOn) {
                result.stopped = true;
                break;
            }
        }
        update = !last;
        core.setSweepsDone(it);
        pool.run(factorsJob);
        rethrowFirst(beliefError);
        diff = core.largestThreadDiff();
        const bool goOn = !options.factorBeliefs || !options.onSweep || options.onSweep(it, diff);
        if (diff <= options.tolerance) {
            result.converged = true;
            break;
        }
        if (last) break;
        if (!goOn) {  // as convergence: the next sweep's messages are dropped
            result.stopped = true;
            break;
        }
        rethrowFirst(updateError);
        core.swapParallelBuffers();
        ++it;
    }
    result.iterations = it;
    result.maxDiff = diff;
}

std::unique_ptr<LoopySchedule> makeParallelSchedule() { return std::make_unique<ParallelSchedule>(); }
