// Retargeting: the rig is sized from the source's rest pose, each link follows the world
// rotation of its driver bone through a constant offset calibrated in the rest pose, and the
// link positions come from the rig's own forward kinematics (so the reference has no joint
// gaps), rooted at the source's root bone.
#include "poise/importers/retarget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "poise/error.hpp"
#include "units.hpp"

namespace poise {

namespace {

Eigen::Vector3d pos(const std::vector<Eigen::Affine3d>& w, int bone) { return w[bone].translation(); }

// A link's joint position: its joint bone, or part of the way toward another bone.
Eigen::Vector3d jointPos(const std::vector<Eigen::Affine3d>& w, const ResolvedBoneMap& m, int link) {
  const Eigen::Vector3d a = pos(w, m.joint[link]);
  return m.toward[link] >= 0 ? Eigen::Vector3d(a + m.fraction[link] * (pos(w, m.toward[link]) - a)) : a;
}

Eigen::Quaterniond rot(const std::vector<Eigen::Affine3d>& w, int bone) {
  return Eigen::Quaterniond(w[bone].rotation()).normalized();  // polar part: drops scale
}

RigLandmarks landmarksFrom(const std::vector<Eigen::Affine3d>& w, const ResolvedBoneMap& m) {
  RigLandmarks lm;
  for (int l = 0; l < kLinkCount; ++l) lm.joint[l] = jointPos(w, m, l);
  const double leg = (lm.joint[kThighL] - lm.joint[kShinL]).norm() + (lm.joint[kShinL] - lm.joint[kFootL]).norm();
  // Fallbacks use anthropometric ratios to the segment before (Winter's table).
  lm.head_top = m.end[kHead] >= 0 ? pos(w, m.end[kHead])
                                  : lm.joint[kHead] + Eigen::Vector3d::UnitY() * 0.13 / 0.49 * leg;
  const int hands[2] = {kHandL, kHandR}, feet[2] = {kFootL, kFootR};
  for (int s = 0; s < 2; ++s) {
    const int h = hands[s], f = feet[s];
    lm.hand_tip[s] = m.end[h] >= 0 ? pos(w, m.end[h])
                                   : lm.joint[h] + 0.108 / 0.146 * (lm.joint[h] - lm.joint[h - 1]);
    lm.toe_tip[s] = m.end[f] >= 0 ? pos(w, m.end[f]) : lm.joint[f];  // rig builder falls back
  }
  return lm;
}

// A frame in which the foot stands: among the frames whose ankle is within 2 cm of its lowest,
// the one where it moves least.
int stanceFrame(const std::vector<std::vector<Eigen::Vector3d>>& joints, int foot) {
  const int frames = static_cast<int>(joints.size());
  double lowest = 1e300;
  for (int t = 0; t < frames; ++t) lowest = std::min(lowest, joints[t][foot].y());
  int best = 0;
  double best_speed = 1e300;
  for (int t = 0; t < frames; ++t) {
    if (joints[t][foot].y() > lowest + 0.02) continue;
    const int a = std::max(t - 1, 0), b = std::min(t + 1, frames - 1);
    const double speed = (joints[b][foot] - joints[a][foot]).norm();
    if (speed < best_speed) {
      best_speed = speed;
      best = t;
    }
  }
  return best;
}

// The sole frame, expressed in the rest pose, that is level in the world when the foot has
// orientation `foot` (x toward the toes, y up, z to the right).
Eigen::Quaterniond soleInRest(const Eigen::Quaterniond& foot, const Eigen::Vector3d& toe_in_rest) {
  Eigen::Vector3d dir = foot * toe_in_rest;
  dir.y() = 0.0;
  if (dir.norm() < 1e-9) dir = foot * Eigen::Vector3d::UnitZ();
  dir.y() = 0.0;
  dir.normalize();
  Eigen::Matrix3d level;
  level << dir, Eigen::Vector3d::UnitY(), dir.cross(Eigen::Vector3d::UnitY());
  return (foot.conjugate() * Eigen::Quaterniond(level)).normalized();
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::vector<std::string> retargetWarnings(const RetargetResult& r) {
  std::vector<std::string> w;
  const double h = r.rig.height;
  if (h < kPlausibleStatureMin || h > kPlausibleStatureMax)
    w.push_back("stature " + fixed(h, 2) + " m is outside the human range " + fixed(kPlausibleStatureMin, 1) + "-" +
                fixed(kPlausibleStatureMax, 1) + " m (check the unit and the bone map); mass " +
                fixed(r.rig.total_mass, 1) + " kg" + (r.mass_from_stature ? " from that stature" : " as given"));
  if (r.quality.rms_mm > kRetargetRmsWarningMm)
    w.push_back("retarget joint distance RMS " + fixed(r.quality.rms_mm, 1) + " mm is above " +
                fixed(kRetargetRmsWarningMm, 0) + " mm: the rig follows this skeleton poorly (check the bone map)");
  return w;
}

}  // namespace

double massFromStature(double stature_m) {
  // Bounded to what poise_import_def accepts as a given mass.
  return std::clamp(kBodyMassIndex * stature_m * stature_m, 1.0, 1000.0);
}

RetargetResult retarget(SourceClip& clip, const BoneMap& map, const RetargetOptions& options) {
  if (clip.frames < 1) throw Error(ErrorCode::NoAnimation, "the clip has no frames");
  const ResolvedBoneMap resolved = resolveBoneMap(clip.skeleton, map);
  if (!resolved.missing.empty()) {
    std::string msg = "bone map '" + map.name + "' does not fit this skeleton: missing";
    for (const auto& b : resolved.missing) msg += " " + b;
    throw Error(ErrorCode::NotHumanoid, msg);
  }

  const UnitChoice units = detectUnits(clip, resolved, options.unit_scale);
  clip.unit_scale = units.scale;
  clip.unit_name = units.name;
  clip.to_rig_space = Eigen::Affine3d::Identity();
  clip.to_rig_space.scale(units.scale);
  clip.to_rig_space.prerotate(units.up_rotation);

  RetargetResult out;
  out.map = map;
  const auto rest = clip.restWorld();

  // Link orientation = driver's world rotation * offset; identity at rest by construction.
  std::array<Eigen::Quaterniond, kLinkCount> offset;
  for (int l = 0; l < kLinkCount; ++l) offset[l] = rot(rest, resolved.driver[l]).conjugate();
  std::vector<std::array<Eigen::Quaterniond, kLinkCount>> q(clip.frames);
  std::vector<std::vector<Eigen::Vector3d>> source_joints(clip.frames);
  for (int t = 0; t < clip.frames; ++t) {
    const auto world = clip.worldAt(t);
    for (int l = 0; l < kLinkCount; ++l) {
      q[t][l] = (rot(world, resolved.driver[l]) * offset[l]).normalized();
      source_joints[t].push_back(jointPos(world, resolved, l));
    }
  }

  RigLandmarks landmarks = landmarksFrom(rest, resolved);
  const int feet[2] = {kFootL, kFootR};
  for (int s = 0; s < 2; ++s) {
    const int t = stanceFrame(source_joints, feet[s]);
    landmarks.sole[s] = soleInRest(q[t][feet[s]], landmarks.toe_tip[s] - landmarks.joint[feet[s]]);
  }
  out.rig = buildRig(landmarks, options.total_mass > 0.0 ? options.total_mass : 70.0);
  if (!(options.total_mass > 0.0)) {  // the height does not depend on the mass: size, then weigh
    out.mass_from_stature = true;
    out.rig = buildRig(landmarks, massFromStature(out.rig.height));
  }
  const Rig& rig = out.rig;
  // The pelvis COM relative to the root bone, in the pelvis body frame.
  const Eigen::Vector3d root_to_com = rig.links[kPelvis].rest_com - rig.root_point;

  out.reference = LinkTrajectory(clip.frames, 1.0 / clip.rate);
  for (int t = 0; t < clip.frames; ++t) {
    JointPose jp;
    jp.root_orientation = q[t][kPelvis];
    jp.root_position = source_joints[t][kPelvis] + q[t][kPelvis] * root_to_com;
    jp.rotation.resize(kJointCount);
    for (int j = 0; j < kJointCount; ++j) jp.rotation[j] = q[t][rig.joints[j].parent].conjugate() * q[t][j + 1];
    out.reference.setFrame(t, forwardKinematics(rig, jp));
  }
  out.reference.alignHemispheres();

  if (options.ground_calibration) {
    out.ground_offset = -out.reference.lowestFootCorner(rig);
    out.reference.raise(out.ground_offset);
    for (int t = 0; t < clip.frames; ++t)
      for (auto& p : source_joints[t]) p.y() += out.ground_offset;
  }

  // Quality: rig joints (and the root point) against the source joints they stand for.
  double sum_sq = 0.0;
  for (int t = 0; t < clip.frames; ++t) {
    const RigPose pose = out.reference.frame(t);
    double frame_sq = 0.0, frame_max = 0.0;
    for (int l = 0; l < kLinkCount; ++l) {
      const Eigen::Vector3d rig_point = l == kPelvis ? Eigen::Vector3d(pose[kPelvis].p - pose[kPelvis].q * root_to_com)
                                                     : jointPositionFromChild(rig, pose, l - 1);
      const double d = 1000.0 * (rig_point - source_joints[t][l]).norm();
      frame_sq += d * d;
      frame_max = std::max(frame_max, d);
    }
    out.quality.frame_max_mm.push_back(frame_max);
    out.quality.frame_rms_mm.push_back(std::sqrt(frame_sq / kLinkCount));
    out.quality.max_mm = std::max(out.quality.max_mm, frame_max);
    sum_sq += frame_sq;
  }
  out.quality.rms_mm = std::sqrt(sum_sq / (kLinkCount * clip.frames));

  out.warnings = retargetWarnings(out);

  std::set<int> used;
  for (int l = 0; l < kLinkCount; ++l) {
    used.insert(resolved.joint[l]);
    used.insert(resolved.driver[l]);
    if (resolved.end[l] >= 0) used.insert(resolved.end[l]);
    if (resolved.toward[l] >= 0) used.insert(resolved.toward[l]);
  }
  for (size_t b = 0; b < clip.skeleton.bones.size(); ++b)
    if (!used.count(static_cast<int>(b))) out.unmapped_bones.push_back(clip.skeleton.bones[b].name);
  return out;
}

}  // namespace poise
