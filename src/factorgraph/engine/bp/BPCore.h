#pragma once

#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/DiscreteModel.h"
#include "factorgraph/engine/bp/BPOptions.h"
#include "factorgraph/engine/bp/Buffer.h"

#include <cmath>
#include <memory>
#include <vector>

class ThreadPool;


// The message store and the update rules of belief propagation on a
// CompiledGraph (eqs. A.7 / A.8), shared by the schedules (LoopySchedule),
// the exact forest pass (ForestPass), the Bethe free energy and the MAP
// decoder. It owns the messages, the evidence, the beliefs, the per-thread
// scratch buffers and the thread pool; it decides nothing about the order
// of updates. Engine-internal: callers outside the engine use
// BeliefPropagation or the inference registry.
//
// Messages are normalised to sum 1 as they are computed. Graphs of many
// small factors (degree 1, and degree 2 with at most kSmallStates states
// per axis) take special paths (BPSmallFactors.cpp) that give the same
// results up to rounding (~1e-15); setSmallFactorPaths(false) switches
// them off (tests, benchmarks).
class BPCore {
public:
    static constexpr int kSmallStates = 8;

    // Per-thread scratch for the kernels.
    struct Work {
        std::vector<double> scratch;  // FactorKernels scratch
        std::vector<double> out;      // a factor's outgoing messages, axis after axis
        std::vector<double> norm;     // each outgoing message's normaliser (sum before normalising)
        std::vector<double> tmp;      // running products at a variable
        std::vector<double> belief;   // a factor belief
    };

    explicit BPCore(const CompiledGraph& graph);
    ~BPCore();
    BPCore(const BPCore&) = delete;
    BPCore& operator=(const BPCore&) = delete;

    const CompiledGraph& graph() const { return graph_; }
    const BPOptions& options() const { return options_; }
    void setOptions(const BPOptions& options) { options_ = options; }
    void setSmallFactorPaths(bool enabled) { smallPaths_ = enabled; }
    bool smallFactorPaths() const { return smallPaths_; }

    /// @name Preparing a run
    /// @{
    // Throws FWError for malformed evidence or evidence of probability zero.
    void setEvidence(const Evidence& evidence);
    // `threads` workers (a pool when > 1); `parallelBuffers`: the second
    // factor->variable buffer of the parallel schedule.
    void prepare(int threads, bool parallelBuffers);
    void resetMessages();
    /// @}

    /// @name Update rules
    /// @{
    // Incoming message for edge e formed on the fly from f2v (eq. A.7).
    // With wantLog, returns the log of its normaliser (including rescales).
    double formVariableToFactor(int e, bool wantLog);
    // New factor->variable messages of factor f from v2f into dst (damped
    // against old, which may equal dst); only axis onlyAxis when >= 0.
    void updateFactor(int f, Work& w, const double* old, double* dst, double damping, int onlyAxis);
    // Beliefs of every variable (and factor, with BPOptions::factorBeliefs)
    // from the current messages, threaded when there is a pool; also
    // recomputes every v2f message. Returns the largest belief change.
    double beliefsAll();
    // The variable beliefs alone, as beliefsAll() computes them (the same
    // bits), without the variable->factor messages; returns the largest
    // change. For schedules that form their inputs themselves.
    double variableBeliefsOnly();
    // Only the factor beliefs (threaded when there is a pool), whatever
    // BPOptions::factorBeliefs says: the end of a run whose stopping rule
    // did not need them every sweep.
    void factorBeliefsAll();
    // Normalises a variable's belief product into the belief store; the
    // largest change of an entry (the stopping rule's measure).
    double storeVariableBelief(int v, const double* product, int c);
    // One SEQFIX sweep: each factor in model order, its incoming messages
    // formed first, its outgoing messages applied at once.
    void sweepSequential();
    // New factor->variable messages of factors [begin, end) from v2f
    // (damped against f2v) into the second buffer.
    void updateFactorsParallel(Work& w, int begin, int end);
    // Swaps the second buffer in (the end of a parallel sweep).
    void swapParallelBuffers() { f2v_.swap(f2vNew_); }
    // Thread t's variables (messages to factors and beliefs); its largest
    // belief change goes to threadDiff(t).
    void updateVariableChunk(int t);
    double updateFactorBeliefAny(int f, Work& w);
    [[noreturn]] void zeroMessage(int f, int v) const;
    /// @}

    /// @name State
    /// @{
    // Sweeps finished before the current one: lets the small paths skip
    // constant unary messages.
    void setSweepsDone(int sweeps) { sweepsDone_ = sweeps; }
    ThreadPool* pool() const { return pool_.get(); }
    int threadCount() const { return static_cast<int>(work_.size()); }
    Work& work(int t) { return *work_[static_cast<std::size_t>(t)]; }
    int factorChunkBegin(int t) const { return factorChunk_[static_cast<std::size_t>(t)]; }
    int factorChunkEnd(int t) const { return factorChunk_[static_cast<std::size_t>(t) + 1]; }
    int variableChunkBegin(int t) const { return varChunk_[static_cast<std::size_t>(t)]; }
    int variableChunkEnd(int t) const { return varChunk_[static_cast<std::size_t>(t) + 1]; }
    double& threadDiff(int t) { return threadDiff_[static_cast<std::size_t>(t) * kDiffStride]; }
    double largestThreadDiff() const;

    double* f2v() { return f2v_.data(); }
    const double* f2v() const { return f2v_.data(); }
    const double* v2f() const { return v2f_.data(); }
    const double* evidence() const { return evidence_.data(); }
    const double* variableBeliefs() const { return varBelief_.data(); }
    const std::vector<std::size_t>& variableOffsets() const { return varOffset_; }
    std::size_t variableOffset(int v) const { return varOffset_[static_cast<std::size_t>(v)]; }
    MessageView factorToVariable(int edge) const;
    MessageView variableToFactor(int edge) const;
    MessageView variableBelief(int v) const;
    MessageView factorBelief(int f) const;
    /// @}

private:
    static constexpr std::size_t kDiffStride = 8;  // threadDiff_: a cache line per thread

    double updateVariable(int v, Work& w);
    double updateVariableBeliefOnly(int v, Work& w);
    double updateFactorBelief(int f, Work& w);
    // The belief of a generic factor before normalising, into dst (table
    // size); returns 1 / its sum. Throws for an all-zero belief (except
    // under a node type's own rule: then uniform).
    double unnormalisedFactorBelief(int f, Work& w, double* dst);
    // The normalised belief of factor f straight into the store (no change
    // computed); the values are those of updateFactorBelief.
    void writeFactorBelief(int f, Work& w);
    double updateVariableAny(int v, Work& w);
    // Small paths (BPSmallFactors.cpp); the bool ones return false when
    // they cannot be used for this factor or variable right now (then the
    // generic code runs).
    template <bool Max, bool Damp>
    void sweepSequentialSmall(Work& w);
    template <bool Max, bool Damp>
    void updateFactorsParallelSmall(Work& w, int begin, int end);
    template <bool Max, bool Damp>
    void factorSmall(int f, const double* in0, const double* in1, const double* old, double* dst);
    template <int C>
    bool formProductSmall(int e, double* out) const;
    template <int C>
    bool updateVariableSmall(int v, double& diff);

    const CompiledGraph& graph_;
    BPOptions options_;
    bp::Buffer f2v_, f2vNew_, v2f_;
    std::vector<double> evidence_;        // per variable state; 1 for unobserved
    std::vector<std::size_t> varOffset_;  // into evidence_ / varBelief_
    bp::Buffer varBelief_, factorBelief_;
    // Buffers allocated (not yet written) since the last resetMessages,
    // which first-touches them in the threads that use them.
    bool freshBeliefs_ = true, freshFactorBeliefs_ = false, freshParallelBuffer_ = false;
    std::vector<std::unique_ptr<Work>> work_;
    std::unique_ptr<ThreadPool> pool_;
    std::vector<int> factorChunk_, varChunk_;  // per thread [begin, end) boundaries
    int preparedThreads_ = 0;         // thread count the chunks and Work buffers were made for
    std::vector<double> threadDiff_;  // per thread (one cache line each): largest belief change
    // Small-factor paths: per factor its kind (generic / unary / small
    // pair); per variable its CSR slots' message offsets; per edge where its
    // variable's slots are and which one is the edge itself.
    struct EdgeInfo {
        int slotBegin = 0, slotCount = 0, self = 0, states = 0;
        std::size_t evOff = 0, msgOff = 0;
    };
    std::vector<unsigned char> kind_;
    std::vector<int> varSlotBegin_;     // variableCount + 1
    std::vector<std::size_t> slotOff_;  // message offset of each CSR slot
    std::vector<EdgeInfo> edgeInfo_;
    bool smallPaths_ = true;
    int sweepsDone_ = 0;
    bool evidenceSmallOk_ = true;  // no evidence entry so large that the fast products could lose range
};

// Helpers of the message arithmetic, shared by the BP files.
namespace bp {

// Running products of normalised messages are rescaled below this value
// so that high-degree variables cannot underflow; the log of each rescale
// is kept (it matters for the forest logZ).
constexpr double kRescaleBelow = 1e-150;

inline std::size_t us(int i) { return static_cast<std::size_t>(i); }

inline double maxOf(const double* p, int n) {
    double m = 0.0;
    for (int i = 0; i < n; ++i) m = m < p[i] ? p[i] : m;
    return m;
}

inline double sumOf(const double* p, int n) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += p[i];
    return s;
}

// Rescales p so that its maximum is 1 when it has become tiny; returns the
// log of the factor divided out.
inline double rescaleIfTiny(double* p, int n) {
    const double m = maxOf(p, n);
    if (m >= kRescaleBelow || m <= 0.0) return 0.0;
    const double inv = 1.0 / m;
    for (int i = 0; i < n; ++i) p[i] *= inv;
    return std::log(m);
}

// Kinds of factor for the small paths (BPSmallFactors.cpp).
enum FactorKind : unsigned char { kGeneric = 0, kUnary = 1, kPair = 2 };
// The small paths check running products once at the end instead of after
// every factor: valid while the evidence is moderate and the result stays
// above kFastFloor.
constexpr double kFastFloor = 1e-30;
constexpr double kFastEvidenceMax = 1e100;

}  // namespace bp
