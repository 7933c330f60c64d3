// A job's complete outcome (cleanup, edit or transition): the solve, the independent checks
// of it, and everything its report says. The C API's result is a clip plus one Run.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "poise/cleanup.hpp"
#include "poise/edit.hpp"
#include "poise/html_report.hpp"
#include "poise/in_place.hpp"
#include "poise/ragdoll.hpp"
#include "poise/report.hpp"
#include "poise/rig.hpp"
#include "poise/settings.hpp"
#include "poise/validation.hpp"
#include "poise/window_report.hpp"

namespace poise {

enum class RunKind { Cleanup, Edit, Transition };

// Where the motion came from, as the report names it.
struct RunSource {
  std::string path, animation, bone_map, unit_name;
  double unit_scale = 1.0;
  double ground_offset_m = 0.0;  // where retargeting put the clip's ground
  double retarget_rms_mm = 0.0;
  std::vector<std::string> warnings;  // the clip's (RetargetResult::warnings)
  bool mass_from_stature = false;
};

// The independent checks of a solved motion, recomputed from the motion itself.
struct RunChecks {
  ResidualReport residuals;
  HandOfGod input_hand_of_god, output_hand_of_god;
  Deviation deviation;
  FootMetrics feet;
};

struct Run {
  RunKind kind = RunKind::Cleanup;
  RunSource source;
  Rig rig;
  SolveSettings settings;       // what the solve used (an edit continues with it)
  CleanupResult solve;
  RunChecks checks;
  std::vector<CleanupProgress> progress;  // every solver iteration, for the HTML report's plot
  int first_frame = 0;           // the clip frame the first optimized frame stands for
  // Cyclic runs: the unedited cycle an edit tracks, the parameters reached and its own.
  std::shared_ptr<const EditBase> edit_base;
  EditParameters edit_params, edit_base_params;
  std::vector<EditIncrement> increments;  // the whole path from the cleanup
  int gap_frames = 0;                     // transitions
  std::optional<EditSection> edit;        // the report's "edit"
  std::optional<RagdollValidation> ragdoll;  // the report's "bullet", once validated
  std::vector<std::string> warnings;      // for the caller's log
  // The ground the run's frames stand on, in the source's coordinates.
  double ground_offset_m = 0.0;
  // Cleanups: what was found and done about in-place input (the report's "in_place"). When
  // the travel was applied, solve, checks and report hold the travelling motion.
  std::optional<InPlaceSection> in_place;
  // A take cleaned in windows (poise/windows.hpp): its windows and seams.
  std::optional<WindowsSection> windows;
};

// The motion an export writes: the solved frames, less the travel an in-place cleanup added
// (unless it keeps it), so that an in-place input comes back in place.
LinkTrajectory motionToExport(const Run& run);

// The run's JSON report (docs/report.md).
std::string reportJson(const Run& run);
// What the run's HTML page shows, with `report_json` embedded; the caller may add the source
// character's .glb bytes and a title.
HtmlReportInput htmlReportInput(const Run& run, const std::string& report_json);

}  // namespace poise
