// Physical cleanup of a reference motion by trajectory optimization with contacts
// (docs/method.md): the solve and what it returns.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "poise/linear_solver_work.hpp"
#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "poise/scaling.hpp"
#include "poise/settings.hpp"
#include "poise/solution.hpp"
#include "poise/solve_status.hpp"

namespace poise {

struct SolverStep {
  double param = 0.0;                // rho or alpha
  int iterations = 0;
  double seconds = 0.0;
  double objective = 0.0;
  double complementarity_max = 0.0;  // largest complementarity product, reference units (8 kg, 0.5 m, 0.025 s)
  double eval_seconds = 0.0;
  double linear_solver_seconds = 0.0;
  LinearSolverWork linear_solver;    // MUMPS's factorizations, their time, fill and flops
  std::string ipopt_status;
  // The rate and frame count the step solved at: below the solve's own rate for the coarse
  // stage of a coarse-to-fine solve.
  double fps = 0.0;
  int frames = 0;
};

struct ProblemSize {
  int variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
};

struct CleanupProgress {
  int step = 0, steps = 0;  // continuation step (0-based) of how many
  int iteration = 0;        // Ipopt iteration within the step
  double objective = 0.0;
  double infeasibility = 0.0;
  double fraction = 0.0;    // rough overall fraction done, 0..1
};
// Return false to cancel.
using CleanupProgressFn = std::function<bool(const CleanupProgress&)>;

// The solver's last point with its multipliers, kept so that a following edit increment of the
// same size starts warm (opaque here; sdk/src/solver/continuation.hpp).
struct SolverState;

struct CleanupResult {
  // Solved when every step reached the solver's optimal status; otherwise the best point
  // found is kept.
  SolveStatus status = SolveStatus::Failed;
  std::string message;
  Solution solution;
  std::vector<SolverStep> steps;
  Scaling scaling;
  ProblemSize size;
  PhysicsSettings physics;  // with the cyclic offset actually used
  // The frames optimized, as the solve saw them (cyclic: without the next cycle's first
  // frame; moved by ground_shift_m): deviations and the input's residuals refer to these.
  LinkTrajectory reference;
  double ground_shift_m = 0.0;
  double total_seconds = 0.0;
  int total_iterations = 0;
  // The objective at the result, term by term (weighted; SI-valued except "complementarity").
  std::vector<std::pair<std::string, double>> objective_terms;
  std::string blas_kernel;  // blasKernelName() during the solve
  std::shared_ptr<const SolverState> solver_state;
  bool solved() const { return status == SolveStatus::Solved; }
  // MUMPS's work over all steps (uncounted when no step was counted).
  LinearSolverWork linearSolverWork() const {
    LinearSolverWork w;
    for (const SolverStep& s : steps) w.add(s.linear_solver);
    return w;
  }
};

CleanupResult cleanup(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options,
                      const CleanupProgressFn& progress = {});

}  // namespace poise
