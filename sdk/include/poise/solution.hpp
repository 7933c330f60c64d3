// A physically processed motion: the rig's trajectory plus every force that explains it.
// This is what the optimizer produces and what validation checks, independently.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "poise/motion.hpp"
#include "poise/rig.hpp"

namespace poise {

// Rigid motion between successive cycles of a cyclic clip: frame T is H(frame 0), where H
// rotates by `yaw` about the vertical (world Y) and then translates by `translation`.
struct CyclicOffset {
  double yaw = 0.0;                                            // radians
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();       // metres, horizontal

  Eigen::Quaterniond rotation() const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
  }
  LinkPose apply(const LinkPose& pose) const;     // H(pose)
  LinkPose applyInverse(const LinkPose& pose) const;  // H^-1(pose)
};

// The physical setting a motion is checked in.
struct PhysicsSettings {
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, -9.81, 0.0);  // m/s^2; a slope rotates it
  double friction = 1.0;      // Coulomb coefficient between foot and ground
  bool cyclic = false;
  CyclicOffset offset;        // used when cyclic
};

// The cyclic offset that best maps the reference's first frame onto the frame after its last
// (extrapolated by one step), as rotation about vertical + horizontal translation.
CyclicOffset cyclicOffsetFromReference(const LinkTrajectory& reference);

struct Solution {
  LinkTrajectory trajectory;
  // frames x joints, world frame: force and torque that joint j applies to its child
  // (the parent receives the opposite), at the joint point.
  std::vector<Eigen::Vector3d> joint_force;
  std::vector<Eigen::Vector3d> joint_torque;
  // frames x rig.contacts, world frame: total ground force on each foot corner, friction
  // included.
  std::vector<Eigen::Vector3d> contact_force;

  const Eigen::Vector3d& jointForce(int t, int j) const { return joint_force[t * kJointCount + j]; }
  const Eigen::Vector3d& jointTorque(int t, int j) const { return joint_torque[t * kJointCount + j]; }
  const Eigen::Vector3d& contactForce(int t, int k, int contacts) const { return contact_force[t * contacts + k]; }
};

}  // namespace poise
