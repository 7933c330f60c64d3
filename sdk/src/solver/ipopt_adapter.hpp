// Solves an nlp::Problem with Ipopt. The only file that includes Ipopt. Debian's Ipopt uses
// sequential MUMPS, which is not thread-safe: every solve in the process holds one mutex.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "nlp/problem.hpp"
#include "poise/linear_solver_work.hpp"

namespace poise::solver {

struct IpoptSettings {
  int max_iterations = 3000;
  double max_seconds = 0.0;         // wall clock per solve; 0 = no limit
  double tolerance = 1e-8;          // Ipopt tol (scaled NLP error)
  double constraint_tolerance = 1e-8;
  int print_level = 0;
  bool warm_start = false;          // start from the multipliers of `start`
  // Ipopt's monotone barrier rule instead of the adaptive one. Wins on edit increments (a
  // warm start at full penalty from a nearby optimum), loses on cold solves and on the
  // cleanup's later steps (docs/editing.md, tools/bench/tried.md).
  bool monotone_mu = false;
  std::string mumps_ordering = "scotch";  // measured fastest at 45 frames (docs/solver.md)
};

struct IterationInfo {
  int iteration;
  double objective;
  double primal_infeasibility;
  double dual_infeasibility;
  double mu;
};

// Return false to stop the solve (cancel).
using IterationCallback = std::function<bool(const IterationInfo&)>;

struct IpoptStart {
  std::vector<double> x, z_lower, z_upper, lambda;  // empty: from the problem / zeros
};

struct IpoptResult {
  int status = 0;               // Ipopt's ApplicationReturnStatus value
  std::string status_name;      // "Solve_Succeeded", "Maximum_Iterations_Exceeded", ...
  bool optimal = false;         // Solve_Succeeded only
  bool cancelled = false;
  bool time_limit = false;
  int iterations = 0;
  double objective = 0.0;
  double seconds = 0.0;
  double eval_seconds = 0.0;          // function and derivative evaluations
  double linear_solver_seconds = 0.0; // factorizations and back-solves
  LinearSolverWork linear_solver;     // MUMPS's own figures (solver/mumps_counting.hpp)
  IpoptStart solution;          // the last iterate (the best point Ipopt had), with multipliers
};

IpoptResult solveWithIpopt(const nlp::Problem& problem, const IpoptStart& start, const IpoptSettings& settings,
                           const IterationCallback& on_iteration);

}  // namespace poise::solver
