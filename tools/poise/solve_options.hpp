// The solve settings of the command line and their one mapping onto the C API's def structs
// (poise_cleanup_def, poise_edit_def, poise_transition_def, poise_validate_def): when those
// structs change, this file is the one to rewire.
#pragma once
#include <string>
#include <vector>

#include "command_line.hpp"
#include "poise.h"

namespace poise_cli {

// Option groups, each listed by the commands that take it.
extern const OptionGroup kRangeOption;           // --range
extern const OptionGroup kCleanupOptions;        // --cyclic, --method, --keep-ground, ... (poise_cleanup_def only)
extern const OptionGroup kSolveOptions;          // --friction, --schedule, --max-iterations, --weight, --quiet, ...
extern const OptionGroup kEditWeightOptions;     // --knee, --foot-velocity, separations, --increment-schedule
extern const OptionGroup kEditParameterOptions;  // --slope, --heading, --stride, --frames
extern const OptionGroup kTransitionOptions;     // --gap, --blend, --gap-angular-velocity, --b-heading
extern const OptionGroup kValidateOption;        // --validate
extern const OptionGroup kRagdollOptions;        // --cycles, --substeps, --pd-hz, --no-self-collision, --controller

struct TimeRange {
  double start = 0.0, end = 0.0;  // seconds; end <= start: the whole clip
};

struct GivenWeight {
  int index;       // POISE_WEIGHT_*
  double value;
  bool edit_only;  // --knee, --foot-velocity, --gap-angular-velocity: not the start's cleanup
};

struct SolveOptions {
  TimeRange range;
  int method = POISE_METHOD_PENALTY;
  bool cyclic = false, scaling = true, keep_ground = false;
  int in_place = POISE_IN_PLACE_AUTO;  // --in-place
  double coarse_fps = -1.0;            // --coarse-fps; < 0: the library's default
  bool keep_travel = false;
  bool given_offset = false;
  double yaw_deg = 0.0, dx = 0.0, dz = 0.0;
  bool given_friction = false;
  double friction = 0.0;
  int max_iterations = 0;  // 0: the library's default
  double max_seconds = 0.0;
  std::vector<double> schedule;            // empty: the method's default
  std::vector<double> increment_schedule;  // edits: per warm increment; empty: the library's (1e7)
  // Weights given by --weight NAME=W or their own flags (--load-spread, --knee, ...), by
  // POISE_WEIGHT_* index; the others keep the job's defaults.
  std::vector<GivenWeight> weights;
  // < 0: the def's default
  double min_foot_separation = -1.0, min_hand_hip_separation = -1.0;
  bool quiet = false;  // no solver progress on stderr
};

struct EditParameters {
  double slope_deg = 0.0, heading_deg = 0.0, stride_m = 0.0;
  int frames = 0;
};

struct TransitionSettings {
  int gap_frames = 0;           // 0: the default
  double blend = 0.0;           // <= 0: the default
  bool given_b_heading = false;
  double b_heading_deg = 0.0;
};

struct RagdollSettings {
  bool validate = false;  // clean, edit, transition: play the result on the ragdoll
  int cycles = 0, substeps = 0;  // 0: the library's defaults
  double pd_hz = -1.0;           // < 0: the default
  bool no_self_collision = false;
  int controller = -1;           // POISE_CONTROLLER_*; < 0: the library's default
};

// "START:END" in seconds, END > START.
bool parseTimeRange(const std::string& text, TimeRange& out);

// Each reads the options of its groups that were given; false after a usage error.
bool readSolveOptions(const Invocation& inv, SolveOptions& out);
bool readEditParameters(const Invocation& inv, EditParameters& out);
bool readTransitionSettings(const Invocation& inv, TransitionSettings& out);
bool readRagdollSettings(const Invocation& inv, RagdollSettings& out);

// The defs, from their defaults. The solve progress goes to stderr unless settings.quiet; the
// def keeps a pointer to settings for it, so settings must outlive the solve.
void fillCleanupDef(const SolveOptions& settings, poise_cleanup_def& def);
void fillEditDef(const SolveOptions& settings, const EditParameters& edit, poise_edit_def& def);
void fillTransitionDef(const SolveOptions& settings, const TransitionSettings& transition, const TimeRange& a,
                       const TimeRange& b, poise_transition_def& def);
poise_validate_def validateDef(const RagdollSettings& settings);

}  // namespace poise_cli
