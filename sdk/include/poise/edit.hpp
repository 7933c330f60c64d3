// Motion editing (docs/editing.md).
//
// An edit changes a solved cyclic motion's slope (gravity rotated), heading change per cycle
// (the cyclic rotation offset), stride (the cyclic translation) or cycle length (time
// warping), by continuation: small increments, each a solve started from the previous
// result, with the editing objectives (COM-relative, heading-frame, parent-relative) tracking
// the unedited clip.
#pragma once
#include <string>
#include <vector>

#include "poise/cleanup.hpp"
#include "poise/settings.hpp"

namespace poise {

// Absolute edit parameters, measured from the unedited clip.
struct EditParameters {
  double slope_deg = 0.0;    // ground slope along the direction of travel; uphill > 0
  double heading_deg = 0.0;  // heading change per cycle added to the clip's own; left (+Y) > 0
  double stride_m = 0.0;     // horizontal travel per cycle; 0 = the clip's own
  int frames = 0;            // frames per cycle; 0 = the clip's own
};

// The unedited clip an edit is measured from and tracks.
struct EditBase {
  LinkTrajectory targets;  // one cycle (without the next cycle's first frame), as optimized
  CyclicOffset offset;     // its own offset between cycles
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
};

// Edits and transitions weigh foot velocity near the ground at 10 (the cleanup at 0): on the
// benchmark walk edited with the editing terms it cut sliding from 5.41 to 0.02 mm per
// contact frame (docs/editing.md).
constexpr double kEditFootGroundVelocityWeight = 10.0;
inline SolveSettings editSolveDefaults() {
  SolveSettings o;
  o.weights.foot_ground_velocity = kEditFootGroundVelocityWeight;
  return o;
}

struct EditOptions {
  // Weights, limits, method, friction, tolerance and iteration limit of every solve; the
  // editing objectives are switched on, cyclic forced, gravity and offset set per increment.
  SolveSettings solve = editSolveDefaults();
  EditParameters target;
  // Largest change per increment (the chapter's 5 deg, 10 deg, 5 cm, 3 frames).
  double slope_step_deg = 5.0;
  double heading_step_deg = 10.0;
  double stride_step_m = 0.05;
  int frames_step = 3;
  // Penalty (or relaxation) schedule of an increment that starts warm (the previous solve's
  // multipliers fit: same frame count); one that changes the cycle length, or starts from a
  // motion without solver state, uses solve's full schedule.
  std::vector<double> increment_schedule = {1e7};
};

struct EditIncrement {
  EditParameters params;
  int iterations = 0;
  double seconds = 0.0;
  double objective = 0.0;
  SolveStatus status = SolveStatus::Failed;
  // It failed in a way a smaller change may avoid and was retried: the next increment is
  // halfway to it, then it comes again (docs/editing.md).
  bool retried = false;
};

struct EditResult {
  CleanupResult result;      // the last increment's solve; its steps are every increment's
  EditParameters params;     // reached: the target when solved, else the last good increment's
  EditParameters base;       // the unedited clip's own (stride, frames) for reference
  std::vector<EditIncrement> increments;
};

// The clip's own stride (horizontal travel per cycle) and frames per cycle.
EditParameters baseParameters(const EditBase& base);
// Cyclic offset and gravity for a set of parameters. Throws Error(InvalidArgument) for
// parameters outside what an edit can represent (non-finite, |slope| >= 60 deg, stride <= 0
// or > 5 m, frames < 4 or > 1000).
CyclicOffset editedOffset(const EditBase& base, const EditParameters& p);
Eigen::Vector3d editedGravity(const EditBase& base, const EditParameters& p);
void validateEditParameters(const EditParameters& p);

// A cycle resampled to `frames` frames over the same duration in time (so dt unchanged: a
// slower or quicker cycle), by lerp and slerp; frame T is offset(frame 0).
LinkTrajectory timeWarpCycle(const LinkTrajectory& cycle, const CyclicOffset& offset, int frames);
// The same for a whole solution (forces interpolated, rotated across the cycle boundary).
Solution timeWarpCycle(const Solution& cycle, const CyclicOffset& offset, int frames);
// Bends a cycle from one offset to another, so that frame T = new(frame 0) follows on from
// frame T-1: the change of yaw is spread over the steps between frames, each turned about
// the foot planted through it (none in double stance; about the COM in flight), and what
// translation is left is spread over the flight steps. A planted foot so moves between two
// frames exactly as it did unbent (no sliding for the penalty to charge).
Solution bendCycle(const Rig& rig, const Solution& cycle, const CyclicOffset& from, const CyclicOffset& to);

// From `start` (a solved cyclic motion of `base` at `start_params`: a cleanup or an earlier
// edit) to options.target. Throws Error(InvalidArgument) for a non-cyclic start or bad
// parameters; a solve that fails ends the continuation and is a result (status, best point).
EditResult editCycle(const Rig& rig, const EditBase& base, const CleanupResult& start,
                     const EditParameters& start_params, const EditOptions& options,
                     const CleanupProgressFn& progress = {});

}  // namespace poise
