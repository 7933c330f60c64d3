// What the linear solver (MUMPS) did during a solve, in its own figures: how often it
// factorized the KKT matrix, how long that took, how large the factors were and how much
// arithmetic they cost (docs/report.md, "solver"). Counted by the solver adapter.
#pragma once

namespace poise {

struct LinearSolverWork {
  // Numeric factorizations of the KKT matrix (one per Ipopt iteration, plus one for each
  // inertia correction); -1 when the adapter could not see MUMPS's calls (below).
  int factorizations = -1;
  double factorization_seconds = 0.0;  // wall clock inside those factorizations
  double factorization_flops = 0.0;    // MUMPS RINFOG(3), summed over the factorizations
  long long factor_entries = 0;        // MUMPS INFOG(29), the largest of one factorization
  int max_front_size = 0;              // MUMPS INFOG(11): order of the largest frontal matrix

  bool counted() const { return factorizations >= 0; }
  // Adds another solve's work: counts and sums add, sizes take the larger.
  void add(const LinearSolverWork& o) {
    if (!o.counted()) return;
    factorizations = (counted() ? factorizations : 0) + o.factorizations;
    factorization_seconds += o.factorization_seconds;
    factorization_flops += o.factorization_flops;
    if (o.factor_entries > factor_entries) factor_entries = o.factor_entries;
    if (o.max_front_size > max_front_size) max_front_size = o.max_front_size;
  }
};

}  // namespace poise
