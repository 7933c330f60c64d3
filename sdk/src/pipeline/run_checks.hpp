// The last step of every job: the independent checks of the solved motion.
#pragma once
#include "poise/run.hpp"

namespace poise::pipeline {

// Residuals, hand of god of the input and of the result, deviation and foot metrics, against
// the frames the solve optimized (edits: the time-warped unedited targets).
RunChecks checkRun(const Rig& rig, const CleanupResult& solve);

// Wraps `progress` so that every iteration is also kept in `history`.
CleanupProgressFn recording(const CleanupProgressFn& progress, std::vector<CleanupProgress>& history);

}  // namespace poise::pipeline
