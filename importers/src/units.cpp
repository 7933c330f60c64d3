#include "units.hpp"

#include <cmath>

#include "poise/error.hpp"

namespace poise {

namespace {
struct Candidate {
  const char* name;
  double metres;
};
// CMU's BVH conversions use a unit of (1/0.45) inch = 5.644 cm.
constexpr Candidate kUnits[] = {{"m", 1.0},      {"dm", 0.1},      {"cm", 0.01},
                                {"mm", 0.001},   {"inch", 0.0254}, {"foot", 0.3048},
                                {"cmu", 0.0254 / 0.45},
                                // The CMU FBX conversions (Isaac Gym's) put CMU units under an
                                // armature scaled by 100 while declaring centimetres.
                                {"cmu_x100", 0.0254 / 45.0}};
// A declared unit is believed when it gives a stature in this range (metres).
constexpr double kPlausibleStature[2] = {0.2, 10.0};
constexpr double kTypicalStature = 1.70;
}  // namespace

UnitChoice detectUnits(const SourceClip& clip, const ResolvedBoneMap& map, double forced_scale) {
  // Rest pose in file space (to_rig_space not applied yet).
  SourceClip raw = clip;
  raw.to_rig_space = Eigen::Affine3d::Identity();
  const auto world = raw.restWorld();
  const Eigen::Vector3d ankles = 0.5 * (world[map.joint[kFootL]].translation() + world[map.joint[kFootR]].translation());
  const Eigen::Vector3d top = map.end[kHead] >= 0 ? world[map.end[kHead]].translation()
                                                  : world[map.joint[kHead]].translation();
  const Eigen::Vector3d span = top - ankles;
  // Ankle height ~3.9% of stature; without a head-top bone the head joint sits at ~87%.
  const double fraction = map.end[kHead] >= 0 ? 1.0 - 0.039 : 0.87 - 0.039;
  const double stature = span.norm() / fraction;
  if (!(stature > 0.0) || !std::isfinite(stature))
    throw Error(ErrorCode::NotHumanoid, "the rest pose has the head at the feet: cannot size the rig");

  UnitChoice u;
  int axis = 0;
  span.cwiseAbs().maxCoeff(&axis);
  Eigen::Vector3d file_up = Eigen::Vector3d::Zero();
  file_up[axis] = span[axis] > 0 ? 1.0 : -1.0;
  u.up_rotation = axis == 1 && span[axis] < 0
                      ? Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979323846, Eigen::Vector3d::UnitX()))
                      : Eigen::Quaterniond::FromTwoVectors(file_up, Eigen::Vector3d::UnitY());

  if (forced_scale > 0.0) {
    u.scale = forced_scale;
    u.name = "given";
    return u;
  }
  const double declared = clip.declared_unit * stature;
  if (clip.declared_unit > 0.0 && declared >= kPlausibleStature[0] && declared <= kPlausibleStature[1]) {
    u.scale = clip.declared_unit;
    u.name = clip.declared_unit_name.empty() ? "declared" : clip.declared_unit_name;
    return u;
  }
  double best = 1e300;
  for (const Candidate& c : kUnits) {
    const double err = std::abs(std::log(stature * c.metres / kTypicalStature));
    if (err < best) {
      best = err;
      u.scale = c.metres;
      u.name = c.name;
    }
  }
  return u;
}

}  // namespace poise
