#include "openblas_kernel.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace poise_tools {

void useFastOpenBlasKernel(char** argv) {
  // One BLAS thread unless the user says otherwise: MUMPS is sequential and its fronts are
  // small, and OpenBLAS's spinning threads halve the speed as soon as the cores are shared
  // (10-frame window under load: 2.7 s with one thread, 5.0 s with two; a batch runs several
  // solves at once).
  if (!std::getenv("OPENBLAS_NUM_THREADS")) {
    using SetThreads = void (*)(int);
    if (const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
    setenv("OPENBLAS_NUM_THREADS", "1", 0);
  }
  if (std::getenv("OPENBLAS_CORETYPE") || std::getenv("POISE_KEEP_BLAS_KERNEL")) return;
  // Looked up, not linked: the BLAS behind MUMPS may be another library.
  using CoreName = char* (*)();
  const auto corename = reinterpret_cast<CoreName>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  if (!corename || std::strcmp(corename(), "Prescott") != 0) return;
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return;
  // AVX2, not the AVX-512 "SkylakeX" kernels: those have a history of wrong results in
  // OpenBLAS 0.3.x releases; the Haswell ones gave iteration logs identical to Prescott's.
  setenv("OPENBLAS_CORETYPE", "Haswell", 1);
  execv("/proc/self/exe", argv);
  unsetenv("OPENBLAS_CORETYPE");  // exec failed: carry on with the kernel already loaded
}

}  // namespace poise_tools
