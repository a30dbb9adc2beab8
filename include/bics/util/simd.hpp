#pragma once
// Pair sums over many sources (the kernels' inner loops) are written as loops that the compiler
// vectorizes, across sources (#pragma omp simd, the library is built with -fopenmp-simd and
// -fno-math-errno) or, in the screened two-wall sum, across the lanes of its radial table, and
// compiled for the baseline x86-64 as well as for x86-64-v3 (AVX2, FMA) and v4 (AVX-512), the
// version chosen at run time from the CPU (GCC's target_clones). A vectorized
// sum adds in another order than a scalar one, so results differ between CPUs by round-off;
// on one machine they are reproducible, whatever the number of ranks.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(BICS_NO_CLONES)
#define BICS_PAIR_KERNEL __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define BICS_PAIR_KERNEL
#endif
