// Motion editing by continuation: small warm-started increments from a solved cycle.
#include "poise/edit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "editing/cycle_geometry.hpp"
#include "formulation/cleanup_problem.hpp"
#include "solver/continuation.hpp"

namespace poise {

using namespace editing;

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

namespace solver {

bool insertIncrementRetry(std::vector<EditParameters>& plan, size_t i, const EditParameters& good, int& retries) {
  if (i >= plan.size() || retries >= kIncrementRetries) return false;
  const EditParameters& failed = plan[i];
  EditParameters half;
  half.slope_deg = 0.5 * (good.slope_deg + failed.slope_deg);
  half.heading_deg = 0.5 * (good.heading_deg + failed.heading_deg);
  half.stride_m = 0.5 * (good.stride_m + failed.stride_m);
  half.frames = static_cast<int>(std::lround(0.5 * (good.frames + failed.frames)));
  auto same = [](const EditParameters& a, const EditParameters& b) {
    return a.slope_deg == b.slope_deg && a.heading_deg == b.heading_deg && a.stride_m == b.stride_m &&
           a.frames == b.frames;
  };
  if (same(half, failed) || same(half, good)) return false;
  plan.insert(plan.begin() + static_cast<std::ptrdiff_t>(i), half);
  ++retries;
  return true;
}

}  // namespace solver

EditResult editCycle(const Rig& rig, const EditBase& base, const CleanupResult& start,
                     const EditParameters& start_params, const EditOptions& options,
                     const CleanupProgressFn& progress) {
  const auto t0 = Clock::now();
  if (!start.physics.cyclic) bad("edit: the start motion is not cyclic (clean the clip with cyclic on first)");
  if (base.targets.frames() < 2) bad("edit: the base cycle is empty");
  validateEditParameters(start_params);
  validateEditParameters(options.target);
  for (double s : {options.slope_step_deg, options.heading_step_deg, options.stride_step_m})
    if (!(s > 0.0) || !std::isfinite(s)) bad("edit: increment sizes must be positive");
  if (options.frames_step < 1) bad("edit: frames_step must be at least 1");
  if (options.increment_schedule.empty()) bad("edit: the increment schedule is empty");
  validateCleanupOptions(rig, base.targets, options.solve);
  if (start.solution.trajectory.frames() < 2) bad("edit: the start motion is empty");

  EditResult out;
  out.base = baseParameters(base);
  // Absolute values to interpolate: stride and frames resolved against the clip's own.
  auto resolved = [&](EditParameters p) {
    if (p.stride_m <= 0.0) p.stride_m = out.base.stride_m;
    if (p.frames <= 0) p.frames = out.base.frames;
    return p;
  };
  const EditParameters from = resolved(start_params), to = resolved(options.target);
  if (start.solution.trajectory.frames() != from.frames)
    bad("edit: the start motion has " + std::to_string(start.solution.trajectory.frames()) +
        " frames but its parameters say " + std::to_string(from.frames));
  int n = 1;
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.slope_deg - from.slope_deg) / options.slope_step_deg - 1e-9)));
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.heading_deg - from.heading_deg) / options.heading_step_deg - 1e-9)));
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.stride_m - from.stride_m) / options.stride_step_m - 1e-9)));
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.frames - from.frames) / static_cast<double>(options.frames_step) - 1e-9)));

  const formulation::Units units{start.scaling.mass_kg, start.scaling.length_m, start.scaling.time_s};
  Solution current = start.solution;
  CyclicOffset current_offset = start.physics.offset;
  std::shared_ptr<const SolverState> state = start.solver_state;
  EditParameters reached = start_params;
  CleanupResult last = start;
  out.result = start;
  out.result.steps.clear();
  out.result.total_iterations = 0;
  // The increments' absolute parameters; a failed one may get a halfway value inserted before it.
  std::vector<EditParameters> plan;
  for (int i = 1; i <= n; ++i) {
    const double w = static_cast<double>(i) / n;
    EditParameters p;
    p.slope_deg = from.slope_deg + w * (to.slope_deg - from.slope_deg);
    p.heading_deg = from.heading_deg + w * (to.heading_deg - from.heading_deg);
    p.stride_m = from.stride_m + w * (to.stride_m - from.stride_m);
    p.frames = static_cast<int>(std::lround(from.frames + w * (to.frames - from.frames)));
    plan.push_back(p);
  }
  EditParameters solved_at = from;  // absolute, the last increment that solved
  int retries = 0;
  std::string retried;
  for (size_t k = 0; k < plan.size(); ++k) {
    const EditParameters p = plan[k];
    const int i = static_cast<int>(k) + 1;
    const int count = static_cast<int>(plan.size());  // grows when a retry is inserted

    SolveSettings opts = options.solve;
    opts.editing_objectives = true;
    opts.physics.cyclic = true;
    opts.offset_from_reference = false;
    opts.physics.gravity = editedGravity(base, p);
    opts.physics.offset = editedOffset(base, p);
    opts.target_frames.clear();
    if (options.solve.max_seconds > 0.0) {
      const double left = options.solve.max_seconds - std::chrono::duration<double>(Clock::now() - t0).count();
      opts.max_seconds = std::max(left, 1e-3);
    }
    const LinkTrajectory targets =
        p.frames == base.targets.frames() ? base.targets : timeWarpCycle(base.targets, base.offset, p.frames);
    const bool resized = current.trajectory.frames() != p.frames;
    // `current` stays the last optimum until this increment solves: a retry starts from it.
    const Solution warped = resized ? timeWarpCycle(current, current_offset, p.frames) : Solution{};
    const Solution init = bendCycle(rig, resized ? warped : current, current_offset, opts.physics.offset);

    formulation::CleanupProblem problem(rig, targets, opts, units, opts.physics.offset,
                                        formulation::ProblemStart{&init, base.offset});
    const nlp::Problem& nlp = problem.nlp();
    solver::IpoptStart warm;
    const bool warm_ok = state && !resized && state->variables == nlp.variableCount() && state->rows == nlp.rowCount();
    if (warm_ok) {
      warm = state->point;
      warm.x = nlp.initial();
    }
    const bool penalty = opts.method == ComplementarityMethod::ExactPenalty;
    const std::vector<double>& full = penalty ? opts.penalty_schedule : opts.relaxation_schedule;
    const std::vector<double>& schedule = warm_ok ? options.increment_schedule : full;
    if (warm_ok && penalty && schedule.front() > state->param)
      problem.shiftPenaltyMultipliers(schedule.front() - state->param, warm.x, warm.z_lower);
    CleanupResult r;
    r.blas_kernel = start.blas_kernel;
    r.scaling = start.scaling;
    r.ground_shift_m = start.ground_shift_m;
    r.physics = opts.physics;
    r.reference = targets;
    r.size = {nlp.variableCount(), nlp.rowCount(), static_cast<int>(nlp.jacobianRows().size()),
              static_cast<int>(nlp.hessianRows().size())};
    auto cb = [&](const CleanupProgress& pr) {
      if (!progress) return true;
      CleanupProgress q = pr;
      q.step = (i - 1);
      q.steps = count;
      q.fraction = ((i - 1) + pr.fraction) / count;
      return progress(q);
    };
    const auto ti = Clock::now();
    solver::runContinuation(problem, opts, schedule, warm, warm_ok, cb, r);
    r.solver_state = std::make_shared<SolverState>(SolverState{warm, nlp.variableCount(), nlp.rowCount(),
                                                             r.steps.empty() ? 0.0 : r.steps.back().param});
    EditIncrement inc;
    inc.params = p;
    inc.status = r.status;
    inc.seconds = std::chrono::duration<double>(Clock::now() - ti).count();
    for (const SolverStep& s : r.steps) {
      inc.iterations += s.iterations;
      inc.objective = s.objective;
    }
    out.increments.push_back(inc);
    out.result.steps.insert(out.result.steps.end(), r.steps.begin(), r.steps.end());
    out.result.total_iterations += r.total_iterations;
    const std::vector<SolverStep> steps = out.result.steps;
    const int total = out.result.total_iterations;
    out.result = r;
    out.result.steps = steps;
    out.result.total_iterations = total;
    if (!r.solved()) {
      // The last optimum (current, state) is untouched: retry from it with half the change.
      if (solver::cleanupRetryable(r) && solver::insertIncrementRetry(plan, k, solved_at, retries)) {
        out.increments.back().retried = true;
        char buf[160];
        std::snprintf(buf, sizeof buf, "%sincrement %d (%s) retried via slope %g, heading %g, stride %g, %d frames",
                      retried.empty() ? "" : "; ", i, r.steps.back().ipopt_status.c_str(), plan[k].slope_deg,
                      plan[k].heading_deg, plan[k].stride_m, plan[k].frames);
        retried += buf;
        --k;  // solve the inserted value next
        continue;
      }
      out.result.message = "increment " + std::to_string(i) + " of " + std::to_string(count) + ": " + r.message;
      break;
    }
    retries = 0;
    solved_at = p;
    reached = p;
    current = r.solution;
    current_offset = opts.physics.offset;
    state = r.solver_state;
  }
  // Parameters as the caller gave them: stride and frames 0 stay "the clip's own" if reached.
  out.params = reached;
  if (out.result.solved()) {
    out.params = options.target;
    out.result.message = std::to_string(plan.size()) + " increment" + (plan.size() == 1 ? "" : "s") +
                         ", every continuation step reached Ipopt's optimal status";
  }
  if (!retried.empty()) out.result.message += "; failed and retried with a smaller change: " + retried;
  out.result.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace poise
