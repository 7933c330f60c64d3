// Transition synthesis (docs/editing.md): a gap between two motions filled by the optimizer.
// Targets come from the first motion over its frames and from the second over its frames,
// none in between; the solve starts from a sigmoid blend.
#pragma once
#include <vector>

#include "poise/cleanup.hpp"
#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "poise/settings.hpp"

namespace poise {

struct TransitionOptions {
  // Non-cyclic; editing objectives, the knee-direction term and the separations are set by
  // transitionOptions() below.
  SolveSettings solve;
  int gap_frames = 30;          // frames without targets between the two motions
  double blend_steepness = 10.0;  // sigmoid steepness of the initial blend over the gap
};
// The gap's relative angular velocities against the blend's, at the angular-velocity term's
// weight (docs/editing.md).
constexpr double kTransitionGapAngularVelocityWeight = 0.1;
// The defaults for transitions: editing objectives on, knee direction 1000, foot velocity
// near the ground 10, gap angular velocity 0.1, foot separation 0.12 m, hand-hip separation
// 0.12 m.
TransitionOptions transitionOptions();

struct TransitionSetup {
  LinkTrajectory frames;         // targets where target_frames is 1, the blend in the gap
  std::vector<char> target_frames;
};
// Places `b` after `a` (b turned about vertical to face where a ends facing, moved to where a's
// COM would arrive over the gap) and fills the gap with the sigmoid blend of a's last pose to
// b's first in joint coordinates (the root's horizontal position moves at constant speed).
TransitionSetup transitionSetup(const Rig& rig, const LinkTrajectory& a, const LinkTrajectory& b,
                                const TransitionOptions& options);
CleanupResult transition(const Rig& rig, const LinkTrajectory& a, const LinkTrajectory& b,
                         const TransitionOptions& options, const CleanupProgressFn& progress = {});

}  // namespace poise
