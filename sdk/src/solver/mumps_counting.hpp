// Counts MUMPS's work during one Ipopt solve (part of the solver adapter: the only other
// file that includes a MUMPS header). Ipopt 3.11 reports neither factorizations nor fill, so
// the adapter interposes MUMPS's entry point dmumps_c: libpoise (and any executable linking
// the SDK) defines it, the dynamic linker binds Ipopt's call to it, and it forwards to the
// real one (dlsym RTLD_NEXT), reading MUMPS's INFOG/RINFOG after each factorization.
#pragma once
#include "poise/linear_solver_work.hpp"

namespace poise::solver {

// While alive, this thread's MUMPS calls are counted into `work` (set to zero counts first).
// When no call reached the interposer (another copy of dmumps_c was bound first, e.g. by a
// host that loaded MUMPS globally before libpoise), `work` ends uncounted (factorizations -1).
class MumpsCounting {
 public:
  explicit MumpsCounting(LinearSolverWork& work);
  ~MumpsCounting();
  MumpsCounting(const MumpsCounting&) = delete;
  MumpsCounting& operator=(const MumpsCounting&) = delete;

 private:
  LinearSolverWork& work_;
  LinearSolverWork* previous_;
};

}  // namespace poise::solver
