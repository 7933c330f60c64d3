// The JSON report of a run (docs/report.md): a retarget's (rig and reference) or a solve's.
// Keys once published are kept; new ones are added.
#pragma once
#include <string>
#include <vector>

#include "poise/cleanup.hpp"
#include "poise/edit.hpp"
#include "poise/in_place.hpp"
#include "poise/motion.hpp"
#include "poise/ragdoll.hpp"
#include "poise/validation.hpp"
#include "poise/retarget_quality.hpp"
#include "poise/rig.hpp"
#include "poise/transition.hpp"
#include "poise/window_report.hpp"

namespace poise {

struct ReportHeader {
  std::string status;    // "retargeted" until the optimizer runs; later "solved", ...
  std::string message;   // one human sentence about the status
  std::string source_path;
  std::string animation;
  std::string bone_map;
  std::string unit_name;
  double unit_scale = 1.0;
  double ground_offset_m = 0.0;
  bool cyclic = false;
  std::string method;    // "penalty" or "relaxation" for cleanup reports
  std::vector<std::string> warnings;  // about the source clip (implausible stature, poor retarget)
  bool mass_from_stature = false;
};

// `ragdoll`, when given, adds the "bullet" section (the input played on the ragdoll).
std::string reportJson(const ReportHeader& header, const Rig& rig, const LinkTrajectory& trajectory,
                       const RetargetQuality& quality, const RagdollValidation* ragdoll = nullptr);

// What an edit or a transition adds to its report (key "edit").
struct EditSection {
  std::string kind;          // "edit" or "transition"
  EditParameters params;     // edits: as reached (stride and frames resolved)
  EditParameters base;       // edits: the clip's own stride and frames
  std::vector<EditIncrement> increments;
  int gap_frames = 0;        // transitions
  int frames_a = 0, frames_b = 0;
};

// Everything a cleanup run reports; the keys of the optimizer issue are fixed.
struct CleanupReport {
  ReportHeader header;
  const Rig* rig = nullptr;
  const LinkTrajectory* reference = nullptr;  // the frames that were optimized
  const CleanupResult* result = nullptr;
  ResidualReport residuals;
  HandOfGod input_hand_of_god;   // the raw retargeted input
  HandOfGod output_hand_of_god;  // the cleaned motion, same measure
  Deviation deviation;
  RetargetQuality quality;
  const RagdollValidation* ragdoll = nullptr;  // the "bullet" section, once validated
  FootMetrics feet;                  // key "feet"
  const EditSection* edit = nullptr; // key "edit" when set
  const InPlaceSection* in_place = nullptr;  // key "in_place" when set (cleanups)
  const WindowsSection* windows = nullptr;   // keys "windows" and "seams" when set (a take in windows)
};

std::string cleanupReportJson(const CleanupReport& report);

}  // namespace poise
