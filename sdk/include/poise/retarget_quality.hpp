// How closely a retargeted rig follows the source skeleton it was fitted to.
#pragma once
#include <vector>

namespace poise {

// How closely the rig follows the source skeleton: distance between each rig joint and the
// source joint it stands for.
struct RetargetQuality {
  std::vector<double> frame_max_mm;  // per frame, worst joint
  std::vector<double> frame_rms_mm;  // per frame, RMS over joints
  double max_mm = 0.0;
  double rms_mm = 0.0;               // RMS over all frames and joints
};

}  // namespace poise
