#include "factorgraph/engine/BeliefPropagation.h"

#include "factorgraph/engine/FactorMessageRule.h"

#include "factorgraph/engine/FactorKernels.h"
#include "factorgraph/engine/ThreadPool.h"
#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <string>

namespace {

// Running products of normalised messages are rescaled below this value
// so that high-degree variables cannot underflow; the log of each rescale
// is kept (it matters for the forest logZ).
constexpr double kRescaleBelow = 1e-150;

std::size_t us(int i) { return static_cast<std::size_t>(i); }

double maxOf(const double* p, int n) {
    double m = 0.0;
    for (int i = 0; i < n; ++i) m = std::max(m, p[i]);
    return m;
}

double sumOf(const double* p, int n) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += p[i];
    return s;
}

// Rescales p so that its maximum is 1 when it has become tiny; returns the
// log of the factor divided out.
double rescaleIfTiny(double* p, int n) {
    const double m = maxOf(p, n);
    if (m >= kRescaleBelow || m <= 0.0) return 0.0;
    const double inv = 1.0 / m;
    for (int i = 0; i < n; ++i) p[i] *= inv;
    return std::log(m);
}

// ---- small-factor paths --------------------------------------------------
//
// Graphs of many tiny factors (grids: unary factors and 2x2 / 3x3 pairs)
// are dominated by per-factor overhead, not by table entries. These paths
// work on local arrays with the loop bounds known at compile time for 2 and
// 3 states, with damping / max-product / shape decided outside the factor
// loop. They do the same arithmetic in the same order as the generic
// kernels, except that a variable->factor message formed during a
// sequential sweep is not normalised (every outgoing message is, so only
// rounding changes). Running products are checked once at the end instead
// of after every factor: as long as the evidence is moderate and the result
// stays above kFastFloor no intermediate value can have come near the
// underflow range; otherwise the careful generic code runs.

enum : unsigned char { kGeneric = 0, kUnary = 1, kPair = 2 };
constexpr double kFastFloor = 1e-30;
constexpr double kFastEvidenceMax = 1e100;
constexpr int kSmall = BeliefPropagation::kSmallStates;

// Outgoing messages of a degree-2 factor, unnormalised, and their sums.
// t0 / t1: the tables for axis 0 / axis 1 (different only for CPD factors).
template <int C0, int C1, bool Max>
inline void pairOut(const double* __restrict t0, const double* __restrict t1, int c0r, int c1r,
                    const double* __restrict a, const double* __restrict b, double* __restrict o0,
                    double* __restrict o1, double& s0, double& s1) {
    const int c0 = C0 > 0 ? C0 : c0r;
    const int c1 = C1 > 0 ? C1 : c1r;
    // out0(x) = sum_y b(y) t(x, y), accumulated row by row (as the generic kernel).
    for (int x = 0; x < c0; ++x) o0[x] = b[0] * t0[x];
    for (int y = 1; y < c1; ++y) {
        const double m = b[y];
        const double* row = t0 + y * c0;
        for (int x = 0; x < c0; ++x) o0[x] = Max ? std::max(o0[x], m * row[x]) : o0[x] + m * row[x];
    }
    // out1(y) = sum_x t(x, y) a(x).
    for (int y = 0; y < c1; ++y) {
        const double* row = t1 + y * c0;
        double acc = 0.0;
        for (int x = 0; x < c0; ++x) acc = Max ? std::max(acc, row[x] * a[x]) : acc + row[x] * a[x];
        o1[y] = acc;
    }
    double u = 0.0, v = 0.0;
    for (int x = 0; x < c0; ++x) u += o0[x];
    for (int y = 0; y < c1; ++y) v += o1[y];
    s0 = u;
    s1 = v;
}

// dst = o / s, damped against prev.
template <bool Damp>
inline void storeMessage(const double* o, int c, double s, const double* prev, double* dst, double keep,
                         double alpha) {
    const double inv = 1.0 / s;
    if (Damp) {
        for (int i = 0; i < c; ++i) dst[i] = keep * o[i] * inv + alpha * prev[i];
    } else {
        for (int i = 0; i < c; ++i) dst[i] = o[i] * inv;
    }
}

inline bool badSum(double s) { return !(s > 0.0) || !std::isfinite(s); }

// Normalised factor belief of a degree-2 factor into fb; returns the L-inf
// change, or -1 when it sums to zero.
template <int C0, int C1>
inline double pairBelief(const double* __restrict t, int c0r, int c1r, const double* __restrict a,
                         const double* __restrict b, double* __restrict fb) {
    const int c0 = C0 > 0 ? C0 : c0r;
    const int c1 = C1 > 0 ? C1 : c1r;
    const int n = c0 * c1;
    double nb[kSmall * kSmall];
    for (int y = 0; y < c1; ++y)
        for (int x = 0; x < c0; ++x) nb[x + c0 * y] = t[x + c0 * y] * a[x] * b[y];
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += nb[i];
    if (!(s > 0.0)) return -1.0;
    const double inv = 1.0 / s;
    double diff = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = nb[i] * inv;
        diff = std::max(diff, std::fabs(x - fb[i]));
        fb[i] = x;
    }
    return diff;
}

}  // namespace

struct BeliefPropagation::Work {
    std::vector<double> scratch;  // FactorKernels scratch
    std::vector<double> out;      // a factor's outgoing messages, axis after axis
    std::vector<double> norm;     // each outgoing message's normaliser (sum before normalising)
    std::vector<double> tmp;      // running products at a variable
    std::vector<double> belief;   // a factor belief
};

namespace {

// Per thread the first error of its chunk in one pass; the chunks are in
// model order, so the lowest thread's error is the one a single thread
// would have met first.
void rethrowFirst(const std::vector<std::exception_ptr>& errors) {
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

constexpr std::size_t kDiffStride = 8;  // threadDiff_: a cache line per thread

}  // namespace

BeliefPropagation::BeliefPropagation(const CompiledGraph& graph, Options options) : graph_(graph) {
    setOptions(options);
    const int nv = graph_.variableCount();
    varOffset_.assign(us(nv) + 1, 0);
    for (int v = 0; v < nv; ++v) varOffset_[us(v) + 1] = varOffset_[us(v)] + us(graph_.states(v));
    evidence_.assign(varOffset_.back(), 1.0);
    varBelief_.assign(varOffset_.back(), 0.0);
    f2v_.assign(graph_.messageBufferSize(), 0.0);
    v2f_.assign(graph_.messageBufferSize(), 0.0);
    f2vLogScale_.assign(us(graph_.factorCount()), 0.0);
    v2fLogScale_.assign(us(graph_.factorCount()), 0.0);

    // Small-factor paths: CSR slots per variable, per-edge lookups, factor kinds.
    varSlotBegin_.assign(us(nv) + 1, 0);
    slotOff_.resize(us(graph_.edgeCount()));
    edgeInfo_.resize(us(graph_.edgeCount()));
    for (int v = 0; v < nv; ++v) {
        const int begin = static_cast<int>(varSlotBegin_[us(v)]);
        const int deg = graph_.variableDegree(v);
        varSlotBegin_[us(v) + 1] = begin + deg;
        const int* eb = graph_.variableEdgesBegin(v);
        for (int j = 0; j < deg; ++j) {
            const int e = eb[j];
            slotOff_[us(begin + j)] = graph_.messageOffset(e);
            EdgeInfo& ei = edgeInfo_[us(e)];
            ei.slotBegin = begin;
            ei.slotCount = deg;
            ei.self = j;
            ei.states = graph_.states(v);
            ei.evOff = varOffset_[us(v)];
            ei.msgOff = graph_.messageOffset(e);
        }
    }
    kind_.assign(us(graph_.factorCount()), kGeneric);
    for (int f = 0; f < graph_.factorCount(); ++f) {
        const int d = graph_.degree(f);
        const int* dims = graph_.factorDims(f);
        if (graph_.rule(f))
            continue;  // a node type's own rule always takes the general path
        if (d == 1)
            kind_[us(f)] = kUnary;
        else if (d == 2 && dims[0] <= kSmall && dims[1] <= kSmall)
            kind_[us(f)] = kPair;
    }

    if (graph_.isForest()) {
        parentAxis_.assign(us(graph_.factorCount()), -1);
        std::vector<char> seenVar(us(nv), 0), seenFactor(us(graph_.factorCount()), 0);
        std::vector<int> queue;
        for (int r = 0; r < nv; ++r) {
            if (seenVar[us(r)] || graph_.variableDegree(r) == 0) continue;
            treeRoots_.push_back(r);
            seenVar[us(r)] = 1;
            queue.assign(1, r);
            for (std::size_t q = 0; q < queue.size(); ++q) {
                const int v = queue[q];
                for (const int* e = graph_.variableEdgesBegin(v); e != graph_.variableEdgesEnd(v); ++e) {
                    const int f = graph_.edgeFactor(*e);
                    if (seenFactor[us(f)]) continue;
                    seenFactor[us(f)] = 1;
                    parentAxis_[us(f)] = graph_.edgeAxis(*e);
                    treeOrder_.push_back(f);
                    for (int a = 0; a < graph_.degree(f); ++a) {
                        const int u = graph_.factorVariables(f)[a];
                        if (a == parentAxis_[us(f)]) continue;
                        seenVar[us(u)] = 1;
                        queue.push_back(u);
                    }
                }
            }
        }
    }
}

BeliefPropagation::~BeliefPropagation() = default;

void BeliefPropagation::setOptions(const Options& options) {
    if (!(options.damping >= 0.0 && options.damping < 1.0))
        throw FWError("BP damping must be in [0, 1), got " + std::to_string(options.damping));
    if (!(options.tolerance >= 0.0)) throw FWError("BP tolerance must be >= 0");
    if (options.maxIterations < 1) throw FWError("BP maxIterations must be >= 1");
    if (options.threads < 1) throw FWError("BP threads must be >= 1");
    options_ = options;
}

MessageView BeliefPropagation::factorToVariable(int edge) const {
    return {f2v_.data() + graph_.messageOffset(edge), static_cast<std::size_t>(graph_.edgeStates(edge))};
}

MessageView BeliefPropagation::variableToFactor(int edge) const {
    return {v2f_.data() + graph_.messageOffset(edge), static_cast<std::size_t>(graph_.edgeStates(edge))};
}

MessageView BeliefPropagation::variableBelief(int v) const {
    return {varBelief_.data() + varOffset_[us(v)], us(graph_.states(v))};
}

MessageView BeliefPropagation::factorBelief(int f) const {
    if (factorBelief_.size() != graph_.tables().size()) return {};
    return {factorBelief_.data() + graph_.tableOffset(f), graph_.tableSize(f)};
}

void BeliefPropagation::setEvidence(const Evidence& evidence) {
    const int nv = graph_.variableCount();
    std::fill(evidence_.begin(), evidence_.end(), 1.0);
    evidenceSmallOk_ = true;
    if (evidence.empty()) return;
    if (evidence.size() != us(nv))
        throw FWError("evidence has " + std::to_string(evidence.size()) + " entries; the graph has " +
                      std::to_string(nv) + " variables");
    for (int v = 0; v < nv; ++v) {
        const std::vector<double>& e = evidence[us(v)];
        if (e.empty()) continue;
        if (e.size() != us(graph_.states(v)))
            throw FWError("evidence for variable " + std::to_string(v) + " has " + std::to_string(e.size()) +
                          " entries; the variable has " + std::to_string(graph_.states(v)) + " states");
        double s = 0.0;
        for (double x : e) {
            if (!std::isfinite(x) || x < 0.0)
                throw FWError("evidence for variable " + std::to_string(v) + " must be finite and >= 0");
            s += x;
        }
        if (s <= 0.0)
            throw FWError("evidence has probability zero: the evidence for variable " + std::to_string(v) + " ('" +
                          graph_.label(v) + "') is all zero");
        std::copy(e.begin(), e.end(), evidence_.begin() + static_cast<std::ptrdiff_t>(varOffset_[us(v)]));
        for (double x : e)
            if (x > kFastEvidenceMax) evidenceSmallOk_ = false;
    }
}

void BeliefPropagation::resetMessages() {
    if (!pool_) {
        for (int e = 0; e < graph_.edgeCount(); ++e) {
            const double u = 1.0 / graph_.edgeStates(e);
            std::fill_n(f2v_.begin() + static_cast<std::ptrdiff_t>(graph_.messageOffset(e)), graph_.edgeStates(e), u);
            std::fill_n(v2f_.begin() + static_cast<std::ptrdiff_t>(graph_.messageOffset(e)), graph_.edgeStates(e), u);
        }
        return;
    }
    // Threaded: each thread the edges of its variables (the pages it uses next).
    pool_->run([this](int t) {
        for (int v = varChunk_[us(t)]; v < varChunk_[us(t) + 1]; ++v) {
            const int c = graph_.states(v);
            const double u = 1.0 / c;
            for (const int* e = graph_.variableEdgesBegin(v); e != graph_.variableEdgesEnd(v); ++e) {
                std::fill_n(f2v_.begin() + static_cast<std::ptrdiff_t>(graph_.messageOffset(*e)), c, u);
                std::fill_n(v2f_.begin() + static_cast<std::ptrdiff_t>(graph_.messageOffset(*e)), c, u);
            }
        }
    });
}

void BeliefPropagation::prepareThreads() {
    const bool parallel = options_.schedule == Options::Schedule::Parallel && !(graph_.isForest() && options_.exactOnTrees);
    const int threads = parallel ? std::max(1, std::min(options_.threads, std::max(1, graph_.factorCount()))) : 1;
    if (threads > 1 ? !pool_ || pool_->size() != threads : pool_ != nullptr)
        pool_ = threads > 1 ? std::make_unique<ThreadPool>(threads) : nullptr;
    // Contents need no reset: every entry is written before it is read
    // (resize only, so repeated runs do not touch fresh pages again).
    if (options_.factorBeliefs) factorBelief_.resize(graph_.tables().size());
    if (parallel) f2vNew_.resize(f2v_.size());
    // The rest depends only on the graph's structure (fixed) and the thread
    // count: not redone on every run (it is a visible share of a run on
    // graphs of many small factors).
    if (preparedThreads_ == threads) return;
    preparedThreads_ = threads;
    threadDiff_.assign(us(threads) * kDiffStride, 0.0);
    std::size_t maxOut = 0;
    int maxStates = 1;
    for (int f = 0; f < graph_.factorCount(); ++f) {
        std::size_t s = 0;
        for (int a = 0; a < graph_.degree(f); ++a) s += us(graph_.factorDims(f)[a]);
        maxOut = std::max(maxOut, s);
    }
    for (int v = 0; v < graph_.variableCount(); ++v) maxStates = std::max(maxStates, graph_.states(v));
    work_.resize(us(threads));
    for (auto& w : work_) {
        if (!w) w = std::make_unique<Work>();
        w->scratch.resize(graph_.maxKernelScratch() + 1);
        w->out.resize(maxOut + 1);
        w->norm.resize(FactorKernels::kMaxDegree);
        w->tmp.resize(2 * us(maxStates));
        w->belief.resize(graph_.maxTableSize() + 1);
    }
    // Work split by estimated cost, fixed per graph and thread count; the
    // split does not influence any value computed.
    auto split = [threads](int n, auto cost, std::vector<int>& bounds) {
        double total = 0.0;
        for (int i = 0; i < n; ++i) total += cost(i);
        bounds.assign(us(threads) + 1, n);
        bounds[0] = 0;
        double acc = 0.0;
        int t = 1;
        for (int i = 0; i < n && t < threads; ++i) {
            acc += cost(i);
            while (t < threads && acc >= total * t / threads) bounds[us(t++)] = i + 1;
        }
    };
    split(graph_.factorCount(),
          [this](int f) { return 8.0 + static_cast<double>(graph_.tableSize(f)) * (1 + graph_.degree(f)); },
          factorChunk_);
    split(graph_.variableCount(),
          [this](int v) { return 8.0 + static_cast<double>(graph_.states(v)) * (2 + graph_.variableDegree(v)); },
          varChunk_);
}

void BeliefPropagation::zeroMessage(int f, int v) const {
    if (f >= 0) {
        const double* t = graph_.table(f);
        if (std::all_of(t, t + graph_.tableSize(f), [](double x) { return x == 0.0; }))
            throw FWError("factor " + std::to_string(f) + " is all zero");
        if (v >= 0)
            throw FWError("evidence has probability zero: the message from factor " + std::to_string(f) +
                          " to variable " + std::to_string(v) + " ('" + graph_.label(v) +
                          "') is all zero (the evidence and the factors' zero entries are incompatible)");
        throw FWError("evidence has probability zero: the belief of factor " + std::to_string(f) + " is all zero");
    }
    throw FWError("evidence has probability zero: the belief of variable " + std::to_string(v) + " ('" +
                  graph_.label(v) + "') is all zero");
}

double BeliefPropagation::formVariableToFactor(int e, bool wantLog) {
    const int v = graph_.edgeVariable(e);
    const int c = graph_.states(v);
    double* dst = v2f_.data() + graph_.messageOffset(e);
    const double* ev = evidence_.data() + varOffset_[us(v)];
    std::copy(ev, ev + c, dst);
    double logScale = 0.0;
    for (const int* p = graph_.variableEdgesBegin(v); p != graph_.variableEdgesEnd(v); ++p) {
        if (*p == e) continue;
        const double* m = f2v_.data() + graph_.messageOffset(*p);
        for (int i = 0; i < c; ++i) dst[i] *= m[i];
        logScale += rescaleIfTiny(dst, c);
    }
    const double s = sumOf(dst, c);
    if (!(s > 0.0)) zeroMessage(-1, v);
    const double inv = 1.0 / s;
    for (int i = 0; i < c; ++i) dst[i] *= inv;
    return wantLog ? logScale + std::log(s) : 0.0;
}

double BeliefPropagation::updateVariable(int v, Work& w) {
    const int c = graph_.states(v);
    double* L = w.tmp.data();
    double* R = w.tmp.data() + c;
    const double* ev = evidence_.data() + varOffset_[us(v)];
    std::copy(ev, ev + c, L);
    const int* eb = graph_.variableEdgesBegin(v);
    const int* ee = graph_.variableEdgesEnd(v);
    // Prefix products: v2f[e_j] = e * prod_{i<j} f2v[e_i]; L ends as the
    // unnormalised belief.
    for (const int* p = eb; p != ee; ++p) {
        double* dst = v2f_.data() + graph_.messageOffset(*p);
        const double* m = f2v_.data() + graph_.messageOffset(*p);
        std::copy(L, L + c, dst);
        for (int i = 0; i < c; ++i) L[i] *= m[i];
        rescaleIfTiny(L, c);
    }
    const double s = sumOf(L, c);
    if (!(s > 0.0)) zeroMessage(-1, v);
    const double inv = 1.0 / s;
    double diff = 0.0;
    double* b = varBelief_.data() + varOffset_[us(v)];
    for (int i = 0; i < c; ++i) {
        const double x = L[i] * inv;
        diff = std::max(diff, std::fabs(x - b[i]));
        b[i] = x;
    }
    // Suffix products complete eq. A.7 for every edge.
    std::fill(R, R + c, 1.0);
    for (const int* p = ee; p != eb;) {
        --p;
        double* dst = v2f_.data() + graph_.messageOffset(*p);
        const double* m = f2v_.data() + graph_.messageOffset(*p);
        for (int i = 0; i < c; ++i) dst[i] *= R[i];
        const double t = sumOf(dst, c);
        if (!(t > 0.0)) zeroMessage(-1, v);
        const double it = 1.0 / t;
        for (int i = 0; i < c; ++i) dst[i] *= it;
        for (int i = 0; i < c; ++i) R[i] *= m[i];
        rescaleIfTiny(R, c);
    }
    return diff;
}

void BeliefPropagation::updateFactor(int f, Work& w, const double* old, double* dst, double damping, int onlyAxis) {
    const int d = graph_.degree(f);
    if (d == 0) return;
    const int* dims = graph_.factorDims(f);
    const int e0 = graph_.firstEdge(f);
    const double* in[FactorKernels::kMaxDegree];
    double* out[FactorKernels::kMaxDegree];
    double* o = w.out.data();
    for (int a = 0; a < d; ++a) {
        in[a] = v2f_.data() + graph_.messageOffset(e0 + a);
        out[a] = o;
        o += dims[a];
    }
    auto kernel = options_.maxProduct ? &FactorKernels::maxProduct : &FactorKernels::sumProduct;
    if (const FactorMessageRule* rule = graph_.rule(f)) {
        rule->messages(graph_.table(f), dims, d, in, out, onlyAxis, options_.maxProduct);
    } else if (graph_.isCpd(f)) {
        // Fig. 3.11: each output axis uses the table normalised along it.
        for (int k = 0; k < d; ++k)
            if (onlyAxis < 0 || onlyAxis == k)
                kernel(graph_.cpdTable(f, k), dims, d, in, out, w.scratch.data(), k);
    } else {
        kernel(graph_.table(f), dims, d, in, out, w.scratch.data(), onlyAxis);
    }
    for (int a = 0; a < d; ++a) {
        if (onlyAxis >= 0 && a != onlyAxis) continue;
        const int c = dims[a];
        const double s = sumOf(out[a], c);
        if (!(s > 0.0) || !std::isfinite(s)) zeroMessage(f, graph_.factorVariables(f)[a]);
        w.norm[us(a)] = s;
        const double inv = 1.0 / s;
        const std::size_t off = graph_.messageOffset(e0 + a);
        double* t = dst + off;
        if (damping == 0.0) {
            for (int i = 0; i < c; ++i) t[i] = out[a][i] * inv;
        } else {
            const double* prev = old + off;
            const double keep = 1.0 - damping;
            for (int i = 0; i < c; ++i) t[i] = keep * out[a][i] * inv + damping * prev[i];
        }
    }
}

double BeliefPropagation::updateFactorBelief(int f, Work& w) {
    const int d = graph_.degree(f);
    const std::size_t n = graph_.tableSize(f);
    double* b = factorBelief_.data() + graph_.tableOffset(f);
    if (d == 0) {
        const double diff = std::fabs(1.0 - b[0]);
        b[0] = 1.0;
        return diff;
    }
    const double* in[FactorKernels::kMaxDegree];
    for (int a = 0; a < d; ++a) in[a] = v2f_.data() + graph_.messageOffset(graph_.firstEdge(f) + a);
    double* nb = w.belief.data();
    FactorKernels::factorProduct(graph_.table(f), graph_.factorDims(f), d, in, nb, w.scratch.data());
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += nb[i];
    if (!(s > 0.0)) zeroMessage(f, -1);
    const double inv = 1.0 / s;
    double diff = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = nb[i] * inv;
        diff = std::max(diff, std::fabs(x - b[i]));
        b[i] = x;
    }
    return diff;
}

template <bool Max, bool Damp>
void BeliefPropagation::factorSmall(int f, const double* in0, const double* in1, const double* old, double* dst) {
    const int e0 = graph_.firstEdge(f);
    const EdgeInfo& i0 = edgeInfo_[us(e0)];
    const double alpha = options_.damping;
    const double keep = 1.0 - alpha;
    const bool cpd = graph_.isCpd(f);
    const double* t0 = cpd ? graph_.cpdTable(f, 0) : graph_.table(f);
    if (kind_[us(f)] == kUnary) {
        // The message of a degree-1 factor is its table, normalised.
        const int c = i0.states;
        const double s = sumOf(t0, c);
        if (badSum(s)) zeroMessage(f, graph_.edgeVariable(e0));
        storeMessage<Damp>(t0, c, s, old + i0.msgOff, dst + i0.msgOff, keep, alpha);
        return;
    }
    const EdgeInfo& i1 = edgeInfo_[us(e0) + 1];
    const double* t1 = cpd ? graph_.cpdTable(f, 1) : t0;
    const int c0 = i0.states, c1 = i1.states;
    double o0[kSmall], o1[kSmall], s0, s1;
    if (c0 == 2 && c1 == 2)
        pairOut<2, 2, Max>(t0, t1, c0, c1, in0, in1, o0, o1, s0, s1);
    else if (c0 == 3 && c1 == 3)
        pairOut<3, 3, Max>(t0, t1, c0, c1, in0, in1, o0, o1, s0, s1);
    else
        pairOut<0, 0, Max>(t0, t1, c0, c1, in0, in1, o0, o1, s0, s1);
    if (badSum(s0)) zeroMessage(f, graph_.edgeVariable(e0));
    if (badSum(s1)) zeroMessage(f, graph_.edgeVariable(e0 + 1));
    storeMessage<Damp>(o0, c0, s0, old + i0.msgOff, dst + i0.msgOff, keep, alpha);
    storeMessage<Damp>(o1, c1, s1, old + i1.msgOff, dst + i1.msgOff, keep, alpha);
}

template <int C>
inline bool BeliefPropagation::formProductSmall(int e, double* out) const {
    const EdgeInfo& ei = edgeInfo_[us(e)];
    const int c = C > 0 ? C : ei.states;
    const double* ev = evidence_.data() + ei.evOff;
    for (int i = 0; i < c; ++i) out[i] = ev[i];
    const std::size_t* so = slotOff_.data() + ei.slotBegin;
    const double* f2v = f2v_.data();
    // The other edges in CSR order (two loops: no per-slot branch).
    for (int j = 0; j < ei.self; ++j) {
        const double* m = f2v + so[j];
        for (int i = 0; i < c; ++i) out[i] *= m[i];
    }
    for (int j = ei.self + 1; j < ei.slotCount; ++j) {
        const double* m = f2v + so[j];
        for (int i = 0; i < c; ++i) out[i] *= m[i];
    }
    double mx = 0.0;
    for (int i = 0; i < c; ++i) mx = std::max(mx, out[i]);
    return mx >= kFastFloor;
}

template <bool Max, bool Damp>
void BeliefPropagation::sweepSequentialSmall(Work& w) {
    double* f2v = f2v_.data();
    double a[kSmall], b[kSmall];
    const bool fastForm = evidenceSmallOk_;
    // The incoming message for edge e: the unnormalised product in `buf`,
    // or (tiny / zero products, extreme evidence) the careful generic one.
    auto form = [&](int e, double* buf) -> const double* {
        const int c = edgeInfo_[us(e)].states;
        if (fastForm && (c == 2 ? formProductSmall<2>(e, buf)
                                : c == 3 ? formProductSmall<3>(e, buf) : formProductSmall<0>(e, buf)))
            return buf;
        formVariableToFactor(e, false);
        return v2f_.data() + edgeInfo_[us(e)].msgOff;
    };
    for (int f = 0; f < graph_.factorCount(); ++f) {
        const unsigned char k = kind_[us(f)];
        if (k == kUnary) {
            // Its message does not depend on its incoming message; undamped
            // it is the normalised table, the same bits after the first sweep.
            if (Damp || sweepsDone_ == 0) factorSmall<Max, Damp>(f, nullptr, nullptr, f2v, f2v);
        } else if (k == kPair) {
            const int e0 = graph_.firstEdge(f);
            const double* in0 = form(e0, a);
            const double* in1 = form(e0 + 1, b);
            factorSmall<Max, Damp>(f, in0, in1, f2v, f2v);
        } else {
            const int d = graph_.degree(f);
            for (int x = 0; x < d; ++x) formVariableToFactor(graph_.firstEdge(f) + x, false);
            updateFactor(f, w, f2v, f2v, options_.damping, -1);
        }
    }
}

template <bool Max, bool Damp>
void BeliefPropagation::updateFactorsParallelSmall(Work& w, int begin, int end) {
    const double* v2f = v2f_.data();
    const double* old = f2v_.data();
    double* dst = f2vNew_.data();
    for (int f = begin; f < end; ++f) {
        const unsigned char k = kind_[us(f)];
        if (k == kGeneric) {
            updateFactor(f, w, old, dst, options_.damping, -1);
        } else if (k == kUnary && !Damp && sweepsDone_ >= 2) {
            // Undamped unary messages are constant; both buffers of the
            // ping-pong already hold them.
        } else {
            const int e0 = graph_.firstEdge(f);
            const double* in1 = k == kPair ? v2f + edgeInfo_[us(e0) + 1].msgOff : nullptr;
            factorSmall<Max, Damp>(f, v2f + edgeInfo_[us(e0)].msgOff, in1, old, dst);
        }
    }
}

template <int C>
bool BeliefPropagation::updateVariableSmall(int v, double& diff) {
    const int c = C > 0 ? C : graph_.states(v);
    const double* ev = evidence_.data() + varOffset_[us(v)];
    const int sb = varSlotBegin_[us(v)];
    const int n = varSlotBegin_[us(v) + 1] - sb;
    const std::size_t* so = slotOff_.data() + sb;
    double* v2f = v2f_.data();
    const double* f2v = f2v_.data();
    double L[kSmall], R[kSmall];
    for (int i = 0; i < c; ++i) L[i] = ev[i];
    // Prefix products (as updateVariable, without the per-step rescale).
    for (int j = 0; j < n; ++j) {
        double* dst = v2f + so[j];
        const double* m = f2v + so[j];
        for (int i = 0; i < c; ++i) {
            dst[i] = L[i];
            L[i] *= m[i];
        }
    }
    double s = 0.0, mx = 0.0;
    for (int i = 0; i < c; ++i) {
        s += L[i];
        mx = std::max(mx, L[i]);
    }
    if (!(mx >= kFastFloor)) return false;
    for (int i = 0; i < c; ++i) R[i] = 1.0;
    for (int j = n - 1; j >= 0; --j) {
        double* dst = v2f + so[j];
        const double* m = f2v + so[j];
        double t = 0.0;
        for (int i = 0; i < c; ++i) {
            dst[i] *= R[i];
            t += dst[i];
        }
        if (!(t >= kFastFloor)) return false;
        const double it = 1.0 / t;
        for (int i = 0; i < c; ++i) {
            dst[i] *= it;
            R[i] *= m[i];
        }
    }
    const double inv = 1.0 / s;
    double d = 0.0;
    double* b = varBelief_.data() + varOffset_[us(v)];
    for (int i = 0; i < c; ++i) {
        const double x = L[i] * inv;
        d = std::max(d, std::fabs(x - b[i]));
        b[i] = x;
    }
    diff = d;
    return true;
}

double BeliefPropagation::updateVariableAny(int v, Work& w) {
    const int c = graph_.states(v);
    if (smallPaths_ && evidenceSmallOk_ && c <= kSmall) {
        double diff = 0.0;
        const bool ok = c == 2 ? updateVariableSmall<2>(v, diff)
                               : c == 3 ? updateVariableSmall<3>(v, diff) : updateVariableSmall<0>(v, diff);
        if (ok) return diff;
    }
    return updateVariable(v, w);  // the careful path (rescales, zero checks) redoes everything
}

double BeliefPropagation::updateFactorBeliefAny(int f, Work& w) {
    const unsigned char k = kind_[us(f)];
    if (!smallPaths_ || k == kGeneric) return updateFactorBelief(f, w);
    const int e0 = graph_.firstEdge(f);
    const double* t = graph_.table(f);
    double* fb = factorBelief_.data() + graph_.tableOffset(f);
    const double* a = v2f_.data() + edgeInfo_[us(e0)].msgOff;
    const int c0 = edgeInfo_[us(e0)].states;
    if (k == kUnary) {
        double nb[kSmall];
        if (c0 > kSmall) return updateFactorBelief(f, w);
        double s = 0.0;
        for (int x = 0; x < c0; ++x) {
            nb[x] = t[x] * a[x];
            s += nb[x];
        }
        if (!(s > 0.0)) zeroMessage(f, -1);
        const double inv = 1.0 / s;
        double diff = 0.0;
        for (int x = 0; x < c0; ++x) {
            const double y = nb[x] * inv;
            diff = std::max(diff, std::fabs(y - fb[x]));
            fb[x] = y;
        }
        return diff;
    }
    const double* b = v2f_.data() + edgeInfo_[us(e0) + 1].msgOff;
    const int c1 = edgeInfo_[us(e0) + 1].states;
    const double diff = c0 == 2 && c1 == 2   ? pairBelief<2, 2>(t, c0, c1, a, b, fb)
                        : c0 == 3 && c1 == 3 ? pairBelief<3, 3>(t, c0, c1, a, b, fb)
                                             : pairBelief<0, 0>(t, c0, c1, a, b, fb);
    if (diff < 0.0) zeroMessage(f, -1);
    return diff;
}

void BeliefPropagation::updateVariableChunk(int t) {
    Work& w = *work_[us(t)];
    double m = 0.0;
    for (int v = varChunk_[us(t)]; v < varChunk_[us(t) + 1]; ++v) m = std::max(m, updateVariableAny(v, w));
    threadDiff_[us(t) * kDiffStride] = m;
}

double BeliefPropagation::largestThreadDiff() const {
    double m = 0.0;
    for (std::size_t t = 0; t < work_.size(); ++t) m = std::max(m, threadDiff_[t * kDiffStride]);
    return m;
}

double BeliefPropagation::beliefsAll() {
    double* diffs = threadDiff_.data();
    auto job = [this](int t) { updateVariableChunk(t); };
    auto jobF = [&](int t) {
        Work& w = *work_[us(t)];
        double m = diffs[us(t) * kDiffStride];
        for (int f = factorChunk_[us(t)]; f < factorChunk_[us(t) + 1]; ++f)
            m = std::max(m, updateFactorBeliefAny(f, w));
        diffs[us(t) * kDiffStride] = m;
    };
    if (pool_) {
        pool_->run(job);
        if (options_.factorBeliefs) pool_->run(jobF);
    } else {
        job(0);
        if (options_.factorBeliefs) jobF(0);
    }
    return largestThreadDiff();
}

void BeliefPropagation::sweepSequential(Work& w) {
    if (smallPaths_) {
        const bool damp = options_.damping != 0.0;
        if (options_.maxProduct)
            damp ? sweepSequentialSmall<true, true>(w) : sweepSequentialSmall<true, false>(w);
        else
            damp ? sweepSequentialSmall<false, true>(w) : sweepSequentialSmall<false, false>(w);
        return;
    }
    for (int f = 0; f < graph_.factorCount(); ++f) {
        const int d = graph_.degree(f);
        for (int a = 0; a < d; ++a) formVariableToFactor(graph_.firstEdge(f) + a, false);
        // A factor's new messages depend only on its incoming messages,
        // which its own updates do not change: updating all d of them at
        // once equals SEQFIX's edge-by-edge order.
        updateFactor(f, w, f2v_.data(), f2v_.data(), options_.damping, -1);
    }
}

void BeliefPropagation::sweepParallel() {
    auto job = [&](int t) { updateFactorsParallel(*work_[us(t)], factorChunk_[us(t)], factorChunk_[us(t) + 1]); };
    if (pool_)
        pool_->run(job);
    else
        job(0);
    f2v_.swap(f2vNew_);
}

void BeliefPropagation::updateFactorsParallel(Work& w, int begin, int end) {
    if (smallPaths_) {
        const bool damp = options_.damping != 0.0;
        if (options_.maxProduct)
            damp ? updateFactorsParallelSmall<true, true>(w, begin, end)
                 : updateFactorsParallelSmall<true, false>(w, begin, end);
        else
            damp ? updateFactorsParallelSmall<false, true>(w, begin, end)
                 : updateFactorsParallelSmall<false, false>(w, begin, end);
        return;
    }
    for (int f = begin; f < end; ++f) updateFactor(f, w, f2v_.data(), f2vNew_.data(), options_.damping, -1);
}

void BeliefPropagation::runLoopy(Result& result) {
    if (pool_ && options_.schedule == Options::Schedule::Parallel) {
        runLoopyPooled(result);
        return;
    }
    beliefsAll();  // beliefs of the initial messages, as libDAI
    result.converged = false;
    double diff = std::numeric_limits<double>::infinity();
    int it = 0;
    while (it < options_.maxIterations) {
        sweepsDone_ = it;
        if (options_.schedule == Options::Schedule::Sequential)
            sweepSequential(*work_[0]);
        else
            sweepParallel();
        ++it;
        diff = beliefsAll();
        const bool goOn = !options_.onSweep || options_.onSweep(it, diff);
        if (diff <= options_.tolerance) {
            result.converged = true;
            break;
        }
        if (!goOn && it < options_.maxIterations) {
            result.stopped = true;
            break;
        }
    }
    result.iterations = it;
    result.maxDiff = diff;
}

// The loop of runLoopy with fewer fork/joins. runLoopy makes three passes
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
// messages and thrown errors as in runLoopy.
void BeliefPropagation::runLoopyPooled(Result& result) {
    const int threads = pool_->size();
    double* diffs = threadDiff_.data();
    std::vector<std::exception_ptr> beliefError(us(threads)), updateError(us(threads));
    // Errors of the variable pass go through ThreadPool::run (lowest thread first).
    auto variables = [this](int t) { updateVariableChunk(t); };
    bool update = true;  // whether the pass also computes the next sweep's messages
    constexpr int kBlock = 256;  // factors: a block's data stays in cache between the two halves
    auto factors = [&](int t) {
        Work& w = *work_[us(t)];
        double m = diffs[us(t) * kDiffStride];
        bool updating = update;
        const int end = factorChunk_[us(t) + 1];
        for (int b = factorChunk_[us(t)]; b < end; b += kBlock) {
            const int e = std::min(end, b + kBlock);
            if (options_.factorBeliefs) {
                try {
                    for (int f = b; f < e; ++f) m = std::max(m, updateFactorBeliefAny(f, w));
                } catch (...) {
                    beliefError[us(t)] = std::current_exception();
                    return;
                }
            }
            if (updating) {
                try {
                    updateFactorsParallel(w, b, e);
                } catch (...) {
                    // Matters only if this sweep does not converge; the
                    // beliefs of the remaining blocks are still needed.
                    updateError[us(t)] = std::current_exception();
                    updating = false;
                }
            }
        }
        diffs[us(t) * kDiffStride] = m;
    };
    const std::function<void(int)> variablesJob = variables, factorsJob = factors;
    // Beliefs of the initial messages (as libDAI; their change is not
    // tested) together with the first sweep's messages.
    sweepsDone_ = 0;
    pool_->run(variablesJob);
    pool_->run(factorsJob);
    rethrowFirst(beliefError);
    rethrowFirst(updateError);
    f2v_.swap(f2vNew_);
    result.converged = false;
    double diff = 0.0;
    int it = 1;  // sweeps whose messages are in f2v_
    for (;;) {
        pool_->run(variablesJob);
        const bool last = it >= options_.maxIterations;
        if (!options_.factorBeliefs) {
            // The stopping rule is known already: nothing to drop.
            diff = largestThreadDiff();
            const bool goOn = !options_.onSweep || options_.onSweep(it, diff);
            if (diff <= options_.tolerance) {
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
        sweepsDone_ = it;
        pool_->run(factorsJob);
        rethrowFirst(beliefError);
        diff = largestThreadDiff();
        const bool goOn = !options_.factorBeliefs || !options_.onSweep || options_.onSweep(it, diff);
        if (diff <= options_.tolerance) {
            result.converged = true;
            break;
        }
        if (last) break;
        if (!goOn) {  // as convergence: the next sweep's messages are dropped
            result.stopped = true;
            break;
        }
        rethrowFirst(updateError);
        f2v_.swap(f2vNew_);
        ++it;
    }
    result.iterations = it;
    result.maxDiff = diff;
}

void BeliefPropagation::runTree() {
    Work& w = *work_[0];
    // Leaf -> root: each factor sends to its parent variable; the log
    // normalisers of these messages and of the child variables' messages
    // multiply to Z.
    for (auto it = treeOrder_.rbegin(); it != treeOrder_.rend(); ++it) {
        const int f = *it;
        const int p = parentAxis_[us(f)];
        double logScale = 0.0;
        for (int a = 0; a < graph_.degree(f); ++a)
            if (a != p) logScale += formVariableToFactor(graph_.firstEdge(f) + a, true);
        updateFactor(f, w, f2v_.data(), f2v_.data(), 0.0, p);
        v2fLogScale_[us(f)] = logScale;
        f2vLogScale_[us(f)] = std::log(w.norm[us(p)]);
    }
    // Root -> leaf: in BFS order every incoming message is final.
    for (const int f : treeOrder_) {
        for (int a = 0; a < graph_.degree(f); ++a) formVariableToFactor(graph_.firstEdge(f) + a, false);
        updateFactor(f, w, f2v_.data(), f2v_.data(), 0.0, -1);
    }
    beliefsAll();
}

double BeliefPropagation::treeLogZ() const {
    double logZ = 0.0;
    for (const int f : treeOrder_) logZ += f2vLogScale_[us(f)] + v2fLogScale_[us(f)];
    // At each root: Z_component / (collected scales) = sum_x e(x) prod_f m_f(x).
    std::vector<double> prod;
    for (const int r : treeRoots_) {
        const int c = graph_.states(r);
        prod.assign(evidence_.begin() + static_cast<std::ptrdiff_t>(varOffset_[us(r)]),
                    evidence_.begin() + static_cast<std::ptrdiff_t>(varOffset_[us(r) + 1]));
        double logScale = 0.0;
        for (const int* p = graph_.variableEdgesBegin(r); p != graph_.variableEdgesEnd(r); ++p) {
            const double* m = f2v_.data() + graph_.messageOffset(*p);
            for (int i = 0; i < c; ++i) prod[us(i)] *= m[i];
            logScale += rescaleIfTiny(prod.data(), c);
        }
        logZ += logScale + std::log(sumOf(prod.data(), c));
    }
    for (int v = 0; v < graph_.variableCount(); ++v)
        if (graph_.variableDegree(v) == 0)
            logZ += std::log(sumOf(evidence_.data() + varOffset_[us(v)], graph_.states(v)));
    for (int f = 0; f < graph_.factorCount(); ++f)
        if (graph_.degree(f) == 0) logZ += std::log(graph_.table(f)[0]);
    return logZ;
}

double BeliefPropagation::betheLogZ() {
    // libDAI's Bethe free energy: sum_i (1 - n_i) H(b_i) - sum_a KL(b_a || f_a),
    // plus sum_i sum_x b_i(x) log e_i(x) (the evidence as unary factors).
    // The terms are computed in the threads' chunks and then added up in
    // model order by one thread, so the sum does not depend on the threads.
    const int nv = graph_.variableCount();
    logZTerms_.resize(us(nv) + us(graph_.factorCount()));
    double* termV = logZTerms_.data();
    double* termF = logZTerms_.data() + nv;
    auto variables = [&](int begin, int end) {
        for (int v = begin; v < end; ++v) {
            const double* b = varBelief_.data() + varOffset_[us(v)];
            const double* e = evidence_.data() + varOffset_[us(v)];
            double h = 0.0, le = 0.0;
            for (int i = 0; i < graph_.states(v); ++i)
                if (b[i] > 0.0) {
                    h -= b[i] * std::log(b[i]);
                    if (e[i] != 1.0) le += b[i] * std::log(e[i]);  // exact: le is never -0, log 1 = +0
                }
            termV[v] = (1.0 - graph_.variableDegree(v)) * h + le;
        }
    };
    auto factors = [&](Work& w, int begin, int end) {
        for (int f = begin; f < end; ++f) termF[f] = betheFactorTerm(f, w);
    };
    if (pool_) {
        pool_->run([&](int t) {
            variables(varChunk_[us(t)], varChunk_[us(t) + 1]);
            factors(*work_[us(t)], factorChunk_[us(t)], factorChunk_[us(t) + 1]);
        });
    } else {
        variables(0, nv);
        factors(*work_[0], 0, graph_.factorCount());
    }
    double sum = 0.0;
    for (const double x : logZTerms_) sum += x;
    return sum;
}

// Factor f's share of the Bethe logZ: -KL(b_a || f_a), or log f_a for a
// constant factor. (x - y and x + (-y) round alike, so adding this equals
// subtracting the KL.)
double BeliefPropagation::betheFactorTerm(int f, Work& w) const {
    const int d = graph_.degree(f);
    if (d <= 0) return std::log(graph_.table(f)[0]);  // (d < 0 never happens; tells the compiler in[] is set)
    // KL(b_a || f_a) with b_a = f_a * prod_j m_j / Z_a: where b_a > 0,
    // log(b_a / f_a) = sum_j log m_j(x_j) - log Z_a, so
    // KL = sum_j sum_x B_j(x) log m_j(x) - log Z_a with B_j the marginal of
    // b_a on axis j, B_j = m_j * out_j / Z_a (out_j from eq. A.8). One kernel
    // call and sum_j |X_j| logs instead of a log per table entry.
    const int* dims = graph_.factorDims(f);
    const double* in[FactorKernels::kMaxDegree];
    double* out[FactorKernels::kMaxDegree];
    double* o = w.out.data();
    for (int a = 0; a < d; ++a) {
        in[a] = v2f_.data() + graph_.messageOffset(graph_.firstEdge(f) + a);
        out[a] = o;
        o += dims[a];
    }
    FactorKernels::sumProduct(graph_.table(f), dims, d, in, out, w.scratch.data(), -1);
    double z = 0.0;
    for (int x = 0; x < dims[0]; ++x) z += in[0][x] * out[0][x];
    double kl = -std::log(z);
    for (int a = 0; a < d; ++a)
        for (int x = 0; x < dims[a]; ++x) {
            const double bj = in[a][x] * out[a][x] / z;
            if (bj > 0.0) kl += bj * std::log(in[a][x]);
        }
    return -kl;
}

BPResult BeliefPropagation::run(const Evidence& evidence) {
    setEvidence(evidence);
    for (int f = 0; f < graph_.factorCount(); ++f)
        if (graph_.degree(f) == 0 && !(graph_.table(f)[0] > 0.0))
            throw FWError("factor " + std::to_string(f) + " is all zero");
    graph_.refreshCpdCaches();
    prepareThreads();
    resetMessages();
    Result result;
    if (graph_.isForest() && options_.exactOnTrees) {
        runTree();
        result.exact = true;
        result.converged = true;
        result.iterations = 1;
        result.maxDiff = 0.0;
    } else {
        runLoopy(result);
    }
    const int nv = graph_.variableCount();
    result.marginals.resize(us(nv));
    for (int v = 0; v < nv; ++v)
        result.marginals[us(v)].assign(varBelief_.begin() + static_cast<std::ptrdiff_t>(varOffset_[us(v)]),
                                       varBelief_.begin() + static_cast<std::ptrdiff_t>(varOffset_[us(v) + 1]));
    if (options_.factorBeliefs && options_.returnFactorBeliefs) {
        result.factorBeliefs.resize(us(graph_.factorCount()));
        for (int f = 0; f < graph_.factorCount(); ++f) {
            const auto b = factorBelief_.begin() + static_cast<std::ptrdiff_t>(graph_.tableOffset(f));
            result.factorBeliefs[us(f)].assign(b, b + static_cast<std::ptrdiff_t>(graph_.tableSize(f)));
        }
    }
    if (options_.maxProduct) {
        decodeMap(result);
        result.logZ = logScore(result.map);
    } else {
        result.logZ = result.exact ? treeLogZ() : betheLogZ();
    }
    return result;
}
