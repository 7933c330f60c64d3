// Characteristic units: the mass, length and time the problem is solved in, so that its
// terms are of order one (docs/method.md, "Scaling").
#pragma once
#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "poise/settings.hpp"
#include "poise/solution.hpp"

namespace poise {

struct Scaling {
  bool enabled = true;
  double mass_kg = 1.0, length_m = 1.0, time_s = 1.0;
};

// Typical magnitudes of the problem's terms and the least-squares fit of characteristic
// units to them.
Scaling fitScaling(const Rig& rig, const LinkTrajectory& reference, const PhysicsSettings& physics,
                   const ObjectiveWeights& weights);

}  // namespace poise
