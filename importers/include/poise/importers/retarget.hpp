// Source clip + bone map -> a rig sized from the source skeleton and the reference
// trajectory of its link poses.
#pragma once
#include <string>
#include <vector>

#include "poise/importers/bone_map.hpp"
#include "poise/motion.hpp"
#include "poise/retarget_quality.hpp"
#include "poise/rig.hpp"
#include "poise/source_clip.hpp"

namespace poise {

// Mass from stature when none is given: a body-mass index of kBodyMassIndex kg/m^2 (about the
// worldwide adult mean) times the stature squared, 61 kg at 1.60 m, 78 kg at 1.80 m.
constexpr double kBodyMassIndex = 24.0;
double massFromStature(double stature_m);
// Outside these statures (m) and above this retarget RMS (mm) a clip carries a warning.
constexpr double kPlausibleStatureMin = 1.0, kPlausibleStatureMax = 2.3;
constexpr double kRetargetRmsWarningMm = 30.0;

struct RetargetOptions {
  double total_mass = 0.0;   // kg; 0 = from the stature (massFromStature)
  double unit_scale = 0.0;   // metres per file unit; 0 = detect from the skeleton's height
  bool ground_calibration = true;  // shift so the lowest foot corner over the clip is at y = 0
};

struct RetargetResult {
  Rig rig;
  LinkTrajectory reference;
  BoneMap map;
  std::vector<std::string> unmapped_bones;  // source bones no link uses
  RetargetQuality quality;
  double ground_offset = 0.0;               // metres added to every height
  bool mass_from_stature = false;           // total_mass was 0: the rig's mass follows its height
  // Implausible stature (a unit or map problem, or not a human), a poor retarget: one
  // sentence each, for the log, the report and poise_clip_get_warning.
  std::vector<std::string> warnings;
};

// Sets clip.to_rig_space, clip.unit_scale and clip.unit_name (units and up axis), then builds
// the rig and the reference. Throws Error(NotHumanoid) when the map does not fit the skeleton.
RetargetResult retarget(SourceClip& clip, const BoneMap& map, const RetargetOptions& options = {});

}  // namespace poise
