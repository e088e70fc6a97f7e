#include "factorgraph/engine/FactorKernels.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

// The dense walk is compiled once per instruction set (the entry points
// near the end of this file, each with its own target attribute); its
// helpers must be inlined into each of them to get that ISA's code.
#define FGC_KERNEL_INLINE inline __attribute__((always_inline))

namespace FactorKernels {
namespace {

struct SumOp {};
struct MaxOp {};

// The fused block loops. `first` = P is written (not accumulated); `dot` =
// also reduce blk . w. The pragmas let the compiler reassociate the
// reduction (deterministically for a given build), which is what makes
// the dot product vectorise without -ffast-math.
FGC_KERNEL_INLINE double blockSum(const double* __restrict blk, const double* __restrict w, double m,
                       double* __restrict p, std::size_t n, bool first, bool dot) {
    double acc = 0.0;
    if (dot) {
        if (first) {
#pragma omp simd reduction(+ : acc)
            for (std::size_t i = 0; i < n; ++i) {
                const double t = blk[i];
                acc += t * w[i];
                p[i] = m * t;
            }
        } else {
#pragma omp simd reduction(+ : acc)
            for (std::size_t i = 0; i < n; ++i) {
                const double t = blk[i];
                acc += t * w[i];
                p[i] += m * t;
            }
        }
    } else if (first) {
#pragma omp simd
        for (std::size_t i = 0; i < n; ++i) p[i] = m * blk[i];
    } else {
#pragma omp simd
        for (std::size_t i = 0; i < n; ++i) p[i] += m * blk[i];
    }
    return acc;
}

FGC_KERNEL_INLINE double blockDotSum(const double* __restrict blk, const double* __restrict w, std::size_t n) {
    double acc = 0.0;
#pragma omp simd reduction(+ : acc)
    for (std::size_t i = 0; i < n; ++i) acc += blk[i] * w[i];
    return acc;
}

// std::max by value: std::max returns a reference, which for `p[i] =
// std::max(p[i], x)` is a load from one of two addresses, and GCC then
// leaves the loop scalar. Same value as std::max (b if a < b, else a).
FGC_KERNEL_INLINE double larger(double a, double b) { return a < b ? b : a; }

FGC_KERNEL_INLINE double blockMax(const double* __restrict blk, const double* __restrict w, double m,
                       double* __restrict p, std::size_t n, bool first, bool dot) {
    double acc = 0.0;
    if (dot) {
        if (first) {
#pragma omp simd reduction(max : acc)
            for (std::size_t i = 0; i < n; ++i) {
                const double t = blk[i];
                acc = larger(acc, t * w[i]);
                p[i] = m * t;
            }
        } else {
#pragma omp simd reduction(max : acc)
            for (std::size_t i = 0; i < n; ++i) {
                const double t = blk[i];
                acc = larger(acc, t * w[i]);
                p[i] = larger(p[i], m * t);
            }
        }
    } else if (first) {
#pragma omp simd
        for (std::size_t i = 0; i < n; ++i) p[i] = m * blk[i];
    } else {
#pragma omp simd
        for (std::size_t i = 0; i < n; ++i) p[i] = larger(p[i], m * blk[i]);
    }
    return acc;
}

FGC_KERNEL_INLINE double blockDotMax(const double* __restrict blk, const double* __restrict w, std::size_t n) {
    double acc = 0.0;
#pragma omp simd reduction(max : acc)
    for (std::size_t i = 0; i < n; ++i) acc = larger(acc, blk[i] * w[i]);
    return acc;
}

FGC_KERNEL_INLINE double block(SumOp, const double* blk, const double* w, double m, double* p, std::size_t n, bool first,
                    bool dot) {
    return blockSum(blk, w, m, p, n, first, dot);
}
FGC_KERNEL_INLINE double block(MaxOp, const double* blk, const double* w, double m, double* p, std::size_t n, bool first,
                    bool dot) {
    return blockMax(blk, w, m, p, n, first, dot);
}
FGC_KERNEL_INLINE double blockDot(SumOp, const double* blk, const double* w, std::size_t n) { return blockDotSum(blk, w, n); }
FGC_KERNEL_INLINE double blockDot(MaxOp, const double* blk, const double* w, std::size_t n) { return blockDotMax(blk, w, n); }

// W_k = W_{k-1} (x) m_{k-1}: row x of W_k is W_{k-1} scaled by m_{k-1}(x).
FGC_KERNEL_INLINE void outerProduct(const double* __restrict prev, std::size_t prevSize, const double* __restrict m, int mSize,
                         double* __restrict dst) {
    for (int x = 0; x < mSize; ++x) {
        const double mx = m[x];
        double* d = dst + static_cast<std::size_t>(x) * prevSize;
#pragma omp simd
        for (std::size_t i = 0; i < prevSize; ++i) d[i] = prev[i] * mx;
    }
}

template <class Op>
FGC_KERNEL_INLINE void denseMessages(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
              double* scratch, int onlyAxis) {
    if (degree <= 0) return;
    if (degree == 1) {
        if (onlyAxis <= 0) std::memcpy(out[0], table, sizeof(double) * static_cast<std::size_t>(dims[0]));
        return;
    }
    // Strides s_k (s_0 = 1). CompiledGraph limits the degree to kMaxDegree.
    std::size_t stride[kMaxDegree + 1];
    stride[0] = 1;
    for (int k = 0; k < degree; ++k) stride[k + 1] = stride[k] * static_cast<std::size_t>(dims[k]);

    const int lastDot = onlyAxis >= 0 ? onlyAxis : degree - 1;  // highest axis whose W is needed
    const int stopAxis = onlyAxis >= 0 ? onlyAxis : 0;          // lowest axis the suffix walk reaches

    // Prefix outer products W_2 .. W_lastDot (W_0 = [1], W_1 = m_0 used in place).
    const double* Wp[kMaxDegree + 1] = {};
    Wp[1] = in[0];
    for (int k = 2; k <= lastDot; ++k) {
        outerProduct(Wp[k - 1], stride[k - 1], in[k - 1], dims[k - 1], scratch);
        Wp[k] = scratch;
        scratch += stride[k];
    }
    double* bufA = scratch;
    double* bufB = scratch + stride[degree - 1];

    // Suffix walk: contract axes d-1, d-2, ... while emitting their messages.
    const double* cur = table;
    for (int k = degree - 1; k >= std::max(stopAxis, 1); --k) {
        const std::size_t len = stride[k];
        const int ck = dims[k];
        const bool wantDot = onlyAxis < 0 || onlyAxis == k;
        const bool wantNext = k > stopAxis;  // P_{k-1} is needed further down
        double* next = (k == 1) ? out[0] : (((degree - 1 - k) % 2 == 0) ? bufA : bufB);
        const double* m = in[k];
        double* o = out[k];
        if (wantNext) {
            for (int x = 0; x < ck; ++x) {
                const double r =
                    block(Op{}, cur + static_cast<std::size_t>(x) * len, Wp[k], m[x], next, len, x == 0, wantDot);
                if (wantDot) o[x] = r;
            }
        } else {
            for (int x = 0; x < ck; ++x) o[x] = blockDot(Op{}, cur + static_cast<std::size_t>(x) * len, Wp[k], len);
        }
        if (!wantNext) return;
        cur = next;
    }
    // Axis 0: P_0 is the message itself (it was written to out[0] at k == 1).
}


// Where an incoming message is zero outside [lo, hi) — above all a clamped
// variable's one-hot message — the table entries outside that slice are
// multiplied by zero in every outgoing message except the one to that
// variable itself. Such messages are computed from the slice alone.
struct Support {
    int lo[kMaxDegree];
    int hi[kMaxDegree];
};

// The smallest [lo, hi) per axis outside which in[k] is zero; false when no
// message has a zero at either end (nothing to gain) or one is all zero
// (the dense kernel then gives the zero messages that BP refuses).
bool findSupport(const int* dims, int degree, const double* const* in, Support& support) {
    bool narrowed = false;
    for (int k = 0; k < degree; ++k) {
        const double* m = in[k];
        int lo = 0, hi = dims[k];
        while (lo < hi && m[lo] == 0.0) ++lo;
        if (lo == hi) return false;
        while (m[hi - 1] == 0.0) --hi;
        support.lo[k] = lo;
        support.hi[k] = hi;
        narrowed = narrowed || hi - lo < dims[k];
    }
    return narrowed;
}

// out[x] (+)= t[x * stride] * w for every state x of the output axis;
// unit stride (the first axis) vectorises.
inline void accumulateRow(SumOp, const double* __restrict t, std::size_t stride, double w, double* __restrict out,
                          int n) {
    if (stride == 1) {
#pragma omp simd
        for (int x = 0; x < n; ++x) out[x] += t[x] * w;
    } else {
        for (int x = 0; x < n; ++x) out[x] += t[static_cast<std::size_t>(x) * stride] * w;
    }
}
inline void accumulateRow(MaxOp, const double* __restrict t, std::size_t stride, double w, double* __restrict out,
                          int n) {
    if (stride == 1) {
#pragma omp simd
        for (int x = 0; x < n; ++x) out[x] = larger(out[x], t[x] * w);
    } else {
        for (int x = 0; x < n; ++x) out[x] = larger(out[x], t[static_cast<std::size_t>(x) * stride] * w);
    }
}

// out_k(x) = sum (or max) over the supports of the other axes of
// table[..., x, ...] * prod_{j != k} in_j(x_j): one walk over the other
// axes' box (first axis fastest), each of its cells feeding the states
// [from, to) of the output axis (all of them, or its support: supportOnly).
template <class Op>
void messageFromSlice(const double* table, const int* dims, const std::size_t* stride, int degree,
                      const double* const* in, const Support& support, int k, int from, int to, double* out) {
    const int ck = dims[k];
    const std::size_t sk = stride[k];
    std::fill(out, out + ck, 0.0);
    int at[kMaxDegree];
    std::size_t offset = static_cast<std::size_t>(from) * sk;
    for (int j = 0; j < degree; ++j) {
        at[j] = j == k ? 0 : support.lo[j];
        offset += static_cast<std::size_t>(at[j]) * stride[j];
    }
    for (;;) {
        double w = 1.0;
        for (int j = 0; j < degree; ++j)
            if (j != k) w *= in[j][at[j]];
        accumulateRow(Op{}, table + offset, sk, w, out + from, to - from);
        // Next cell of the box: carry through the axes other than k.
        int j = 0;
        for (; j < degree; ++j) {
            if (j == k) continue;
            if (++at[j] < support.hi[j]) {
                offset += stride[j];
                break;
            }
            offset -= static_cast<std::size_t>(at[j] - 1 - support.lo[j]) * stride[j];
            at[j] = support.lo[j];
        }
        if (j == degree) return;
    }
}

bool inMask(std::uint64_t mask, int k) { return ((mask >> k) & 1u) != 0; }

// The messages from the slices, or false (nothing written) when the slices
// are not much smaller than the table: the walk is strided and scalar, the
// dense kernel unit-stride and vectorised.
template <class Op>
bool slicedMessages(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
                    int onlyAxis, std::uint64_t supportOnly) {
    if (degree < 2) return false;
    Support support;
    if (!findSupport(dims, degree, in, support)) return false;
    std::size_t stride[kMaxDegree + 1];
    stride[0] = 1;
    for (int k = 0; k < degree; ++k) stride[k + 1] = stride[k] * static_cast<std::size_t>(dims[k]);
    std::size_t work = 0;
    for (int k = 0; k < degree; ++k) {
        if (onlyAxis >= 0 && onlyAxis != k) continue;
        std::size_t cells = static_cast<std::size_t>(inMask(supportOnly, k) ? support.hi[k] - support.lo[k] : dims[k]);
        for (int j = 0; j < degree; ++j)
            if (j != k) cells *= static_cast<std::size_t>(support.hi[j] - support.lo[j]);
        work += cells;
    }
    if (4 * work > stride[degree]) return false;
    for (int k = 0; k < degree; ++k) {
        if (onlyAxis >= 0 && onlyAxis != k) continue;
        const bool narrow = inMask(supportOnly, k);
        messageFromSlice<Op>(table, dims, stride, degree, in, support, k, narrow ? support.lo[k] : 0,
                             narrow ? support.hi[k] : dims[k], out[k]);
    }
    return true;
}

// The dense walk per instruction set. Only where the CPU has the ISA are
// the wide ones called (selectedIsa); the portable one is the build's
// baseline (SSE2 on x86-64) and gives what every build gave before.
using DenseFn = void (*)(const double*, const int*, int, const double* const*, double* const*, double*, int);

#define FGC_DENSE_ENTRY(NAME, ATTR, OP)                                                                    \
    ATTR void NAME(const double* table, const int* dims, int degree, const double* const* in,              \
                   double* const* out, double* scratch, int onlyAxis) {                                    \
        denseMessages<OP>(table, dims, degree, in, out, scratch, onlyAxis);                                \
    }

FGC_DENSE_ENTRY(denseSumPortable, , SumOp)
FGC_DENSE_ENTRY(denseMaxPortable, , MaxOp)
#if defined(__x86_64__) && defined(__GNUC__)
#define FGC_KERNEL_WIDE 1
// AVX2 with FMA (the sum's multiply-adds contract into fused ones: last-bit
// differences from the portable code); AVX-512 with 512-bit vectors.
#define FGC_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define FGC_TARGET_AVX512 __attribute__((target("avx512f,avx512dq,avx512vl,avx2,fma,prefer-vector-width=512")))
FGC_DENSE_ENTRY(denseSumAvx2, FGC_TARGET_AVX2, SumOp)
FGC_DENSE_ENTRY(denseMaxAvx2, FGC_TARGET_AVX2, MaxOp)
FGC_DENSE_ENTRY(denseSumAvx512, FGC_TARGET_AVX512, SumOp)
FGC_DENSE_ENTRY(denseMaxAvx512, FGC_TARGET_AVX512, MaxOp)
#endif

DenseFn denseFor(SumOp, Isa isa) {
#ifdef FGC_KERNEL_WIDE
    if (isa == Isa::Avx512) return &denseSumAvx512;
    if (isa == Isa::Avx2) return &denseSumAvx2;
#endif
    (void)isa;
    return &denseSumPortable;
}
DenseFn denseFor(MaxOp, Isa isa) {
#ifdef FGC_KERNEL_WIDE
    if (isa == Isa::Avx512) return &denseMaxAvx512;
    if (isa == Isa::Avx2) return &denseMaxAvx2;
#endif
    (void)isa;
    return &denseMaxPortable;
}

Isa detectIsa() {
#ifdef FGC_KERNEL_WIDE
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
        return Isa::Avx512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Isa::Avx2;
#endif
    return Isa::Portable;
}

// The ISA in use: the CPU's widest, or a narrower one named by the
// environment variable FGC_KERNEL_ISA (portable, avx2, avx512) at the first
// call, or by setIsa().
Isa initialIsa() {
    Isa isa = detectIsa();
    if (const char* env = std::getenv("FGC_KERNEL_ISA")) {
        for (Isa candidate : {Isa::Portable, Isa::Avx2, Isa::Avx512})
            if (std::strcmp(env, isaName(candidate)) == 0 && candidate <= isa) isa = candidate;
    }
    return isa;
}

std::atomic<int>& selectedIsa() {
    static std::atomic<int> isa{static_cast<int>(initialIsa())};
    return isa;
}

template <class Op>
void messages(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
              double* scratch, int onlyAxis, std::uint64_t supportOnly) {
    if (!slicedMessages<Op>(table, dims, degree, in, out, onlyAxis, supportOnly))
        denseFor(Op{}, activeIsa())(table, dims, degree, in, out, scratch, onlyAxis);
}

}  // namespace

const char* isaName(Isa isa) {
    switch (isa) {
    case Isa::Avx2: return "avx2";
    case Isa::Avx512: return "avx512";
    case Isa::Portable: break;
    }
    return "portable";
}

Isa supportedIsa() {
    static const Isa isa = detectIsa();
    return isa;
}

Isa activeIsa() { return static_cast<Isa>(selectedIsa().load(std::memory_order_relaxed)); }

bool setIsa(Isa isa) {
    if (isa > supportedIsa()) return false;
    selectedIsa().store(static_cast<int>(isa), std::memory_order_relaxed);
    return true;
}

std::size_t scratchSize(const int* dims, int degree) {
    if (degree <= 1) return 0;
    std::size_t total = 0, s = 1;
    std::size_t sPrev = 1;
    for (int k = 0; k + 1 < degree; ++k) {
        sPrev = s;
        s *= static_cast<std::size_t>(dims[k]);
        if (k + 1 >= 2) total += s;  // W_{k+1}
    }
    // s = s_{d-1}, sPrev = s_{d-2}: the two ping-pong buffers.
    total += s + sPrev;
    // For factorProduct: the full outer product of d-1 messages is W_{d-1}
    // (already counted) plus the belief written in place; nothing extra.
    return total;
}

void sumProduct(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
                double* scratch, int onlyAxis, std::uint64_t supportOnly) {
    messages<SumOp>(table, dims, degree, in, out, scratch, onlyAxis, supportOnly);
}

void maxProduct(const double* table, const int* dims, int degree, const double* const* in, double* const* out,
                double* scratch, int onlyAxis, std::uint64_t supportOnly) {
    messages<MaxOp>(table, dims, degree, in, out, scratch, onlyAxis, supportOnly);
}

void factorProduct(const double* table, const int* dims, int degree, const double* const* in, double* b,
                   double* scratch) {
    if (degree <= 0) {
        b[0] = table[0];
        return;
    }
    // Build W_{d-1} = m_0 (x) ... (x) m_{d-2} by repeated outer products
    // (ping-pong in scratch), then b[x * s + i] = t[x * s + i] * W[i] * m_{d-1}(x).
    const double* w = in[0];
    std::size_t size = static_cast<std::size_t>(dims[0]);
    double* bufs[2] = {scratch, nullptr};
    std::size_t total = 1;
    for (int k = 0; k + 1 < degree; ++k) total *= static_cast<std::size_t>(dims[k]);
    bufs[1] = scratch + total;
    if (degree == 1) {
        w = nullptr;
        size = 1;
    }
    int which = 0;
    for (int k = 1; k + 1 < degree; ++k) {
        outerProduct(w, size, in[k], dims[k], bufs[which]);
        w = bufs[which];
        size *= static_cast<std::size_t>(dims[k]);
        which ^= 1;
    }
    const double* last = in[degree - 1];
    for (int x = 0; x < dims[degree - 1]; ++x) {
        const double mx = last[x];
        const double* t = table + static_cast<std::size_t>(x) * size;
        double* d = b + static_cast<std::size_t>(x) * size;
        if (w) {
#pragma omp simd
            for (std::size_t i = 0; i < size; ++i) d[i] = t[i] * w[i] * mx;
        } else {
            d[0] = t[0] * mx;
        }
    }
}

}  // namespace FactorKernels
