// The assembled cleanup problem: sparse derivatives against finite differences of the whole
// NLP, and short real solves checked by the independent validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "formulation/cleanup_problem.hpp"
#include "poise/cleanup.hpp"
#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/validation.hpp"
#include "solver/continuation.hpp"
#include "sdk/default_retarget.hpp"
#include "sdk/derivative_check.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

using poise::test_clips::defaultRetarget;
using poise::test_clips::window;

void checkWholeProblem(const SolveSettings& o) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 5);
  formulation::Units units{8.0, 0.5, 0.025};
  formulation::CleanupProblem cp(r.rig, ref, o, units, cyclicOffsetFromReference(ref));
  cp.setPenalty(10.0);
  // 60 columns drawn at random.
  test_clips::expectDerivativesMatchFiniteDifferences(cp.nlp(), 5, [](std::mt19937& rng, int n) {
    std::uniform_int_distribution<int> pick(0, n - 1);
    std::vector<int> cols;
    for (int s = 0; s < 60; ++s) cols.push_back(pick(rng));
    return cols;
  });
}

}  // namespace

TEST(CleanupProblem, WholeProblemDerivativesPenaltyOpen) {
  SolveSettings o;
  checkWholeProblem(o);
}

TEST(CleanupProblem, WholeProblemDerivativesRelaxationCyclic) {
  SolveSettings o;
  o.method = ComplementarityMethod::Relaxation;
  o.physics.cyclic = true;
  checkWholeProblem(o);
}

// Raising the penalty weight changes the objective's gradient only in the pair variables, by
// exactly what shiftPenaltyMultipliers adds to their bound multipliers: a warm start stays
// dual feasible.
TEST(CleanupProblem, PenaltyMultiplierShiftMatchesTheGradientChange) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 4);
  SolveSettings o;
  formulation::CleanupProblem cp(r.rig, ref, o, formulation::Units{8.0, 0.5, 0.025}, CyclicOffset{});
  const nlp::Problem& p = cp.nlp();
  const int n = p.variableCount();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 0.3);
  std::vector<double> x = p.initial();
  for (double& v : x) v += u(rng);
  std::vector<double> g1(n), g2(n), z(n, 0.0);
  cp.setPenalty(1e3);
  p.gradient(x.data(), g1.data());
  cp.setPenalty(1e5);
  p.gradient(x.data(), g2.data());
  cp.shiftPenaltyMultipliers(1e5 - 1e3, x, z);
  int shifted = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(z[i], g2[i] - g1[i], 1e-8 * (1.0 + std::abs(g2[i]))) << "variable " << i;
    if (z[i] != 0.0) ++shifted;
  }
  EXPECT_EQ(shifted, 4 * 12 * static_cast<int>(r.rig.contacts.size()));  // 6 pairs per corner and frame
}

TEST(CleanupProblem, ScalingFitGivesCharacteristicUnitsOfTheBody) {
  const RetargetResult& r = defaultRetarget();
  const Scaling s = fitScaling(r.rig, r.reference, PhysicsSettings{}, ObjectiveWeights{});
  std::printf("scaling: %.3g kg, %.3g m, %.3g s\n", s.mass_kg, s.length_m, s.time_s);
  // The chapter's rounded fit for its rig at 60 Hz: 8 kg, 0.5 m, 0.025 s. Ours lands at about
  // 12.5 kg, 0.26 m, 0.08 s (docs/solver.md says why it differs).
  EXPECT_GT(s.mass_kg, 4.0);
  EXPECT_LT(s.mass_kg, 20.0);
  EXPECT_GT(s.length_m, 0.25);
  EXPECT_LT(s.length_m, 2.0);
  EXPECT_GT(s.time_s, 0.02);
  EXPECT_LT(s.time_s, 0.4);
  // The fit responds to the body: a heavier rig gives a heavier mass unit.
  Rig heavy = r.rig;
  for (RigLink& l : heavy.links) l.mass *= 2.0;
  heavy.total_mass *= 2.0;
  EXPECT_GT(fitScaling(heavy, r.reference, PhysicsSettings{}, ObjectiveWeights{}).mass_kg, s.mass_kg);
}

TEST(Cleanup, ShortStandingWindowSolvesAndValidates) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 0, 12);
  SolveSettings o;
  const CleanupResult res = cleanup(r.rig, ref, o);
  for (const SolverStep& s : res.steps)
    std::printf("rho %g: %d iterations, %.2f s, objective %.4g, compl %.2g, %s\n", s.param, s.iterations, s.seconds,
                s.objective, s.complementarity_max, s.ipopt_status.c_str());
  EXPECT_EQ(res.status, SolveStatus::Solved) << res.message;
  // MUMPS's own figures, counted by the adapter in an executable that links the SDK statically.
  const LinearSolverWork work = res.linearSolverWork();
  EXPECT_GE(work.factorizations, res.total_iterations);
  EXPECT_GT(work.factor_entries, 0);
  EXPECT_GT(work.factorization_flops, 0.0);
  EXPECT_GT(work.max_front_size, 0);
  for (const SolverStep& s : res.steps) EXPECT_GE(s.linear_solver.factorizations, s.iterations);
  const ResidualReport rr = checkResiduals(r.rig, res.solution, res.physics);
  std::printf("residuals: force %.3g bw, torque %.3g bwm, gap %.3g mm, penetration %.3g mm\n", rr.force_max_bw,
              rr.torque_max_bwm, rr.joint_gap_max_mm, rr.penetration_max_mm);
  EXPECT_LT(rr.force_max_bw, 1e-3);
  EXPECT_LT(rr.torque_max_bwm, 1e-3);
  EXPECT_LT(rr.joint_gap_max_mm, 0.1);
  EXPECT_LT(rr.penetration_max_mm, 1.0);
}

// Which step results the continuation goes on from: optimal always; acceptable only before
// the last step; nothing else.
TEST(Cleanup, ContinuationGoesOnFromAnAcceptableStepButNotFromAnAcceptableLastOne) {
  solver::IpoptResult r;
  r.optimal = true;
  r.status_name = "Solve_Succeeded";
  EXPECT_TRUE(solver::continuationStepUsable(r, false));
  EXPECT_TRUE(solver::continuationStepUsable(r, true));
  r.optimal = false;
  r.status_name = "Solved_To_Acceptable_Level";
  EXPECT_TRUE(solver::continuationStepUsable(r, false));
  EXPECT_FALSE(solver::continuationStepUsable(r, true));
  for (const char* failed : {"Maximum_Iterations_Exceeded", "Restoration_Failed", "Time_Limit_Exceeded",
                             "User_Requested_Stop", "Infeasible_Problem_Detected"}) {
    r.status_name = failed;
    EXPECT_FALSE(solver::continuationStepUsable(r, false)) << failed;
  }
}

// A later step that fails in the solver (the jog -> turning jog transition's rho 1e6 ended in
// Restoration_Failed) is retried from the last optimum with a smaller increase: twice per gap,
// at the geometric mean of what solved and what failed. Limits and cancellation never are.
TEST(Cleanup, ContinuationRetriesAFailedStepWithASmallerIncrease) {
  solver::IpoptResult r;
  for (const char* s : {"Restoration_Failed", "Error_In_Step_Computation", "Diverging_Iterates",
                        "Infeasible_Problem_Detected", "Search_Direction_Becomes_Too_Small"}) {
    r.status_name = s;
    EXPECT_TRUE(solver::continuationStepRetryable(r)) << s;
  }
  for (const char* s : {"Maximum_Iterations_Exceeded", "User_Requested_Stop", "Solve_Succeeded"}) {
    r.status_name = s;
    EXPECT_FALSE(solver::continuationStepRetryable(r)) << s;
  }
  r.status_name = "Restoration_Failed";
  r.time_limit = true;
  EXPECT_FALSE(solver::continuationStepRetryable(r));
  r.time_limit = false;
  r.cancelled = true;
  EXPECT_FALSE(solver::continuationStepRetryable(r));

  std::vector<double> plan{1e3, 1e5, 1e6, 1e7};
  int retries = 0;
  EXPECT_FALSE(solver::insertContinuationRetry(plan, 0, retries));  // nothing solved before it
  ASSERT_TRUE(solver::insertContinuationRetry(plan, 2, retries));   // 1e6 failed after 1e5
  ASSERT_EQ(plan.size(), 5u);
  EXPECT_NEAR(plan[2], std::sqrt(1e5 * 1e6), 1e-6);
  EXPECT_EQ(plan[3], 1e6);
  ASSERT_TRUE(solver::insertContinuationRetry(plan, 2, retries));  // and the mean failed too
  EXPECT_NEAR(plan[2], std::sqrt(1e5 * std::sqrt(1e5 * 1e6)), 1e-6);
  EXPECT_FALSE(solver::insertContinuationRetry(plan, 2, retries));  // two per gap
  EXPECT_EQ(plan.size(), 6u);
  retries = 0;  // a solved step resets the count
  EXPECT_TRUE(solver::insertContinuationRetry(plan, 5, retries));
}

TEST(Cleanup, TimeLimitIsAResultNotACrash) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 0, 10);
  SolveSettings o;
  o.max_seconds = 0.3;
  const CleanupResult res = cleanup(r.rig, ref, o);
  EXPECT_EQ(res.status, SolveStatus::TimeLimit) << res.message;
  EXPECT_FALSE(res.solved());
  ASSERT_EQ(res.solution.trajectory.frames(), 10);
  ASSERT_EQ(res.steps.size(), 1u);
  // The best point found is still a motion that can be checked.
  const ResidualReport rr = checkResiduals(r.rig, res.solution, res.physics);
  EXPECT_TRUE(std::isfinite(rr.force_max_bw));
}

TEST(Cleanup, RelaxationMethodSolvesAShortWindow) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 0, 10);
  SolveSettings o;
  o.method = ComplementarityMethod::Relaxation;
  const CleanupResult res = cleanup(r.rig, ref, o);
  for (const SolverStep& s : res.steps)
    std::printf("alpha %g: %d iterations, %.2f s, objective %.4g, compl %.2g, %s\n", s.param, s.iterations, s.seconds,
                s.objective, s.complementarity_max, s.ipopt_status.c_str());
  EXPECT_EQ(res.status, SolveStatus::Solved) << res.message;
  ASSERT_EQ(res.steps.size(), 5u);
  // Each product is bounded by alpha; the last alpha is 1e-8 (reference units).
  EXPECT_LE(res.steps.back().complementarity_max, 1.01e-8);
  const ResidualReport rr = checkResiduals(r.rig, res.solution, res.physics);
  EXPECT_LT(rr.force_max_bw, 1e-3);
  EXPECT_LT(rr.penetration_max_mm, 1.0);
}

TEST(Cleanup, RefusesBadOptions) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 0, 10);
  SolveSettings o;
  o.penalty_schedule.clear();
  EXPECT_THROW(cleanup(r.rig, ref, o), Error);
  o = SolveSettings{};
  o.physics.friction = std::nan("");
  EXPECT_THROW(cleanup(r.rig, ref, o), Error);
  o = SolveSettings{};
  o.weights.torque = -1.0;
  EXPECT_THROW(cleanup(r.rig, ref, o), Error);
  LinkTrajectory bad = ref;
  bad.pose(3, kHandL).p.x() = std::nan("");
  EXPECT_THROW(cleanup(r.rig, bad, SolveSettings{}), Error);
  EXPECT_THROW(cleanup(r.rig, window(r.reference, 0, 2), SolveSettings{}), Error) << "too short";
}
