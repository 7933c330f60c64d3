// Unit and up-axis detection from a humanoid skeleton's rest pose.
#pragma once
#include <string>

#include "poise/importers/bone_map.hpp"
#include "poise/source_clip.hpp"

namespace poise {

struct UnitChoice {
  double scale = 1.0;       // metres per file unit
  std::string name;         // "m", "cm", "cmu", ...
  Eigen::Quaterniond up_rotation = Eigen::Quaterniond::Identity();  // file up -> +Y
};

// The up axis is the file axis closest to the ankle-to-head direction. The unit is
// `forced_scale` when > 0; else the file's declared unit (clip.declared_unit) when it gives a
// plausible stature; else the candidate that gives the stature closest to 1.7 m.
UnitChoice detectUnits(const SourceClip& clip, const ResolvedBoneMap& map, double forced_scale);

}  // namespace poise
