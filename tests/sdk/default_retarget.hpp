// The default clip retargeted once per test binary, and windows cut from it: shared by the
// cleanup and edit tests.
#pragma once
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "test_paths.hpp"

namespace poise::test_clips {

inline const RetargetResult& defaultRetarget() {
  static const RetargetResult r = [] {
    SourceClip clip = importClip(defaultClip());
    RetargetOptions options;
    options.total_mass = 70.0;  // what these tests were tuned at (the default before mass from stature)
    return retarget(clip, detectBoneMap(clip.skeleton), options);
  }();
  return r;
}

inline LinkTrajectory window(const LinkTrajectory& ref, int first, int count) {
  LinkTrajectory w(count, ref.dt());
  for (int t = 0; t < count; ++t) w.setFrame(t, ref.frame(first + t));
  return w;
}

}  // namespace poise::test_clips
