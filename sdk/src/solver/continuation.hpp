// The continuation shared by cleanup, edits and transitions: each penalty weight (or
// relaxation bound) of a schedule solved in turn, warm-started from the last.
#pragma once
#include <vector>

#include "formulation/cleanup_problem.hpp"
#include "poise/cleanup.hpp"
#include "poise/edit.hpp"
#include "solver/ipopt_adapter.hpp"

namespace poise {

struct SolverState {
  solver::IpoptStart point;
  int variables = 0, rows = 0;
  double param = 0.0;  // the schedule value it solved for
};

// Throws Error(InvalidArgument) naming what is wrong.
void validateCleanupOptions(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options);

namespace solver {
// Whether the continuation goes on from a step's result. A step before the last only starts
// the next, which is held to the full tolerance, so one that stops at Ipopt's acceptable level
// (a tiny step at a near-optimal point: a standing window's third step, at complementarity
// 1e-15, in one run of three) goes on; the last step must be optimal.
bool continuationStepUsable(const IpoptResult& result, bool last);

// A later step that fails in a way a smaller increase may avoid (Ipopt's restoration phase
// failed, the step computation failed, the iterates diverged or were declared infeasible) is
// retried from the last optimum: kContinuationRetries times per gap of the schedule, each
// time at the geometric mean of the last solved value and the one that failed, then on to the
// failed value again. Cancellation, time and iteration limits are never retried.
constexpr int kContinuationRetries = 2;
bool continuationStepRetryable(const IpoptResult& result);
// Inserts the retry value before plan[step] (step > 0) and returns true, or returns false
// when this gap has had its retries (`retries` counts them; reset it after a solved step).
bool insertContinuationRetry(std::vector<double>& plan, size_t step, int& retries);
// The same rule by Ipopt's status name alone (a recorded step's), and for a whole solve that
// failed: not cancelled or out of time, its last step failed that way.
bool retryableIpoptStatus(const std::string& status_name);
bool cleanupRetryable(const CleanupResult& result);

// An edit increment that failed that way is retried the same way, in parameter space: halfway
// between the last solved parameters (`good`) and the failed ones (plan[i]), at most
// kIncrementRetries times per gap. Inserts the halfway value before plan[i] and returns true,
// or returns false when the gap has had its retries or halving changes nothing (a one-frame
// step of the cycle length).
constexpr int kIncrementRetries = 2;
bool insertIncrementRetry(std::vector<EditParameters>& plan, size_t i, const EditParameters& good, int& retries);

// Solves `problem` for each value of `schedule`, from `start` (from its multipliers too when
// warm_first and it has them), appending to result.steps and setting status, message,
// solution and objective_terms. `start` ends as the last accepted point with its multipliers.
void runContinuation(formulation::CleanupProblem& problem, const SolveSettings& options,
                     const std::vector<double>& schedule, IpoptStart& start, bool warm_first,
                     const CleanupProgressFn& progress, CleanupResult& result);
}  // namespace solver

}  // namespace poise
