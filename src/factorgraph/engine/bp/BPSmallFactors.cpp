// The small-factor paths of BPCore.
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
#include "factorgraph/engine/bp/BPCore.h"

#include <algorithm>
#include <cmath>

using namespace bp;

namespace {

constexpr int kSmall = BPCore::kSmallStates;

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

template <bool Max, bool Damp>
void BPCore::factorSmall(int f, const double* in0, const double* in1, const double* old, double* dst) {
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
inline bool BPCore::formProductSmall(int e, double* out) const {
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
void BPCore::sweepSequentialSmall(Work& w) {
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
void BPCore::updateFactorsParallelSmall(Work& w, int begin, int end) {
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
bool BPCore::updateVariableSmall(int v, double& diff) {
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

double BPCore::updateVariableAny(int v, Work& w) {
    const int c = graph_.states(v);
    if (smallPaths_ && evidenceSmallOk_ && c <= kSmall) {
        double diff = 0.0;
        const bool ok = c == 2 ? updateVariableSmall<2>(v, diff)
                               : c == 3 ? updateVariableSmall<3>(v, diff) : updateVariableSmall<0>(v, diff);
        if (ok) return diff;
    }
    return updateVariable(v, w);  // the careful path (rescales, zero checks) redoes everything
}

double BPCore::updateFactorBeliefAny(int f, Work& w) {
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

template void BPCore::sweepSequentialSmall<false, false>(Work&);
template void BPCore::sweepSequentialSmall<false, true>(Work&);
template void BPCore::sweepSequentialSmall<true, false>(Work&);
template void BPCore::sweepSequentialSmall<true, true>(Work&);
template void BPCore::updateFactorsParallelSmall<false, false>(Work&, int, int);
template void BPCore::updateFactorsParallelSmall<false, true>(Work&, int, int);
template void BPCore::updateFactorsParallelSmall<true, false>(Work&, int, int);
template void BPCore::updateFactorsParallelSmall<true, true>(Work&, int, int);
