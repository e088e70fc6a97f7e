#include "factorgraph/engine/bp/BPCore.h"

#include "factorgraph/engine/DiscreteModel.h"
#include "factorgraph/engine/FactorKernels.h"
#include "factorgraph/engine/FactorMessageRule.h"
#include "factorgraph/engine/ThreadPool.h"
#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

using namespace bp;

BPCore::BPCore(const CompiledGraph& graph) : graph_(graph) {
    const int nv = graph_.variableCount();
    varOffset_.assign(us(nv) + 1, 0);
    for (int v = 0; v < nv; ++v) varOffset_[us(v) + 1] = varOffset_[us(v)] + us(graph_.states(v));
    evidence_.assign(varOffset_.back(), 1.0);
    // Not written here: resetMessages first-touches them (see bp::Buffer).
    varBelief_.resize(varOffset_.back());
    f2v_.resize(graph_.messageBufferSize());
    v2f_.resize(graph_.messageBufferSize());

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
        else if (d == 2 && dims[0] <= kSmallStates && dims[1] <= kSmallStates)
            kind_[us(f)] = kPair;
    }
}

BPCore::~BPCore() = default;

MessageView BPCore::factorToVariable(int edge) const {
    return {f2v_.data() + graph_.messageOffset(edge), static_cast<std::size_t>(graph_.edgeStates(edge))};
}

MessageView BPCore::variableToFactor(int edge) const {
    return {v2f_.data() + graph_.messageOffset(edge), static_cast<std::size_t>(graph_.edgeStates(edge))};
}

MessageView BPCore::variableBelief(int v) const {
    return {varBelief_.data() + varOffset_[us(v)], us(graph_.states(v))};
}

MessageView BPCore::factorBelief(int f) const {
    if (factorBelief_.size() != graph_.tables().size()) return {};
    return {factorBelief_.data() + graph_.tableOffset(f), graph_.tableSize(f)};
}

void BPCore::setEvidence(const Evidence& evidence) {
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

double BPCore::storeVariableBelief(int v, const double* product, int c) {
    const double s = sumOf(product, c);
    if (!(s > 0.0)) zeroMessage(-1, v);
    const double inv = 1.0 / s;
    double diff = 0.0;
    double* b = varBelief_.data() + varOffset_[us(v)];
    for (int i = 0; i < c; ++i) {
        const double x = product[i] * inv;
        diff = std::max(diff, std::fabs(x - b[i]));
        b[i] = x;
    }
    return diff;
}

void BPCore::resetMessages() {
    // Thread t resets the messages on the edges of its variables (the
    // pages its variable pass uses next) and writes for the first time the
    // buffers allocated since the last reset: variable beliefs by variable,
    // factor beliefs and the second message buffer by factor (as the
    // factor pass writes them). Fresh pages are so faulted in by every
    // thread at once. The zeros matter only as the "previous" beliefs of
    // the first belief pass, whose change is not tested.
    const bool beliefs = freshBeliefs_, factorBeliefs = freshFactorBeliefs_, second = freshParallelBuffer_;
    auto job = [&](int t) {
        for (int v = varChunk_[us(t)]; v < varChunk_[us(t) + 1]; ++v) {
            const int c = graph_.states(v);
            const double u = 1.0 / c;
            for (const int* e = graph_.variableEdgesBegin(v); e != graph_.variableEdgesEnd(v); ++e) {
                std::fill_n(f2v_.data() + graph_.messageOffset(*e), c, u);
                std::fill_n(v2f_.data() + graph_.messageOffset(*e), c, u);
            }
            if (beliefs) std::fill_n(varBelief_.data() + varOffset_[us(v)], c, 0.0);
        }
        const int fb = factorChunk_[us(t)], fe = factorChunk_[us(t) + 1];
        if (fb >= fe) return;
        if (factorBeliefs) {
            const std::size_t end = fe < graph_.factorCount() ? graph_.tableOffset(fe) : factorBelief_.size();
            std::fill(factorBelief_.data() + graph_.tableOffset(fb), factorBelief_.data() + end, 0.0);
        }
        if (second) {
            const std::size_t begin = graph_.messageOffset(graph_.firstEdge(fb));
            const std::size_t end =
                fe < graph_.factorCount() ? graph_.messageOffset(graph_.firstEdge(fe)) : f2vNew_.size();
            std::fill(f2vNew_.data() + begin, f2vNew_.data() + end, 0.0);
        }
    };
    if (pool_)
        pool_->run(job);
    else
        job(0);
    freshBeliefs_ = freshFactorBeliefs_ = freshParallelBuffer_ = false;
}

void BPCore::prepare(int threads, bool parallelBuffers) {
    threads = std::max(1, std::min(threads, std::max(1, graph_.factorCount())));
    if (threads > 1 ? !pool_ || pool_->size() != threads : pool_ != nullptr)
        pool_ = threads > 1 ? std::make_unique<ThreadPool>(threads) : nullptr;
    // Allocated once, not zero-filled: resetMessages writes them first, in
    // the threads that use them; repeated runs reuse the pages.
    if (options_.factorBeliefs && factorBelief_.size() != graph_.tables().size()) {
        factorBelief_.resize(graph_.tables().size());
        freshFactorBeliefs_ = true;
    }
    if (parallelBuffers && f2vNew_.size() != f2v_.size()) {
        f2vNew_.resize(f2v_.size());
        freshParallelBuffer_ = true;
    }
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

void BPCore::zeroMessage(int f, int v) const {
    if (f >= 0) {
        const double* t = graph_.table(f);
        if (std::all_of(t, t + graph_.tableSize(f), [](double x) { return x == 0.0; }))
            throw FWError("factor " + std::to_string(f) + ": the table is all zero",
                          modelFactorLocation(static_cast<std::size_t>(f)));
        if (v >= 0)
            throw FWError("evidence has probability zero: the message from factor " + std::to_string(f) +
                          " to variable " + std::to_string(v) + " ('" + graph_.label(v) +
                          "') is all zero (the evidence and the factors' zero entries are incompatible)");
        throw FWError("evidence has probability zero: the belief of factor " + std::to_string(f) + " is all zero");
    }
    throw FWError("evidence has probability zero: the belief of variable " + std::to_string(v) + " ('" +
                  graph_.label(v) + "') is all zero");
}

double BPCore::formVariableToFactor(int e, bool wantLog) {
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

double BPCore::updateVariable(int v, Work& w) {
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
    const double diff = storeVariableBelief(v, L, c);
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

void BPCore::updateFactor(int f, Work& w, const double* old, double* dst, double damping, int onlyAxis) {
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
    // A leaf's incoming message is its evidence: where it is zero, nothing
    // reads the message back (BPOptions::messagesToLeavesAtEvidence).
    std::uint64_t supportOnly = 0;
    if (options_.messagesToLeavesAtEvidence)
        for (int a = 0; a < d; ++a)
            if (graph_.variableDegree(graph_.factorVariables(f)[a]) == 1) supportOnly |= std::uint64_t{1} << a;
    if (const FactorMessageRule* rule = graph_.rule(f)) {
        rule->messages(graph_.table(f), dims, d, in, out, onlyAxis, options_.maxProduct);
    } else if (graph_.isCpd(f)) {
        // Fig. 3.11: each output axis uses the table normalised along it.
        for (int k = 0; k < d; ++k)
            if (onlyAxis < 0 || onlyAxis == k)
                kernel(graph_.cpdTable(f, k), dims, d, in, out, w.scratch.data(), k, supportOnly);
    } else {
        kernel(graph_.table(f), dims, d, in, out, w.scratch.data(), onlyAxis, supportOnly);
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

double BPCore::updateFactorBelief(int f, Work& w) {
    const int d = graph_.degree(f);
    const std::size_t n = graph_.tableSize(f);
    double* b = factorBelief_.data() + graph_.tableOffset(f);
    if (d == 0) {
        const double diff = std::fabs(1.0 - b[0]);
        b[0] = 1.0;
        return diff;
    }
    double* nb = w.belief.data();
    const double inv = unnormalisedFactorBelief(f, w, nb);
    double diff = 0.0;
#pragma omp simd reduction(max : diff)
    for (std::size_t i = 0; i < n; ++i) {
        const double x = nb[i] * inv;
        const double change = std::fabs(x - b[i]);
        diff = diff < change ? change : diff;
        b[i] = x;
    }
    return diff;
}

double BPCore::unnormalisedFactorBelief(int f, Work& w, double* dst) {
    const int d = graph_.degree(f);
    const std::size_t n = graph_.tableSize(f);
    const double* in[FactorKernels::kMaxDegree];
    for (int a = 0; a < d; ++a) in[a] = v2f_.data() + graph_.messageOffset(graph_.firstEdge(f) + a);
    FactorKernels::factorProduct(graph_.table(f), graph_.factorDims(f), d, in, dst, w.scratch.data());
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (std::size_t i = 0; i < n; ++i) s += dst[i];
    if (!(s > 0.0)) {
        // A factor with its own rule may hold a table that is zero where its
        // rule sends uniform messages (FactorMessageRule.h): its belief is
        // then uniform instead of a refusal.
        if (!graph_.rule(f)) zeroMessage(f, -1);
        std::fill(dst, dst + n, 1.0);
        s = static_cast<double>(n);
    }
    return 1.0 / s;
}

void BPCore::writeFactorBelief(int f, Work& w) {
    double* b = factorBelief_.data() + graph_.tableOffset(f);
    if (graph_.degree(f) == 0) {
        b[0] = 1.0;
        return;
    }
    const double inv = unnormalisedFactorBelief(f, w, b);
    const std::size_t n = graph_.tableSize(f);
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) b[i] *= inv;
}

void BPCore::updateVariableChunk(int t) {
    Work& w = *work_[us(t)];
    double m = 0.0;
    for (int v = varChunk_[us(t)]; v < varChunk_[us(t) + 1]; ++v) m = std::max(m, updateVariableAny(v, w));
    threadDiff(t) = m;
}

double BPCore::largestThreadDiff() const {
    double m = 0.0;
    for (std::size_t t = 0; t < work_.size(); ++t) m = std::max(m, threadDiff_[t * kDiffStride]);
    return m;
}

double BPCore::beliefsAll() {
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

double BPCore::updateVariableBeliefOnly(int v, Work& w) {
    // updateVariable's product and normalisation, step for step.
    const int c = graph_.states(v);
    double* L = w.tmp.data();
    const double* ev = evidence_.data() + varOffset_[us(v)];
    std::copy(ev, ev + c, L);
    for (const int* p = graph_.variableEdgesBegin(v); p != graph_.variableEdgesEnd(v); ++p) {
        const double* m = f2v_.data() + graph_.messageOffset(*p);
        for (int i = 0; i < c; ++i) L[i] *= m[i];
        rescaleIfTiny(L, c);
    }
    const double diff = storeVariableBelief(v, L, c);
    return diff;
}

double BPCore::variableBeliefsOnly() {
    if (pool_) return beliefsAll();
    Work& w = *work_[0];
    double m = 0.0;
    for (int v = 0; v < graph_.variableCount(); ++v) {
        // The small variables' own path (which also writes their messages)
        // keeps their bits; only the generic one has a belief-only twin.
        const bool small = smallPaths_ && evidenceSmallOk_ && graph_.states(v) <= kSmallStates;
        m = std::max(m, small ? updateVariableAny(v, w) : updateVariableBeliefOnly(v, w));
    }
    threadDiff(0) = m;
    return m;
}

void BPCore::factorBeliefsAll() {
    // Sized by prepare() when the options ask for factor beliefs; a store
    // grown here was not written by resetMessages, and the small paths read
    // the previous belief (for a change nobody uses): zeros, not garbage.
    if (factorBelief_.size() != graph_.tables().size()) {
        factorBelief_.resize(graph_.tables().size());
        std::fill(factorBelief_.data(), factorBelief_.data() + factorBelief_.size(), 0.0);
    }
    auto job = [this](int t) {
        Work& w = *work_[us(t)];
        for (int f = factorChunk_[us(t)]; f < factorChunk_[us(t) + 1]; ++f) {
            // No change to compute: generic factors straight into the store.
            if (!smallPaths_ || kind_[us(f)] == kGeneric)
                writeFactorBelief(f, w);
            else
                updateFactorBeliefAny(f, w);
        }
    };
    if (pool_)
        pool_->run(job);
    else
        job(0);
}

void BPCore::sweepSequential() {
    Work& w = *work_[0];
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

void BPCore::updateFactorsParallel(Work& w, int begin, int end) {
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
