// Which dense kernels MUMPS runs on: it decides most of a solve's time (docs/blas.md).
#include <dlfcn.h>

#include <string>

#include "poise/blas_kernel.hpp"

namespace poise {

std::string blasKernelName() {
  // Looked up, not linked: the BLAS behind MUMPS is whatever the system provides.
  using CoreName = char* (*)();
  const auto corename = reinterpret_cast<CoreName>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  if (!corename) return "not OpenBLAS";
  std::string name = std::string("OpenBLAS ") + corename();
  __builtin_cpu_init();
  if (name == "OpenBLAS Prescott" && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    name += " (fallback on an AVX2 processor: set OPENBLAS_CORETYPE=Haswell before loading Poise, about 2x faster)";
  return name;
}

}  // namespace poise
