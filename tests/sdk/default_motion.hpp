// The default clip retargeted once per test program, and windows of its frames: the motion
// the solver and ragdoll tests run on.
#pragma once
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/motion.hpp"
#include "test_paths.hpp"

inline const poise::RetargetResult& defaultRetarget() {
  static const poise::RetargetResult r = [] {
    poise::SourceClip clip = poise::importClip(defaultClip());
    return poise::retarget(clip, poise::detectBoneMap(clip.skeleton));
  }();
  return r;
}

inline poise::LinkTrajectory window(const poise::LinkTrajectory& ref, int first, int count) {
  poise::LinkTrajectory w(count, ref.dt());
  for (int t = 0; t < count; ++t) w.setFrame(t, ref.frame(first + t));
  return w;
}
