// The inverse of the retarget: rig link poses back to local transforms of the source bones.
// A driver bone's world rotation is its link's orientation times the rest-pose offset the
// retarget calibrated (link = driver * rest_world(driver)^-1); the pelvis driver also takes
// the translation that puts the root bone on the rig's root point. Other bones keep the
// clip's local transforms, so fingers, toes and twist bones move with their parents.
#include <algorithm>

#include "poise/error.hpp"
#include "poise/importers/gltf_export.hpp"

namespace poise {

namespace {
Eigen::Quaterniond polar(const Eigen::Affine3d& m) {
  Eigen::Matrix3d r, s;
  m.computeRotationScaling(&r, &s);
  return Eigen::Quaterniond(r).normalized();
}
}  // namespace

std::vector<BoneTransform> sourcePoseFromRig(const SourceClip& clip, const RetargetResult& rt,
                                             const LinkTrajectory& motion, int first_clip_frame,
                                             double ground_shift) {
  const ResolvedBoneMap m = resolveBoneMap(clip.skeleton, rt.map);
  if (!m.missing.empty()) throw Error(ErrorCode::NotHumanoid, "the bone map does not fit the clip's skeleton");
  if (motion.frames() < 1) throw Error(ErrorCode::InvalidArgument, "the motion has no frames");
  const size_t nb = clip.skeleton.bones.size();
  const auto rest = clip.restWorld();

  // The first link (in link order) a bone drives; bones shared by two links follow the first.
  std::vector<int> link_of(nb, -1);
  for (int l = kLinkCount - 1; l >= 0; --l) link_of[m.driver[l]] = l;
  const int root_driver = m.driver[kPelvis], root_joint = m.joint[kPelvis];
  // Joint bones that do not hang below their parent link's driver (feet under IK control
  // bones): rotations above them do not place them, so they move with the rig's joint (by
  // how far the joint moved from the reference at that frame, keeping the retarget's own
  // small offset, so an export of the reference gives back the source).
  std::vector<int> detached_joint(nb, -1);
  for (int l = 1; l < kLinkCount; ++l) {
    const int bone = m.joint[l], above = m.driver[linkParent(l)];
    if (m.toward[l] >= 0 || bone == above) continue;
    int k = clip.skeleton.bones[bone].parent;
    while (k >= 0 && k != above) k = clip.skeleton.bones[k].parent;
    if (k < 0) detached_joint[bone] = l - 1;
  }

  const Eigen::Quaterniond up(clip.to_rig_space.rotation());  // rig = scale * up * file
  const Eigen::Affine3d to_file = clip.to_rig_space.inverse();
  const Eigen::Vector3d root_to_com = rt.rig.links[kPelvis].rest_com - rt.rig.root_point;

  std::vector<BoneTransform> out(static_cast<size_t>(motion.frames()) * nb);
  std::vector<Eigen::Affine3d> world(nb), source_world(nb);  // file space
  const bool any_detached = std::any_of(detached_joint.begin(), detached_joint.end(), [](int l) { return l >= 0; });
  auto jointAt = [&](const LinkTrajectory& traj, int frame, const RigJoint& j, double shift) {
    const LinkPose& child = traj.pose(frame, j.child);
    Eigen::Vector3d at = child.p + child.q * j.anchor_child;
    at.y() -= rt.ground_offset + shift;
    return at;
  };
  for (int t = 0; t < motion.frames(); ++t) {
    const int src = std::clamp(first_clip_frame + t, 0, clip.frames - 1);
    if (any_detached)
      for (size_t b = 0; b < nb; ++b) {
        const int p = clip.skeleton.bones[b].parent;
        source_world[b] = (p < 0 ? Eigen::Affine3d::Identity() : source_world[p]) * clip.at(src, static_cast<int>(b)).matrix();
      }
    const LinkPose& pelvis = motion.pose(t, kPelvis);
    Eigen::Vector3d root_rig = pelvis.p - pelvis.q * root_to_com;
    root_rig.y() -= rt.ground_offset + ground_shift;
    const Eigen::Vector3d root_file = to_file * root_rig;
    for (size_t b = 0; b < nb; ++b) {
      BoneTransform local = clip.at(src, static_cast<int>(b));
      const int p = clip.skeleton.bones[b].parent;
      const Eigen::Affine3d parent = p < 0 ? Eigen::Affine3d::Identity() : world[p];
      if (link_of[b] >= 0) {
        const Eigen::Quaterniond w_rig = motion.pose(t, link_of[b]).q * Eigen::Quaterniond(rest[b].rotation());
        const Eigen::Quaterniond w_file = up.conjugate() * w_rig;
        local.rotation = (polar(parent).conjugate() * w_file).normalized();
      }
      if (detached_joint[b] >= 0) {
        const RigJoint& j = rt.rig.joints[detached_joint[b]];
        const Eigen::Vector3d moved = src < rt.reference.frames()
                                          ? Eigen::Vector3d(jointAt(motion, t, j, ground_shift) - jointAt(rt.reference, src, j, 0.0))
                                          : Eigen::Vector3d::Zero();
        const Eigen::Vector3d at_file = source_world[b].translation() + to_file.linear() * moved;
        local.translation = (parent.inverse() * at_file).eval();
      }
      if (static_cast<int>(b) == root_driver) {
        // Where the root joint bone lands with this translation, then the shift that puts it
        // on the rig's root point (the joint bone may sit below the driver, e.g. Body > Hips).
        Eigen::Affine3d w = parent * local.matrix();
        Eigen::Vector3d joint_at = w.translation();
        if (root_joint != root_driver) {
          std::vector<int> chain;
          for (int k = root_joint; k >= 0 && k != root_driver; k = clip.skeleton.bones[k].parent) chain.push_back(k);
          Eigen::Affine3d rel = Eigen::Affine3d::Identity();
          for (auto it = chain.rbegin(); it != chain.rend(); ++it) rel = rel * clip.at(src, *it).matrix();
          joint_at = (w * rel).translation();
        }
        local.translation += parent.linear().inverse() * (root_file - joint_at);
      }
      out[static_cast<size_t>(t) * nb + b] = local;
      world[b] = parent * local.matrix();
    }
  }
  return out;
}

}  // namespace poise
