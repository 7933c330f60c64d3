// A cleanup started from a given motion instead of its reference, for the window stages of
// a long take (docs/windows.md).
#pragma once
#include <vector>

#include "poise/cleanup.hpp"

namespace poise {

// The cleanup of `reference` started from `start` (its motion and forces, on the reference's
// ground; the search limits centred on its motion): a window retried from its neighbours'
// solution, a seam re-solved between them. Frames flagged in `held_frames` (empty, or one entry
// per frame) keep the start's poses exactly; their forces stay free. Not cyclic.
CleanupResult cleanupFrom(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options,
                          const Solution& start, const std::vector<char>& held_frames = {},
                          const CleanupProgressFn& progress = {});

}  // namespace poise
