// Which dense linear-algebra kernels the solver runs on.
#pragma once
#include <string>

namespace poise {

// The dense kernels in use, e.g. "OpenBLAS Haswell"; names the slow fallback of Debian's
// OpenBLAS on processors it does not know, with the remedy.
std::string blasKernelName();

}  // namespace poise
