// Motion in the rig's two coordinate systems:
//  - maximal coordinates (what the optimizer works in): per frame, per link, the COM position
//    and the body-to-world unit quaternion;
//  - joint coordinates: the root (pelvis) pose and each joint's rotation of the child
//    relative to its parent, q_child = q_parent * r_joint.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "poise/rig.hpp"

namespace poise {

struct LinkPose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();                 // COM, world, m
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();       // body to world, unit
};

using RigPose = std::vector<LinkPose>;  // kLinkCount entries, indexed by Link

struct JointPose {
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero();     // pelvis COM, world
  Eigen::Quaterniond root_orientation = Eigen::Quaterniond::Identity();
  std::vector<Eigen::Quaterniond> rotation;                    // kJointCount, child in parent
};

// A fixed-rate sequence of rig poses.
class LinkTrajectory {
 public:
  LinkTrajectory() = default;
  LinkTrajectory(int frames, double dt);

  int frames() const { return frames_; }
  double dt() const { return dt_; }
  double duration() const { return frames_ > 0 ? (frames_ - 1) * dt_ : 0.0; }

  LinkPose& pose(int frame, int link) { return poses_[frame * kLinkCount + link]; }
  const LinkPose& pose(int frame, int link) const { return poses_[frame * kLinkCount + link]; }
  RigPose frame(int t) const;
  void setFrame(int t, const RigPose& pose);

  // Makes successive quaternions of each link lie in one hemisphere (q_t . q_t+1 >= 0).
  void alignHemispheres();
  // Whole-body centre of mass at frame t.
  Eigen::Vector3d com(const Rig& rig, int t) const;
  // Height of the lowest foot contact corner over all frames.
  double lowestFootCorner(const Rig& rig) const;
  // Moves every frame up by dy (metres).
  void raise(double dy);

 private:
  int frames_ = 0;
  double dt_ = 0.0;
  std::vector<LinkPose> poses_;
};

// Resamples to a new time step by lerp of positions and slerp of orientations. The first
// frame is kept; the last new frame is the last one that fits inside the old duration.
LinkTrajectory resample(const LinkTrajectory& in, double new_dt);

// Joint coordinates to link poses: each child is placed so its joint point meets the
// parent's, so the result has no joint gaps.
RigPose forwardKinematics(const Rig& rig, const JointPose& pose);
// Link poses to joint coordinates (exact inverse of forwardKinematics for gap-free poses;
// positions other than the root's are not used).
JointPose jointPoseFromLinks(const Rig& rig, const RigPose& pose);

// World position of joint j as seen from its child and from its parent; they coincide when
// the pose has no gap.
Eigen::Vector3d jointPositionFromChild(const Rig& rig, const RigPose& pose, int joint);
Eigen::Vector3d jointPositionFromParent(const Rig& rig, const RigPose& pose, int joint);

// The rig's rest pose in link coordinates.
RigPose restPose(const Rig& rig);

}  // namespace poise
