// Coarse to fine in time: the coarse grid keeps the span or the cycle, the interpolated start
// is a gap-free motion through the coarse poses, and a coarse-to-fine solve ends where the
// single-rate solve does.
#include <gtest/gtest.h>

#include <cmath>

#include "formulation/cleanup_problem.hpp"
#include "poise/cleanup.hpp"
#include "poise/validation.hpp"
#include "sdk/default_retarget.hpp"
#include "solver/coarse_to_fine.hpp"

using namespace poise;

namespace {
using poise::test_clips::defaultRetarget;
using poise::test_clips::window;
}  // namespace

TEST(CoarseToFine, GridKeepsTheSpanOrTheCycle) {
  const double dt = 1.0 / 60.0;
  // A cycle of 67 frames: 33 or 34 coarse frames whose period is the fine one.
  const solver::CoarseGrid cycle = solver::coarseGrid(67, dt, true, 30.0);
  ASSERT_GT(cycle.frames, 0);
  EXPECT_NEAR(cycle.frames * cycle.dt, 67 * dt, 1e-12);
  EXPECT_NEAR(cycle.dt, 1.0 / 30.0, 0.02 / 30.0);
  // An open clip: the first and last instants are kept.
  const solver::CoarseGrid open = solver::coarseGrid(30, dt, false, 30.0);
  ASSERT_GT(open.frames, 0);
  EXPECT_NEAR((open.frames - 1) * open.dt, 29 * dt, 1e-12);
  // Nothing to gain: already at the rate, or too short.
  EXPECT_EQ(solver::coarseGrid(30, 1.0 / 30.0, false, 30.0).frames, 0);
  EXPECT_EQ(solver::coarseGrid(5, dt, false, 30.0).frames, 0);
  EXPECT_EQ(solver::coarseGrid(30, dt, false, 0.0).frames, 0);
}

TEST(CoarseToFine, InterpolatedStartIsGapFreeThroughTheCoarsePoses) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 60, 13);
  SolveSettings o;
  const formulation::Units units{8.0, 0.5, 0.025};
  const CyclicOffset offset;
  const solver::CoarseGrid grid = solver::coarseGrid(ref.frames(), ref.dt(), false, 30.0);
  ASSERT_EQ(grid.frames, 7);  // 12 fine intervals, 6 coarse ones: every other fine frame
  const LinkTrajectory coarse_ref = solver::coarseReference(ref, grid, false, offset);
  formulation::CleanupProblem coarse(r.rig, coarse_ref, o, units, offset);
  formulation::CleanupProblem fine(r.rig, ref, o, units, offset);
  const solver::IpoptStart start =
      solver::interpolateStart(r.rig, coarse, fine, coarse.nlp().initial(), grid.dt, ref.dt(), offset);
  ASSERT_EQ(start.x.size(), static_cast<size_t>(fine.nlp().variableCount()));
  const Solution s = fine.solution(start.x.data());
  for (int t = 0; t < ref.frames(); ++t) {
    const RigPose pose = s.trajectory.frame(t);
    for (int j = 0; j < kJointCount; ++j)
      EXPECT_LT((jointPositionFromChild(r.rig, pose, j) - jointPositionFromParent(r.rig, pose, j)).norm(), 1e-9)
          << "frame " << t << " joint " << j;
    if (t % 2 != 0) continue;
    // A fine frame on a coarse instant: the coarse pose's orientations and root, unchanged.
    for (int l = 0; l < kLinkCount; ++l)
      EXPECT_GT(std::abs(pose[l].q.dot(coarse_ref.pose(t / 2, l).q)), 1.0 - 1e-12) << "frame " << t << " link " << l;
    EXPECT_LT((pose[kPelvis].p - coarse_ref.pose(t / 2, kPelvis).p).norm(), 1e-12);
  }
}

// The short window of the default clip, coarse to fine against single rate: solved, residuals
// at machine precision, the same deviations.
TEST(CoarseToFine, SolvesAShortWindowLikeTheSingleRateSolve) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 60, 10);
  SolveSettings single;
  single.coarse_fps = 0.0;
  SolveSettings c2f;
  c2f.coarse_fps = 30.0;
  const CleanupResult a = cleanup(r.rig, ref, single);
  const CleanupResult b = cleanup(r.rig, ref, c2f);
  ASSERT_TRUE(a.solved()) << a.message;
  ASSERT_TRUE(b.solved()) << b.message;
  ASSERT_EQ(b.steps.size(), 4u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_LT(b.steps[i].frames, 10);
    EXPECT_LT(b.steps[i].fps, 40.0);
  }
  EXPECT_EQ(b.steps.back().frames, 10);
  EXPECT_NEAR(b.steps.back().fps, 60.0, 1e-9);
  EXPECT_EQ(b.solution.trajectory.frames(), 10);
  const ResidualReport rr = checkResiduals(r.rig, b.solution, b.physics);
  EXPECT_LT(rr.force_max_bw, 1e-9);
  EXPECT_LT(rr.torque_max_bwm, 1e-9);
  EXPECT_LT(rr.joint_gap_max_mm, 1e-6);
  EXPECT_LT(rr.complementarity_max_reference, 1e-9);
  const Deviation da = deviationFrom(r.rig, a.solution.trajectory, a.reference);
  const Deviation db = deviationFrom(r.rig, b.solution.trajectory, b.reference);
  EXPECT_NEAR(db.link_position_rms_mm, da.link_position_rms_mm, 0.1 * da.link_position_rms_mm);
  EXPECT_NEAR(db.com_rms_mm, da.com_rms_mm, 0.1 * da.com_rms_mm);
  EXPECT_NEAR(db.orientation_rms_deg, da.orientation_rms_deg, 0.1 * da.orientation_rms_deg);
}
