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

struct RetargetOptions {
  double total_mass = 70.0;  // kg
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
};

// Sets clip.to_rig_space, clip.unit_scale and clip.unit_name (units and up axis), then builds
// the rig and the reference. Throws Error(NotHumanoid) when the map does not fit the skeleton.
RetargetResult retarget(SourceClip& clip, const BoneMap& map, const RetargetOptions& options = {});

}  // namespace poise
