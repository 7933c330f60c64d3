// The export stage: units and root motion applied to (skeleton, local transforms).
// File space relates to rig space (metres, Y up) by rig = R * s * file. A uniform scale
// commutes with every bone's rotation and scale, so R * s * L1 * ... * Lk equals
// R * L1' * ... * Lk' * s, where Li' is Li with its translation times s: baking the units
// scales every joint translation, puts R on the root bones, and leaves the trailing s to the
// meshes (their vertices and inverse-bind translations times s). Root motion is a rigid
// transform G (rig space) applied on the left of the root bones' worlds.
#include "poise/importers/export_skeleton.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "poise/error.hpp"

namespace poise {

namespace {

const char* const kRootBoneName = "root";

struct Rigid {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Rigid inverse() const {
    Rigid r;
    r.q = q.conjugate();
    r.t = -(r.q * t);
    return r;
  }
};

int guessHips(const SourceSkeleton& sk) {
  for (const char* key : {"hip", "pelvis"})
    for (size_t b = 0; b < sk.bones.size(); ++b) {
      std::string n = sk.bones[b].name;
      for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (n.find(key) != std::string::npos) return static_cast<int>(b);
    }
  return sk.bones.empty() ? -1 : 0;
}

// The twist about +Y of a rotation, in radians.
double yawOf(const Eigen::Quaterniond& q) { return 2.0 * std::atan2(q.y(), q.w()); }

}  // namespace

bool parseRootMotion(const std::string& text, RootMotion& out) {
  if (text == "hips") out = RootMotion::Hips;
  else if (text == "root-bone") out = RootMotion::RootBone;
  else if (text == "in-place") out = RootMotion::InPlace;
  else return false;
  return true;
}

const char* rootMotionName(RootMotion mode) {
  switch (mode) {
    case RootMotion::RootBone: return "root-bone";
    case RootMotion::InPlace: return "in-place";
    default: return "hips";
  }
}

std::vector<Eigen::Affine3d> ExportSkeleton::worldAt(int frame) const {
  const size_t nb = skeleton.bones.size();
  std::vector<Eigen::Affine3d> w(nb);
  for (size_t b = 0; b < nb; ++b) {
    const int p = skeleton.bones[b].parent;
    const BoneTransform& l = frame < 0 ? skeleton.bones[b].rest : locals[static_cast<size_t>(frame) * nb + b];
    w[b] = (p < 0 ? top.matrix() : w[p]) * l.matrix();
  }
  return w;
}

std::vector<Eigen::Affine3d> ExportSkeleton::restWorld() const { return worldAt(-1); }

ExportSkeleton exportSkeleton(const SourceSkeleton& source, const std::vector<BoneTransform>& locals, int frames,
                              double dt, const Eigen::Affine3d& to_rig_space, double unit_scale,
                              const ExportSkeletonOptions& o) {
  const size_t ns = source.bones.size();
  if (frames < 1 || ns == 0 || locals.size() != static_cast<size_t>(frames) * ns)
    throw Error(ErrorCode::InvalidArgument, "export: no frames, or poses that do not match the skeleton");
  if (!(unit_scale > 0.0) || !std::isfinite(unit_scale))
    throw Error(ErrorCode::InvalidArgument, "export: the unit scale is not a positive number");
  const double s = unit_scale;
  Eigen::Matrix3d rot, scl;
  to_rig_space.computeRotationScaling(&rot, &scl);
  const Eigen::Quaterniond R(rot);
  const bool root_bone = o.root_motion == RootMotion::RootBone;
  const int added = root_bone ? 1 : 0;
  int hips = o.hips_bone >= 0 && o.hips_bone < static_cast<int>(ns) ? o.hips_bone : guessHips(source);

  ExportSkeleton out;
  out.frames = frames;
  out.mesh_scale = o.keep_units ? 1.0 : s;
  if (o.keep_units) {
    out.top.rotation = R.normalized();
    out.top.scale = Eigen::Vector3d::Constant(s);
    out.top_is_identity = std::abs(s - 1.0) < 1e-12 && R.angularDistance(Eigen::Quaterniond::Identity()) < 1e-12;
  }
  if (root_bone) {
    SourceBone r;
    r.name = kRootBoneName;
    while (source.find(r.name) >= 0) r.name += "_";
    out.skeleton.bones.push_back(r);
    out.source_of_written.push_back(-1);
  }
  for (size_t b = 0; b < ns; ++b) {
    SourceBone bone = source.bones[b];
    bone.parent = bone.parent < 0 ? (root_bone ? 0 : -1) : bone.parent + added;
    out.skeleton.bones.push_back(bone);
    out.written_of_source.push_back(static_cast<int>(b) + added);
    out.source_of_written.push_back(static_cast<int>(b));
  }

  // A source root's local transform under `top` once G (rig space) is applied to its world.
  auto rootLocal = [&](const BoneTransform& l, const Rigid& g, bool g_identity) {
    BoneTransform w = l;
    if (o.keep_units) {
      if (g_identity) return w;
      const Eigen::Quaterniond c = R.conjugate() * g.q * R;  // G seen from file space
      w.rotation = (c * l.rotation).normalized();
      w.translation = (R.conjugate() * g.t) / s + c * l.translation;
    } else {
      w.rotation = (g.q * R * l.rotation).normalized();
      w.translation = g.t + g.q * (R * (s * l.translation));
    }
    return w;
  };
  auto innerLocal = [&](const BoneTransform& l) {
    BoneTransform w = l;
    if (!o.keep_units) w.translation *= s;
    return w;
  };
  auto addedLocal = [&](const Rigid& g) {
    BoneTransform w;
    if (o.keep_units) {
      w.rotation = (R.conjugate() * g.q * R).normalized();
      w.translation = (R.conjugate() * g.t) / s;
    } else {
      w.rotation = g.q.normalized();
      w.translation = g.t;
    }
    return w;
  };

  // Rest pose: the added root at the origin, the source's rest below it.
  for (size_t b = 0; b < ns; ++b) {
    SourceBone& bone = out.skeleton.bones[b + added];
    bone.rest = source.bones[b].parent < 0 ? rootLocal(source.bones[b].rest, Rigid{}, true) : innerLocal(source.bones[b].rest);
  }

  // The hips in rig space, per frame and at rest.
  auto hipsWorld = [&](int frame) {
    std::vector<int> chain;
    for (int k = hips; k >= 0; k = source.bones[k].parent) chain.push_back(k);
    Eigen::Affine3d w = to_rig_space;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      w = w * (frame < 0 ? source.bones[*it].rest : locals[static_cast<size_t>(frame) * ns + *it]).matrix();
    return w;
  };
  std::vector<Rigid> g(frames);  // applied on the left of the roots' rig-space worlds
  std::vector<Rigid> root(frames);
  if (o.root_motion == RootMotion::InPlace) {
    const Eigen::Vector3d first = hipsWorld(0).translation(), last = hipsWorld(frames - 1).translation();
    Eigen::Vector3d travel = last - first;
    travel.y() = 0.0;
    for (int f = 0; f < frames; ++f) {
      g[f].t = frames > 1 ? Eigen::Vector3d(-travel * (static_cast<double>(f) / (frames - 1))) : Eigen::Vector3d::Zero();
      out.removed_travel.push_back(-g[f].t);
    }
  } else if (root_bone) {
    Eigen::Matrix3d rest_rot, unused;
    hipsWorld(-1).computeRotationScaling(&rest_rot, &unused);
    const Eigen::Quaterniond rest_q(rest_rot);
    std::vector<double> yaw(frames);
    for (int f = 0; f < frames; ++f) {
      Eigen::Matrix3d r;
      const Eigen::Affine3d w = hipsWorld(f);
      w.computeRotationScaling(&r, &unused);
      double a = yawOf((Eigen::Quaterniond(r) * rest_q.conjugate()).normalized());
      if (f > 0) a += 2.0 * M_PI * std::round((yaw[f - 1] - a) / (2.0 * M_PI));  // unwrapped
      yaw[f] = a;
      root[f].t = Eigen::Vector3d(w.translation().x(), o.floor_height, w.translation().z());
    }
    const int half = std::max(0, static_cast<int>(std::lround(0.5 * o.heading_smoothing_s / dt)));
    for (int f = 0; f < frames; ++f) {
      const int a = std::max(0, f - half), b = std::min(frames - 1, f + half);
      double sum = 0.0;
      for (int k = a; k <= b; ++k) sum += yaw[k];
      root[f].q = Eigen::Quaterniond(Eigen::AngleAxisd(sum / (b - a + 1), Eigen::Vector3d::UnitY()));
      g[f] = root[f].inverse();
    }
  }

  const size_t nw = ns + added;
  const bool moves = o.root_motion != RootMotion::Hips;
  out.locals.resize(static_cast<size_t>(frames) * nw);
  for (int f = 0; f < frames; ++f) {
    BoneTransform* row = &out.locals[static_cast<size_t>(f) * nw];
    if (root_bone) row[0] = addedLocal(root[f]);
    for (size_t b = 0; b < ns; ++b) {
      const BoneTransform& l = locals[static_cast<size_t>(f) * ns + b];
      row[b + added] = source.bones[b].parent < 0 ? rootLocal(l, g[f], !moves) : innerLocal(l);
    }
  }
  return out;
}

ExportSkeleton exportSkeleton(const SourceClip& clip, const std::vector<BoneTransform>& locals, int frames,
                              double dt, const ExportSkeletonOptions& options) {
  return exportSkeleton(clip.skeleton, locals, frames, dt, clip.to_rig_space, clip.unit_scale, options);
}

}  // namespace poise
