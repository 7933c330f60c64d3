// The cleanup driver: builds the problem, runs the continuation (penalty weights up or
// relaxation bounds down), each step warm-started from the last, and reports every step.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "formulation/cleanup_problem.hpp"
#include "poise/blas_kernel.hpp"
#include "poise/cleanup.hpp"
#include "poise/error.hpp"
#include "solver/cleanup_from.hpp"
#include "solver/coarse_to_fine.hpp"
#include "solver/continuation.hpp"

namespace poise {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

void validateCleanupOptions(const Rig& rig, const LinkTrajectory& ref, const SolveSettings& o) {
  auto bad = [](const std::string& m) { throw Error(ErrorCode::InvalidArgument, "cleanup: " + m); };
  if (rig.links.size() != static_cast<size_t>(kLinkCount)) bad("the rig is not the 20-link rig");
  for (int t = 0; t < ref.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l)
      if (!ref.pose(t, l).p.allFinite() || !ref.pose(t, l).q.coeffs().allFinite())
        bad("the reference has non-finite values at frame " + std::to_string(t));
  validateSettings(o);
}

namespace solver {

bool continuationStepUsable(const IpoptResult& r, bool last) {
  return r.optimal || (!last && r.status_name == "Solved_To_Acceptable_Level");
}

bool retryableIpoptStatus(const std::string& status_name) {
  for (const char* s : {"Restoration_Failed", "Error_In_Step_Computation", "Diverging_Iterates",
                        "Infeasible_Problem_Detected", "Search_Direction_Becomes_Too_Small"})
    if (status_name == s) return true;
  return false;
}

bool continuationStepRetryable(const IpoptResult& r) {
  return !r.cancelled && !r.time_limit && retryableIpoptStatus(r.status_name);
}

bool cleanupRetryable(const CleanupResult& r) {
  return !r.solved() && r.status != SolveStatus::Cancelled && r.status != SolveStatus::TimeLimit && !r.steps.empty() &&
         retryableIpoptStatus(r.steps.back().ipopt_status);
}

bool insertContinuationRetry(std::vector<double>& plan, size_t step, int& retries) {
  if (step == 0 || step >= plan.size() || retries >= kContinuationRetries) return false;
  const double good = plan[step - 1], failed = plan[step];
  if (!(good > 0.0) || !(failed > 0.0)) return false;
  plan.insert(plan.begin() + static_cast<std::ptrdiff_t>(step), std::sqrt(good * failed));
  ++retries;
  return true;
}

void runContinuation(formulation::CleanupProblem& problem, const SolveSettings& options,
                     const std::vector<double>& schedule, IpoptStart& start, bool warm_first,
                     const CleanupProgressFn& progress, CleanupResult& result) {
  const auto t0 = Clock::now();
  const nlp::Problem& nlp = problem.nlp();
  const bool penalty = options.method == ComplementarityMethod::ExactPenalty;
  result.status = SolveStatus::Solved;
  std::string acceptable_steps, retried;
  // The schedule as run: a failed step may get smaller increases inserted before it.
  std::vector<double> plan = schedule;
  int retries = 0;
  for (size_t step = 0; step < plan.size(); ++step) {
    if (penalty) {
      problem.setPenalty(plan[step]);
      if (step > 0) problem.shiftPenaltyMultipliers(plan[step] - plan[step - 1], start.x, start.z_lower);
    } else {
      problem.setRelaxation(plan[step]);
    }
    solver::IpoptSettings s;
    s.max_iterations = options.max_iterations;
    s.tolerance = options.tolerance;
    // The caller's start is warm only for an edit increment: the last increment's optimum,
    // at full penalty. There the adaptive barrier rule drives mu to 1e-11 and back, each time
    // with a Hessian shift of 1 to 100 (primal steps of 1e-3 for 40 iterations), so that one
    // step runs the monotone rule (docs/editing.md); later steps start from this call's own.
    const bool warm_from_caller = step == 0 && warm_first && !start.lambda.empty();
    s.warm_start = step > 0 || warm_from_caller;
    s.monotone_mu = warm_from_caller;
    if (options.max_seconds > 0.0) {
      const double left = options.max_seconds - std::chrono::duration<double>(Clock::now() - t0).count();
      s.max_seconds = std::max(left, 1e-3);
    }
    const int steps = static_cast<int>(plan.size());
    auto cb = [&](const solver::IterationInfo& it) {
      if (!progress) return true;
      CleanupProgress p;
      p.step = static_cast<int>(step);
      p.steps = steps;
      p.iteration = it.iteration;
      p.objective = it.objective;
      p.infeasibility = it.primal_infeasibility;
      p.fraction = (step + std::min(1.0, it.iteration / 200.0)) / steps;
      return progress(p);
    };
    solver::IpoptResult r = solver::solveWithIpopt(nlp, start, s, cb);
    SolverStep rec;
    rec.param = plan[step];
    rec.iterations = r.iterations;
    rec.seconds = r.seconds;
    rec.objective = r.objective;
    rec.eval_seconds = r.eval_seconds;
    rec.linear_solver_seconds = r.linear_solver_seconds;
    rec.linear_solver = r.linear_solver;
    rec.ipopt_status = r.status_name;
    if (!r.solution.x.empty()) rec.complementarity_max = problem.complementarityMax(r.solution.x.data());
    const bool usable = continuationStepUsable(r, step + 1 == plan.size());
    if (!r.optimal && usable) acceptable_steps += (acceptable_steps.empty() ? "" : ", ") + std::to_string(step + 1);
    // A failed later step keeps the last optimal point: its iterate may be far from feasible.
    const bool keep_previous = !usable && step > 0 && !start.x.empty();
    if (!r.solution.x.empty() && !keep_previous) start = r.solution;
    result.steps.push_back(rec);
    result.total_iterations += r.iterations;
    if (usable) retries = 0;
    if (!usable && keep_previous && continuationStepRetryable(r)) {
      const double failed = plan[step];
      if (insertContinuationRetry(plan, step, retries)) {
        // Back to the last optimum's multipliers: the next pass shifts them for the new value.
        if (penalty) problem.shiftPenaltyMultipliers(plan[step - 1] - failed, start.x, start.z_lower);
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s%g (%s, retried via %g)", retried.empty() ? "" : "; ", failed,
                      r.status_name.c_str(), plan[step]);
        retried += buf;
        result.steps.back().ipopt_status += " (retried with a smaller increase)";
        --step;  // run the inserted value next
        continue;
      }
    }
    if (!usable) {
      result.status = r.cancelled ? SolveStatus::Cancelled : r.time_limit ? SolveStatus::TimeLimit
                    : r.status_name == "Maximum_Iterations_Exceeded" ? SolveStatus::MaxIterations
                    : r.status_name == "Solved_To_Acceptable_Level" ? SolveStatus::Acceptable
                    : r.status_name == "Restoration_Failed" ? SolveStatus::RestorationFailed : SolveStatus::Failed;
      result.message = "continuation step " + std::to_string(step + 1) + " of " + std::to_string(steps) +
                       " ended with Ipopt status " + r.status_name +
                       (keep_previous ? "; the result is the optimum of step " + std::to_string(step)
                                      : "; the result is its last iterate");
      break;
    }
  }
  if (result.solved())
    result.message = acceptable_steps.empty() ? "every continuation step reached Ipopt's optimal status"
                     : "the last continuation step reached Ipopt's optimal status (step " + acceptable_steps +
                           " stopped at its acceptable level)";
  if (!retried.empty()) result.message += "; failed and retried with a smaller increase: " + retried;
  const std::vector<double>& x = start.x.empty() ? nlp.initial() : start.x;
  result.solution = problem.solution(x.data());
  result.objective_terms.clear();
  for (int g = 0; g < nlp.groupCount(); ++g)
    result.objective_terms.push_back({nlp.groupName(g), nlp.groupObjective(x.data(), g)});
}

}  // namespace solver

namespace {

CleanupResult solveCleanup(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options,
                           const Solution* start_motion, const std::vector<char>& held_frames,
                           const CleanupProgressFn& progress) {
  validateCleanupOptions(rig, reference, options);
  const auto t0 = Clock::now();
  CleanupResult result;
  result.blas_kernel = blasKernelName();
  result.physics = options.physics;

  // Cyclic with the offset from the reference: the reference's last frame is the first frame
  // of the next cycle; it fixes the offset and is not optimized.
  LinkTrajectory frames = reference;
  if (options.physics.cyclic && options.offset_from_reference) {
    result.physics.offset = cyclicOffsetFromReference(reference);
    frames = LinkTrajectory(reference.frames() - 1, reference.dt());
    for (int t = 0; t < frames.frames(); ++t) frames.setFrame(t, reference.frame(t));
  }
  if (options.ground_from_frames) {
    result.ground_shift_m = -frames.lowestFootCorner(rig);
    frames.raise(result.ground_shift_m);
  }
  result.reference = frames;

  result.scaling = options.scaling ? fitScaling(rig, frames, options.physics, options.weights) : Scaling{false, 1.0, 1.0, 1.0};
  if (options.scaling && options.unit_mass_kg > 0.0 && options.unit_length_m > 0.0 && options.unit_time_s > 0.0)
    result.scaling = Scaling{true, options.unit_mass_kg, options.unit_length_m, options.unit_time_s};
  formulation::Units units{result.scaling.mass_kg, result.scaling.length_m, result.scaling.time_s};
  SolveSettings opts = options;
  opts.physics = result.physics;
  formulation::CleanupProblem problem(rig, frames, opts, units, result.physics.offset,
                                      formulation::ProblemStart{start_motion, {}}, held_frames);
  const nlp::Problem& nlp = problem.nlp();
  result.size = {nlp.variableCount(), nlp.rowCount(), static_cast<int>(nlp.jacobianRows().size()),
                 static_cast<int>(nlp.hessianRows().size())};

  const bool penalty = options.method == ComplementarityMethod::ExactPenalty;
  const std::vector<double>& schedule = penalty ? options.penalty_schedule : options.relaxation_schedule;
  const int total_steps = static_cast<int>(schedule.size());
  // The progress of a stage of `count` steps from step `first`, as steps of the whole schedule.
  auto stageProgress = [&](int first, int count) -> CleanupProgressFn {
    if (!progress) return {};
    return [&progress, first, count, total_steps](const CleanupProgress& p) {
      CleanupProgress q = p;
      q.step = first + p.step;
      q.steps = total_steps;
      q.fraction = (first + p.fraction * count) / total_steps;
      return progress(q);
    };
  };
  auto tagSteps = [&](size_t from, double dt, int count) {
    for (size_t i = from; i < result.steps.size(); ++i) {
      result.steps[i].fps = 1.0 / dt;
      result.steps[i].frames = count;
    }
  };

  solver::IpoptStart start;
  std::vector<double> fine_schedule = schedule;
  const bool coarse_applies = opts.coarse_fps > 0.0 && total_steps > opts.fine_steps &&
                              !options.editing_objectives && options.target_frames.empty();
  const solver::CoarseGrid grid = coarse_applies ? solver::coarseGrid(frames.frames(), frames.dt(),
                                                                      result.physics.cyclic, opts.coarse_fps)
                                                 : solver::CoarseGrid{};
  std::string coarse_note;
  if (grid.frames > 0) {
    const int split = total_steps - opts.fine_steps;
    const std::vector<double> coarse_schedule(schedule.begin(), schedule.begin() + split);
    const LinkTrajectory coarse_ref = solver::coarseReference(frames, grid, result.physics.cyclic, result.physics.offset);
    formulation::CleanupProblem coarse(rig, coarse_ref, opts, units, result.physics.offset);
    CleanupResult stage;
    solver::IpoptStart coarse_point;
    solver::runContinuation(coarse, opts, coarse_schedule, coarse_point, false, stageProgress(0, split), stage);
    result.steps = stage.steps;
    result.total_iterations = stage.total_iterations;
    tagSteps(0, grid.dt, grid.frames);
    char buf[160];
    std::snprintf(buf, sizeof buf, "steps 1-%d at %.4g fps (%d frames)", split, 1.0 / grid.dt, grid.frames);
    coarse_note = buf;
    if (!coarse_point.x.empty())
      start = solver::interpolateStart(rig, coarse, problem, coarse_point.x, grid.dt, frames.dt(), result.physics.offset);
    if (stage.solved()) {
      fine_schedule.assign(schedule.begin() + split, schedule.end());
      // The start carries no multipliers: from an interpolated point Ipopt's own
      // initialization converges sooner than the coarse multipliers carried over would
      // (docs/benchmarks.md).
    } else if (stage.status == SolveStatus::Cancelled || stage.status == SolveStatus::TimeLimit) {
      // Stopped: the coarse stage's point, carried to the solve's rate, is the result.
      result.status = stage.status;
      result.message = stage.message + " (coarse to fine: " + coarse_note + ")";
      const std::vector<double>& x = start.x.empty() ? nlp.initial() : start.x;
      result.solution = problem.solution(x.data());
      for (int g = 0; g < nlp.groupCount(); ++g)
        result.objective_terms.push_back({nlp.groupName(g), nlp.groupObjective(x.data(), g)});
      result.solver_state = std::make_shared<SolverState>(
          SolverState{start, nlp.variableCount(), nlp.rowCount(), stage.steps.empty() ? 0.0 : stage.steps.back().param});
      result.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return result;
    } else {
      // The coarse stage failed: the whole schedule at the solve's rate, from the reference.
      coarse_note += " failed (" + stage.message + "); solved again at the solve's rate";
      start = solver::IpoptStart{};
    }
  }
  SolveSettings fine_opts = opts;
  if (options.max_seconds > 0.0)
    fine_opts.max_seconds = std::max(options.max_seconds - std::chrono::duration<double>(Clock::now() - t0).count(), 1e-3);
  const size_t fine_first = result.steps.size();
  const int fine_offset = total_steps - static_cast<int>(fine_schedule.size());
  solver::runContinuation(problem, fine_opts, fine_schedule, start, false,
                          stageProgress(fine_offset, static_cast<int>(fine_schedule.size())), result);
  tagSteps(fine_first, frames.dt(), frames.frames());
  if (!coarse_note.empty()) result.message += "; coarse to fine: " + coarse_note;
  result.solver_state = std::make_shared<SolverState>(SolverState{start, nlp.variableCount(), nlp.rowCount(),
                                                                  result.steps.empty() ? 0.0 : result.steps.back().param});
  result.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace

CleanupResult cleanup(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options,
                      const CleanupProgressFn& progress) {
  return solveCleanup(rig, reference, options, nullptr, {}, progress);
}

CleanupResult cleanupFrom(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options,
                          const Solution& start, const std::vector<char>& held_frames,
                          const CleanupProgressFn& progress) {
  if (options.physics.cyclic) throw Error(ErrorCode::InvalidArgument, "cleanup: a start motion is for non-cyclic solves");
  if (start.trajectory.frames() != reference.frames())
    throw Error(ErrorCode::InvalidArgument, "cleanup: the start motion has " + std::to_string(start.trajectory.frames()) +
                                                " frames, the reference " + std::to_string(reference.frames()));
  SolveSettings o = options;
  o.ground_from_frames = false;  // the start stands on the reference's ground as given
  return solveCleanup(rig, reference, o, &start, held_frames, progress);
}

}  // namespace poise
