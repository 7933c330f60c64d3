#include "solver/mumps_counting.hpp"

#include <dlfcn.h>
#include <dmumps_c.h>

#include <chrono>

namespace poise::solver {

namespace {

thread_local LinearSolverWork* t_work = nullptr;
thread_local bool t_seen = false;  // the interposer ran during this thread's counting

// MUMPS's "negative means millions" convention for its 32-bit size figures.
long long entries(int infog) { return infog >= 0 ? infog : -1000000LL * infog; }

}  // namespace

MumpsCounting::MumpsCounting(LinearSolverWork& work) : work_(work), previous_(t_work) {
  work_ = LinearSolverWork{};
  work_.factorizations = 0;
  t_seen = false;
  t_work = &work_;
}

MumpsCounting::~MumpsCounting() {
  if (!t_seen) work_.factorizations = -1;
  t_work = previous_;
}

}  // namespace poise::solver

// The interposed entry point (exported: capi/libpoise.map, sdk/CMakeLists.txt). Job 2 is a
// numeric factorization; jobs 4-6 include one.
extern "C" __attribute__((visibility("default"))) void dmumps_c(DMUMPS_STRUC_C* id) {
  using Entry = void (*)(DMUMPS_STRUC_C*);
  static const Entry real = reinterpret_cast<Entry>(dlsym(RTLD_NEXT, "dmumps_c"));
  if (!real) {  // cannot happen while Ipopt (which links MUMPS) is loaded; an error, not a crash
    id->info[0] = id->infog[0] = -999;
    return;
  }
  poise::LinearSolverWork* w = poise::solver::t_work;
  const int job = id->job;
  const bool factorizes = job == 2 || job == 4 || job == 5 || job == 6;
  if (!w) return real(id);
  poise::solver::t_seen = true;
  if (!factorizes) return real(id);
  const auto t0 = std::chrono::steady_clock::now();
  real(id);
  w->factorization_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++w->factorizations;
  if (id->infog[0] < 0) return;  // failed (Ipopt retries with more workspace): its figures are not set
  w->factorization_flops += id->rinfog[2];                                   // RINFOG(3)
  const long long e = poise::solver::entries(id->infog[28]);                 // INFOG(29)
  if (e > w->factor_entries) w->factor_entries = e;
  if (id->infog[10] > w->max_front_size) w->max_front_size = id->infog[10];  // INFOG(11)
}
