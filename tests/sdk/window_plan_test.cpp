// The plan of a take in windows (no solve): the windows cover the range with the asked overlap,
// the plan file round-trips and refuses another take, and what cannot be cut is refused.
#include <gtest/gtest.h>

#include <filesystem>

#include "default_retarget.hpp"
#include "poise/error.hpp"
#include "poise/windows.hpp"

using namespace poise;

namespace {

WindowJob jumpJob(double start, double end) {
  const RetargetResult& r = test_clips::defaultRetarget();
  WindowJob job;
  job.rig = &r.rig;
  job.clip = &r.reference;
  job.range = TimeRange{start, end};
  job.source.path = defaultClip();
  return job;
}

WindowOptions sizes(double window_s, double overlap_s) {
  WindowOptions o;
  o.window_s = window_s;
  o.overlap_s = overlap_s;
  return o;
}

}  // namespace

TEST(WindowPlan, WindowsCoverTheRangeWithTheirOverlap) {
  const WindowPlan p = planWindows(jumpJob(0.9, 1.7), sizes(0.35, 0.1));
  ASSERT_EQ(p.windows.size(), 3u);
  EXPECT_EQ(p.frames, 49);
  EXPECT_EQ(p.first_frame, 54);
  EXPECT_EQ(p.overlap_frames, 6);
  EXPECT_EQ(p.windows.front().first_frame, 54);
  EXPECT_EQ(p.windows.back().first_frame + p.windows.back().frames, 54 + 49);
  for (size_t k = 0; k < p.windows.size(); ++k) {
    EXPECT_EQ(p.windows[k].index, static_cast<int>(k));
    EXPECT_LE(p.windows[k].frames, 22);  // 0.35 s at 60 Hz, both ends
    if (k > 0) {
      EXPECT_EQ(p.windows[k - 1].first_frame + p.windows[k - 1].frames - p.windows[k].first_frame, 6);
    }
  }
  EXPECT_TRUE(p.units.enabled);
  EXPECT_GT(p.units.mass_kg, 0.0);
}

TEST(WindowPlan, ARangeThatFitsIsOneWindow) {
  EXPECT_EQ(planWindows(jumpJob(0.9, 1.7), sizes(2.0, 0.25)).windows.size(), 1u);
  EXPECT_EQ(planWindows(jumpJob(0.9, 1.7), sizes(0.0, 0.25)).windows.size(), 1u);  // off
}

TEST(WindowPlan, RefusesWhatItCannotCut) {
  EXPECT_THROW(planWindows(jumpJob(0.9, 1.7), sizes(0.2, 0.1)), Error);   // no room for the seams
  EXPECT_THROW(planWindows(jumpJob(0.9, 1.7), sizes(0.35, 0.0)), Error);  // no overlap
  EXPECT_THROW(planWindows(jumpJob(0.9, 1.7), sizes(-1.0, 0.1)), Error);
  WindowJob cyclic = jumpJob(0.9, 1.7);
  cyclic.settings.physics.cyclic = true;
  EXPECT_THROW(planWindows(cyclic, sizes(0.35, 0.1)), Error);
  EXPECT_EQ(planWindows(cyclic, sizes(2.0, 0.1)).windows.size(), 1u);  // a cycle that fits is fine
}

TEST(WindowPlan, ThePlanFileRoundTripsAndRefusesAnotherTake) {
  const std::string dir = std::string(POISE_TEST_OUT) + "/window_plan_test";
  std::filesystem::remove_all(dir);
  const WindowPlan p = planWindows(jumpJob(0.9, 1.7), sizes(0.35, 0.1));
  writePlan(dir, p);
  const WindowPlan back = readPlan(dir);
  EXPECT_EQ(back.fingerprint, p.fingerprint);
  ASSERT_EQ(back.windows.size(), p.windows.size());
  EXPECT_EQ(back.windows[2].first_frame, p.windows[2].first_frame);
  EXPECT_EQ(back.units.mass_kg, p.units.mass_kg);
  EXPECT_EQ(back.ground_shift_m, p.ground_shift_m);
  writePlan(dir, p);  // the same plan: kept
  EXPECT_EQ(readWindowRecord(dir, back, 1).status, "pending");
  EXPECT_THROW(writePlan(dir, planWindows(jumpJob(0.9, 1.65), sizes(0.35, 0.1))), Error);
  WindowJob other = jumpJob(0.9, 1.7);
  other.settings.weights.torque *= 2.0;  // another problem
  EXPECT_NE(planWindows(other, sizes(0.35, 0.1)).fingerprint, p.fingerprint);
  other = jumpJob(0.9, 1.7);
  other.settings.max_iterations = 5;  // a limit, not the problem: the same plan
  EXPECT_EQ(planWindows(other, sizes(0.35, 0.1)).fingerprint, p.fingerprint);
}
