#pragma once

#include <cstddef>
#include <cstdint>

// Factor-to-variable message kernels (eq. A.8), sum-product and max-product.
//
// Table layout: first axis fastest, stride s_k = c_0 * ... * c_{k-1}.
//
// Scheme (all d outgoing messages of a factor with N entries in O(N) work,
// i.e. O(N / d) per message): with W_k = m_0 (x) ... (x) m_{k-1} the outer
// product of the incoming messages of the axes faster than k (size s_k), and
// P_k the table contracted with the incoming messages of the axes slower
// than k (size s_{k+1}; P_{d-1} = table), the message for axis k is
//     out_k(x) = sum_i P_k[x * s_k + i] * W_k[i]
// and P_{k-1} = sum_x m_k(x) * P_k[x * s_k + ...]. Both read the same
// contiguous block of s_k entries, so one fused, branch-free, unit-stride
// loop per block gives a dot product and an axpy at once. Only the first
// step touches all N entries; the later ones work on shrinking partial sums.
// No per-entry index arithmetic is done. Max-product replaces + by max
// (valid because all factors are >= 0).
namespace FactorKernels {

// Highest factor degree the kernels (and CompiledGraph) accept.
constexpr int kMaxDegree = 64;

// The instruction sets the dense walk has code for. It runs with the
// widest the CPU has unless the environment variable FGC_KERNEL_ISA
// (portable, avx2, avx512) or setIsa() picks a narrower one. Portable is
// the build's baseline (SSE2 on x86-64). Max-product gives the same bits
// on every path (max and a product per entry do not depend on the order);
// sum-product differs in the last bits (other summation order, fused
// multiply-adds): within 1e-13 relative of the portable result.
enum class Isa { Portable = 0, Avx2 = 1, Avx512 = 2 };
Isa supportedIsa();
Isa activeIsa();
// Selects the path for all later calls on every thread; false (nothing
// changed) when the CPU lacks it.
bool setIsa(Isa isa);
const char* isaName(Isa isa);

// Number of doubles of scratch space a call needs for a factor of this shape.
std::size_t scratchSize(const int* dims, int degree);

// in[k]: incoming (variable->factor) message for axis k, dims[k] entries.
// out[k]: destination of the outgoing message for axis k (unnormalised),
// all non-null; with onlyAxis >= 0 only out[onlyAxis] is used and written (used for CPD factors,
// whose messages each use a differently normalised table). out must not
// alias table, in or scratch.
// supportOnly (bit k for axis k): out[k] need only be right, up to its
// scale, where in[k] is non-zero; the sliced walk then computes it only for
// the states from in[k]'s first to its last non-zero entry and writes 0 at
// the others (the dense walk computes all of them). For callers that
// multiply out[k] by in[k]'s zeros anyway: BP when in[k] is a leaf's
// evidence (BPOptions::messagesToLeavesAtEvidence).
void sumProduct(const double* table, const int* dims, int degree, const double* const* in,
                double* const* out, double* scratch, int onlyAxis = -1, std::uint64_t supportOnly = 0);
void maxProduct(const double* table, const int* dims, int degree, const double* const* in,
                double* const* out, double* scratch, int onlyAxis = -1, std::uint64_t supportOnly = 0);

// b = table (.) (m_0 (x) m_1 (x) ... ), the unnormalised factor belief, in
// table memory order. scratch needs scratchSize() doubles.
void factorProduct(const double* table, const int* dims, int degree, const double* const* in, double* b,
                   double* scratch);

}  // namespace FactorKernels
