// One entry point per job. Each solves, checks the result independently and returns a
// complete Run; nothing above the SDK repeats any of these steps.
#pragma once
#include <string>

#include "poise/cleanup.hpp"
#include "poise/edit.hpp"
#include "poise/in_place.hpp"
#include "poise/motion.hpp"
#include "poise/ragdoll.hpp"
#include "poise/rig.hpp"
#include "poise/run.hpp"
#include "poise/transition.hpp"

namespace poise {

// Seconds start..end of a clip (end <= start: all of it).
struct TimeRange {
  double start = 0.0, end = 0.0;
  bool whole() const { return end <= start; }
};

// The frames of `range`. Throws Error(InvalidArgument), naming `what`, for a range that is
// not finite or lies outside the clip.
LinkTrajectory framesInRange(const LinkTrajectory& clip, const TimeRange& range, const std::string& what);
// The clip frame a range starts at.
int firstFrameOf(const LinkTrajectory& clip, const TimeRange& range);

// Cleanup of `range` of a retargeted clip. In-place input (poise/in_place.hpp: detected on
// the range, or `in_place.mode` Yes) is cleaned with the travel its planted feet show added to
// the reference (a cyclic offset given in the settings gains the cycle's travel too).
Run runCleanup(const Rig& rig, const LinkTrajectory& clip, const TimeRange& range, const RunSource& source,
               const SolveSettings& settings, const CleanupProgressFn& progress = {},
               const InPlaceOptions& in_place = {});

// An edit of a solved cyclic run (a cleanup or an earlier edit) towards options.target.
// Throws Error(InvalidArgument) for bad parameters, then for a start that is not cyclic or
// not solved.
Run runEdit(const Run& start, const EditOptions& options, const CleanupProgressFn& progress = {});

// The second motion of a transition: a clip's range, or an earlier run's motion.
struct TransitionPart {
  const Rig* rig = nullptr;
  LinkTrajectory frames;  // on the clip's ground
};

// A transition from `a` into `b`, solved on a's rig; b's rig must be the same character
// (small differences between two animations of one file are accepted with a warning).
Run runTransition(const TransitionPart& a, const TransitionPart& b, int first_frame, const RunSource& source,
                  const TransitionOptions& options, const CleanupProgressFn& progress = {});

// Plays the run on the Bullet ragdoll and adds the "bullet" section; on failure the run is
// unchanged.
void validateRun(Run& run, const RagdollOptions& options);

// A run read back from its report (poise/report_reader.hpp), its checks recomputed from what
// the file holds rather than trusted.
Run runFromReport(const std::string& path);

}  // namespace poise
