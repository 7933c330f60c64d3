// Picks OpenBLAS's AVX2 kernels where Debian's OpenBLAS would run its slowest ones, and one
// BLAS thread unless OPENBLAS_NUM_THREADS says otherwise.
#pragma once

namespace poise_tools {

// Debian 12's OpenBLAS (0.3.21) does not recognise processors newer than itself (Sapphire
// Rapids, for one) and falls back to its Prescott (SSE3) kernels: dgemm 7 GFLOPS instead of
// 27-32 with the Haswell (AVX2) ones on this machine, and MUMPS's factorization 2x slower
// (docs/blas.md). OpenBLAS reads OPENBLAS_CORETYPE only when it loads, so a program that
// finds the fallback on an AVX2+FMA processor sets it and executes itself again, once.
// Nothing happens when OPENBLAS_CORETYPE is already set (the user's choice stands), when
// POISE_KEEP_BLAS_KERNEL is set, when the BLAS is not OpenBLAS, or when exec fails.
void useFastOpenBlasKernel(char** argv);

}  // namespace poise_tools
