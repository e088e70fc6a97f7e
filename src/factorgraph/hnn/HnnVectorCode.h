#pragma once

// The HNN's inner loops (contractions, F's learning) are compiled three
// times, for AVX-512, AVX2 and the build's baseline, and the loader picks
// the widest the CPU has (GCC's function multi-versioning). None of the
// clones uses fused multiply-adds, and the loops are elementwise, so every
// clone computes the same bits: a world's results do not depend on the
// machine it ran on.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define FGC_HNN_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FGC_HNN_VECTOR_CLONES
#endif
