// The rig as a Bullet btMultiBody on a ground plane: the one place that includes Bullet
// (bullet_ragdoll.cpp). This interface speaks the rig's own conventions (body frames at the
// COM, aligned with the world at rest; joint rotations child in parent) so the controller in
// ragdoll_playback.cpp never sees Bullet's.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "poise/motion.hpp"
#include "poise/ragdoll.hpp"
#include "poise/rig.hpp"
#include "poise/solution.hpp"

namespace poise::validation {

// Joint coordinates with velocities.
struct RagdollState {
  JointPose pose;                                           // root = pelvis COM and orientation
  Eigen::Vector3d root_velocity = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d root_omega = Eigen::Vector3d::Zero();     // world
  // kJointCount: angular velocity of the child relative to its parent, child body frame.
  std::vector<Eigen::Vector3d> joint_omega;
};

class BulletRagdoll {
 public:
  // `motion`, when given, is the motion to be played: link pairs that touch in any of its frames
  // are left out of self-collision too (the optimizer does not keep limbs apart, and Bullet
  // resolves an overlap it starts in with an explosion).
  BulletRagdoll(const Rig& rig, const PhysicsSettings& physics, const RagdollOptions& options,
                const LinkTrajectory* motion = nullptr);
  ~BulletRagdoll();
  BulletRagdoll(const BulletRagdoll&) = delete;
  BulletRagdoll& operator=(const BulletRagdoll&) = delete;

  void setState(const RagdollState& state);
  RagdollState state() const;
  RigPose linkPoses() const;  // world COM and body-to-world orientation of every link

  // One Bullet step of h seconds with these joint torques (kJointCount, child body frame: the
  // torque the joint applies to its child, the parent receiving the opposite) held over it.
  // Nothing acts on the root but gravity, the ground and the joints.
  void step(double h, const std::vector<Eigen::Vector3d>& joint_torque);

  // The joint block of the inverse mass matrix at the current state (3 kJointCount square,
  // each joint's rows and columns in its child's body frame): joint accelerations per unit joint
  // torque. The controller uses it to make its PD implicit (docs/ragdoll.md).
  Eigen::MatrixXd jointInverseMass();

  // For tests: pushes `world_torque` on link `link` (and its opposite on `other`, unless -1)
  // as external link torques instead of a joint torque, then steps.
  void stepWithLinkTorque(double h, int link, int other, const Eigen::Vector3d& world_torque);

  // Pairs of links whose collision is on (not parent and child, not touching at rest).
  int selfCollisionPairs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace poise::validation
