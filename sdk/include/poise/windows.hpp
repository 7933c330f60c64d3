// A long take cleaned in overlapping windows (docs/windows.md): the plan kept in a work folder,
// each window an independent solve whose result files land there, and the join that blends the
// overlaps, re-solves each seam between its held neighbours and checks the whole take. Each
// stage may run in its own process (a farm's task); a stage already done is not done again.
#pragma once
#include <string>
#include <vector>

#include "poise/in_place.hpp"
#include "poise/pipeline.hpp"
#include "poise/run.hpp"
#include "poise/window_report.hpp"

namespace poise {

struct WindowOptions {
  double window_s = 2.0;   // a range longer than this is cut into windows
  double overlap_s = 0.25; // frames two neighbouring windows share
  // The caller's own text, kept verbatim in plan.json as "options" (the command line of
  // `poise clean`, so that `poise window-solve` can rebuild the clip and its settings).
  std::string options;
};

struct WindowSpec {
  int index = 0;
  int first_frame = 0;  // clip frame
  int frames = 0;
};

struct WindowPlan {
  std::string source_path, animation, options;
  std::string fingerprint;  // of the clip, range and settings: a mismatch is refused
  int first_frame = 0;      // clip frame of the take's first frame
  int frames = 0;           // of the whole take
  double dt = 0.0;
  double window_s = 0.0, overlap_s = 0.0;
  int overlap_frames = 0;
  double ground_shift_m = 0.0;  // one shift for every window (keep_ground off: the take's)
  Scaling units;                // one set of characteristic units for every window and seam
  std::vector<WindowSpec> windows;
};

// Where a take's job stands: the clip and the cleanup settings as for runCleanup.
struct WindowJob {
  const Rig* rig = nullptr;
  const LinkTrajectory* clip = nullptr;
  TimeRange range;
  RunSource source;
  SolveSettings settings;
  InPlaceOptions in_place;
  std::string work_dir;
};

// The windows of the job's range. A range no longer than one window gives one window (the
// caller solves it as one problem). Throws Error(InvalidArgument) for a bad window or overlap,
// a cyclic range or an in-place one longer than a window (not supported: docs/windows.md).
WindowPlan planWindows(const WindowJob& job, const WindowOptions& options);
// Writes work_dir/plan.json (creating the folder), or, when one is there, checks that it is the
// same plan (Error(InvalidArgument) otherwise: another take's work is never overwritten).
void writePlan(const std::string& work_dir, const WindowPlan& plan);
// Throws FileNotFound or ImportFailed.
WindowPlan readPlan(const std::string& work_dir);

// The record of window k as its files say (status "pending" when not solved yet).
WindowRecord readWindowRecord(const std::string& work_dir, const WindowPlan& plan, int k);

// Solves window k of the job's plan (written before), unless its record says it is solved;
// a failed first attempt is retried once, started from the neighbours' solutions where they
// exist (else from its own best point). Writes the window's result and then its record,
// atomically. Throws InvalidArgument when the job is not the plan's.
WindowRecord solveWindow(const WindowJob& job, int k, const CleanupProgressFn& progress = {});

// Joins the windows of the job's plan into one run over the whole take (docs/windows.md);
// windows not solved yet are solved first, in this process. The run's solve status is the
// worst of its windows and seams; its "windows" section says which failed and why.
Run joinWindows(const WindowJob& job, const CleanupProgressFn& progress = {});

}  // namespace poise
