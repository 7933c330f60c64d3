#include "poise/error.hpp"
#include "poise/motion.hpp"

namespace poise {

RigPose forwardKinematics(const Rig& rig, const JointPose& jp) {
  if (static_cast<int>(jp.rotation.size()) != kJointCount)
    throw Error(ErrorCode::InvalidArgument, "forward kinematics: need one rotation per joint");
  RigPose pose(kLinkCount);
  pose[kPelvis].p = jp.root_position;
  pose[kPelvis].q = jp.root_orientation.normalized();
  // Parents precede children in link order, so one pass suffices.
  for (int j = 0; j < kJointCount; ++j) {
    const RigJoint& joint = rig.joints[j];
    const LinkPose& parent = pose[joint.parent];
    LinkPose& child = pose[joint.child];
    child.q = (parent.q * jp.rotation[j]).normalized();
    child.p = parent.p + parent.q * joint.anchor_parent - child.q * joint.anchor_child;
  }
  return pose;
}

JointPose jointPoseFromLinks(const Rig& rig, const RigPose& pose) {
  if (static_cast<int>(pose.size()) != kLinkCount)
    throw Error(ErrorCode::InvalidArgument, "joint pose: need one pose per link");
  JointPose jp;
  jp.root_position = pose[kPelvis].p;
  jp.root_orientation = pose[kPelvis].q;
  jp.rotation.resize(kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    const RigJoint& joint = rig.joints[j];
    jp.rotation[j] = (pose[joint.parent].q.conjugate() * pose[joint.child].q).normalized();
  }
  return jp;
}

Eigen::Vector3d jointPositionFromChild(const Rig& rig, const RigPose& pose, int j) {
  const RigJoint& joint = rig.joints[j];
  return pose[joint.child].p + pose[joint.child].q * joint.anchor_child;
}

Eigen::Vector3d jointPositionFromParent(const Rig& rig, const RigPose& pose, int j) {
  const RigJoint& joint = rig.joints[j];
  return pose[joint.parent].p + pose[joint.parent].q * joint.anchor_parent;
}

RigPose restPose(const Rig& rig) {
  RigPose pose(kLinkCount);
  for (int l = 0; l < kLinkCount; ++l) pose[l].p = rig.links[l].rest_com;
  return pose;
}

}  // namespace poise
