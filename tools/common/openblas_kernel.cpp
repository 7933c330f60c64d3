#include "openblas_kernel.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace poise_tools {

void useFastOpenBlasKernel(char** argv) {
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
