// In-place input: detection on the planted feet, the travel added before the solve and taken
// off for export. The treadmill walk (tests/data/cmu_01_03_walk_in_place.bvh) is the committed
// walk cut with the hips' straight-line travel taken out, so its true travel is known.
#include <gtest/gtest.h>

#include <cstdio>

#include "default_retarget.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/in_place.hpp"
#include "poise/json_value.hpp"
#include "poise/pipeline.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

RetargetResult retargetFile(const std::string& path, const std::string& animation = "") {
  ImportOptions o;
  o.animation_name = animation;
  SourceClip clip = importClip(path, o);
  return retarget(clip, detectBoneMap(clip.skeleton));
}

const RetargetResult& walk() {
  static const RetargetResult r = retargetFile(testData("cmu_01_03_walk.bvh"));
  return r;
}
const RetargetResult& treadmill() {
  static const RetargetResult r = retargetFile(testData("cmu_01_03_walk_in_place.bvh"));
  return r;
}

// The velocity the treadmill version lost: the two retargets differ by it, times time.
Eigen::Vector3d removedVelocity() {
  const LinkTrajectory &a = walk().reference, &b = treadmill().reference;
  const int last = a.frames() - 1;
  Eigen::Vector3d v = (a.pose(last, kPelvis).p - b.pose(last, kPelvis).p) / (last * a.dt());
  v.y() = 0.0;
  return v;
}

LinkTrajectory seconds(const LinkTrajectory& ref, double start, double end) {
  return framesInRange(ref, TimeRange{start, end}, "test");
}

}  // namespace

TEST(InPlace, TreadmillWalkDiffersFromTheWalkByAConstantTravel) {
  const LinkTrajectory &a = walk().reference, &b = treadmill().reference;
  ASSERT_EQ(a.frames(), b.frames());
  const Eigen::Vector3d v = removedVelocity();
  EXPECT_GT(v.norm(), 0.7);  // a walk: about 0.9 m/s
  EXPECT_LT(v.norm(), 1.2);
  // The root: the same path less the travel. Its height differs by a constant: retargeting
  // levels the rig's sole on the frame where the ankle moves least, which on a belt is a
  // tilted one, and puts the ground under the lowest corner.
  double worst = 0.0;
  const double dy = a.pose(0, kPelvis).p.y() - b.pose(0, kPelvis).p.y();
  for (int t = 0; t < a.frames(); ++t)
    worst = std::max(worst, (a.pose(t, kPelvis).p - b.pose(t, kPelvis).p - v * (t * a.dt()) - dy * Eigen::Vector3d::UnitY()).norm());
  EXPECT_LT(worst, 1e-3) << "the treadmill file is not the walk less a constant travel";
}

TEST(InPlace, DetectsTheTreadmillWalkWithTheTravelItLost) {
  const Eigen::Vector3d removed = removedVelocity();
  const InPlaceDetection d = detectInPlace(treadmill().rig, treadmill().reference);
  std::printf("treadmill: %s; travel (%.3f, %.3f) m/s, removed (%.3f, %.3f); %d samples, %.0f %% coherent\n",
              d.reason.c_str(), d.travelVelocity().x(), d.travelVelocity().z(), removed.x(), removed.z(),
              d.stance_samples, 100.0 * d.coherent_fraction);
  EXPECT_TRUE(d.detected) << d.reason;
  EXPECT_LT((d.travelVelocity() - removed).norm(), 0.05 * removed.norm());
  EXPECT_LT(d.hips_velocity.norm(), 0.1 * removed.norm());
  // Also a window of a third of a second: enough planted samples on one foot.
  const InPlaceDetection w = detectInPlace(treadmill().rig, seconds(treadmill().reference, 0.4, 0.75));
  EXPECT_TRUE(w.detected) << w.reason;
  EXPECT_LT((w.travelVelocity() - removed).norm(), 0.08 * removed.norm());
}

TEST(InPlace, DoesNotFireOnTravellingOrStandingClips) {
  const InPlaceDetection travelling = detectInPlace(walk().rig, walk().reference);
  EXPECT_FALSE(travelling.detected) << travelling.reason;
  EXPECT_LT(travelling.stance_velocity.norm(), kInPlaceMinSpeedMps);
  const RetargetResult& jump = test_clips::defaultRetarget();
  const InPlaceDetection whole = detectInPlace(jump.rig, jump.reference);
  EXPECT_FALSE(whole.detected) << whole.reason;
  const InPlaceDetection standing = detectInPlace(jump.rig, test_clips::window(jump.reference, 0, 36));
  EXPECT_FALSE(standing.detected) << standing.reason;
  EXPECT_GT(standing.stance_samples, kInPlaceMinSamples);
  std::printf("walk: %s\njump: %s\nstanding: %s\n", travelling.reason.c_str(), whole.reason.c_str(),
              standing.reason.c_str());
}

TEST(InPlace, SkatingFeetUnderTravellingHipsAreNotInPlace) {
  // The walk with a drift added: the planted feet slide, but the hips travel with them.
  const LinkTrajectory drift = withTravel(walk().reference, Eigen::Vector3d(0.0, 0.0, -0.6));
  const InPlaceDetection d = detectInPlace(walk().rig, drift);
  EXPECT_FALSE(d.detected) << d.reason;
  EXPECT_GT(d.stance_velocity.norm(), kInPlaceMinSpeedMps);
}

TEST(InPlace, TravelIsAddedFromFrameZeroAndTakenOffExactly) {
  const LinkTrajectory& ref = treadmill().reference;
  const Eigen::Vector3d v(0.5, 0.3, -0.8);  // the vertical part is ignored
  const LinkTrajectory moved = withTravel(ref, v);
  const LinkTrajectory back = withTravel(moved, -v);
  for (int t = 0; t < ref.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      const Eigen::Vector3d d = moved.pose(t, l).p - ref.pose(t, l).p;
      EXPECT_NEAR(d.x(), 0.5 * t * ref.dt(), 1e-12);
      EXPECT_EQ(d.y(), 0.0);
      EXPECT_NEAR(d.z(), -0.8 * t * ref.dt(), 1e-12);
      EXPECT_LT((back.pose(t, l).p - ref.pose(t, l).p).norm(), 1e-12);
      EXPECT_EQ(moved.pose(t, l).q.coeffs(), ref.pose(t, l).q.coeffs());
    }
}

// The solve: with detection the stance feet stand still; without it they slide as the input's.
TEST(InPlace, CleanupOfTheTreadmillWalkStandsItsFeetStillAndExportsInPlace) {
  const RetargetResult& r = treadmill();
  // The right foot stands on its heel; a shorter open window is cheaper solved as a hop.
  const TimeRange range{0.7, 0.95};
  SolveSettings o;
  const poise::Run with = runCleanup(r.rig, r.reference, range, RunSource{}, o);
  InPlaceOptions no;
  no.mode = InPlaceMode::No;
  const poise::Run without = runCleanup(r.rig, r.reference, range, RunSource{}, o, {}, no);
  ASSERT_TRUE(with.in_place && without.in_place);
  EXPECT_TRUE(with.in_place->detection.detected) << with.in_place->detection.reason;
  EXPECT_TRUE(with.in_place->applied);
  EXPECT_TRUE(without.in_place->detection.detected);
  EXPECT_FALSE(without.in_place->applied);
  EXPECT_FALSE(without.warnings.empty());
  const FootMetrics &fw = with.checks.feet, &fn = without.checks.feet;
  std::printf("sliding with detection %.2f mm per contact frame (max %.1f, %d), without %.2f (max %.1f, %d); "
              "deviation %.1f / %.1f mm\n",
              fw.sliding_mm_per_contact_frame, fw.sliding_max_mm, fw.contact_frames, fn.sliding_mm_per_contact_frame,
              fn.sliding_max_mm, fn.contact_frames, with.checks.deviation.link_position_rms_mm,
              without.checks.deviation.link_position_rms_mm);
  EXPECT_EQ(with.solve.status, SolveStatus::Solved) << with.solve.message;
  ASSERT_GT(fw.contact_frames, 4);
  ASSERT_GT(fn.contact_frames, 4);
  EXPECT_LT(fw.sliding_mm_per_contact_frame, fn.sliding_mm_per_contact_frame / 4.0);
  EXPECT_LT(with.checks.residuals.force_max_bw, 1e-3);

  // The export takes the travel off again: back in place, the solution's frames otherwise.
  const Eigen::Vector3d v = with.in_place->travel_velocity;
  const LinkTrajectory exported = motionToExport(with);
  const LinkTrajectory& solved = with.solve.solution.trajectory;
  ASSERT_EQ(exported.frames(), solved.frames());
  const int last = solved.frames() - 1;
  for (int t = 0; t <= last; ++t)
    EXPECT_LT((exported.pose(t, kPelvis).p + v * (t * solved.dt()) - solved.pose(t, kPelvis).p).norm(), 1e-12);
  auto travel = [&](const LinkTrajectory& m) {
    Eigen::Vector3d d = m.pose(last, kPelvis).p - m.pose(0, kPelvis).p;
    d.y() = 0.0;
    return d.norm();
  };
  const LinkTrajectory input = seconds(r.reference, range.start, range.end);
  EXPECT_NEAR(travel(solved), v.norm() * last * solved.dt(), 0.03);  // the solve travelled
  EXPECT_LT(travel(exported), travel(input) + 0.02);                  // the export does not
  poise::Run kept = with;
  kept.in_place->keep_travel = true;
  EXPECT_LT((motionToExport(kept).pose(last, kPelvis).p - solved.pose(last, kPelvis).p).norm(), 1e-15);

  // The report says so.
  const JsonValue report = JsonValue::parse(reportJson(with));
  const JsonValue& ip = report["in_place"];
  EXPECT_TRUE(ip["detected"].boolean());
  EXPECT_TRUE(ip["applied"].boolean());
  EXPECT_TRUE(ip["removed_on_export"].boolean());
  EXPECT_EQ(ip["mode"].string(), "auto");
  EXPECT_NEAR(ip["travel_speed_m_s"].number(), v.norm(), 1e-9);
  EXPECT_FALSE(JsonValue::parse(reportJson(without))["in_place"]["applied"].boolean());
}

TEST(InPlace, ForcedOnAStandingRangeAddsWhatItsFeetShowAndWarns) {
  const RetargetResult& jump = test_clips::defaultRetarget();
  InPlaceOptions yes;
  yes.mode = InPlaceMode::Yes;
  SolveSettings o;
  o.max_iterations = 1;  // only the decision is under test
  const poise::Run run = runCleanup(jump.rig, jump.reference, TimeRange{0.0, 0.1}, RunSource{}, o, {}, yes);
  ASSERT_TRUE(run.in_place);
  EXPECT_TRUE(run.in_place->applied);
  EXPECT_FALSE(run.in_place->detection.detected);
  EXPECT_LT(run.in_place->travel_velocity.norm(), kInPlaceMinSpeedMps);
  ASSERT_FALSE(run.warnings.empty());
  EXPECT_NE(run.warnings[0].find("in-place"), std::string::npos);
}

// The example files: CesiumMan and RobotExpressive's Walking and Running are in place, the CMU
// clips travel or stand.
TEST(InPlace, RealClipsFromSharedData) {
  struct Case {
    const char* file;
    const char* animation;
    bool in_place;
  } cases[] = {{"CesiumMan.glb", "", true},
               {"RobotExpressive.glb", "Walking", true},
               {"RobotExpressive.glb", "Running", true},
               {"RobotExpressive.glb", "Idle", false},
               {"cmu_02_01_walk_mb.bvh", "", false},
               {"cmu_02_03_runjog_daz.bvh", "", false},
               {"cmu_131_01_start_walk_stop_max.bvh", "", false},
               {"cmu_07_01_walk_isaacgym.fbx", "", false}};
  for (const Case& c : cases) {
    POISE_REQUIRE_SHARED(c.file, path);
    const RetargetResult r = retargetFile(path, c.animation);
    const InPlaceDetection d = detectInPlace(r.rig, r.reference);
    std::printf("%s %s: %s (%d samples, %.0f %% coherent, travel %.2f m/s)\n", c.file, c.animation,
                d.reason.c_str(), d.stance_samples, 100.0 * d.coherent_fraction, d.travelVelocity().norm());
    EXPECT_EQ(d.detected, c.in_place) << c.file << " " << c.animation << ": " << d.reason;
  }
}
