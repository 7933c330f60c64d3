// The tracking controller's balance layer (docs/ragdoll.md, "The tracking controller"): the
// whole-body momentum rate the ragdoll should have (the target's, plus feedback on its centre of
// mass and root orientation) is asked of the ground through the feet that touch it, and the
// joint torques that make the feet push that way come from the rig's inverse dynamics. Joint
// torques only: nothing acts on the root.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "validation/bullet_ragdoll.hpp"

namespace poise::validation {

// The target's whole-body quantities at one frame, from its link poses by finite differences.
struct ReferenceMomentum {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();       // about the COM
  Eigen::Vector3d angular_momentum_rate = Eigen::Vector3d::Zero();  // about the COM
  Eigen::Quaterniond root_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d root_omega = Eigen::Vector3d::Zero();  // world
  // Per joint, child body frame of the target: the torque that moves the joint's subtree as the
  // target does with no contact force on it (Newton-Euler over the subtree, gravity included).
  std::vector<Eigen::Vector3d> free_torque;
};

// Frame `now` with its neighbours (h apart).
ReferenceMomentum referenceMomentum(const Rig& rig, const RigPose& prev, const RigPose& now, const RigPose& next,
                                    double h, const Eigen::Vector3d& gravity);
// Linear between a and b (slerp for the orientation), a at t = 0.
ReferenceMomentum blend(const ReferenceMomentum& a, const ReferenceMomentum& b, double t);

// Per joint, world: sum over the contacts beyond the joint of (p_c - joint point) x f_c, the
// torque about the joint of those contact forces (J^T f for a ball joint). `forces` per
// rig.contacts.
std::vector<Eigen::Vector3d> contactJointTorques(const Rig& rig, const RigPose& pose,
                                                 const std::vector<Eigen::Vector3d>& forces);

// The ragdoll's link velocities (world) from its state, by the rig's kinematics.
void linkVelocities(const Rig& rig, const RigPose& pose, const RagdollState& state, std::vector<Eigen::Vector3d>& v,
                    std::vector<Eigen::Vector3d>& w);

struct BalanceGains {
  double com_frequency_hz = 2.0;          // centre of mass position/velocity feedback
  double orientation_frequency_hz = 3.0;  // root orientation/angular velocity feedback
  double damping_ratio = 1.0;
  double contact_height = 0.01;  // a foot corner this close to the ground (m) is touching
  double max_support = 2.5;      // the ground force asked for is at most this many body weights
};

struct BalanceCommand {
  std::vector<Eigen::Vector3d> joint_torque;   // kJointCount, ragdoll's child frames: -J^T f
  std::vector<Eigen::Vector3d> contact_force;  // per rig.contacts, world; zero when not touching
  Eigen::Vector3d wanted_force = Eigen::Vector3d::Zero();   // total ground force asked for
  Eigen::Vector3d wanted_moment = Eigen::Vector3d::Zero();  // about the ragdoll's COM
  int touching = 0;                                         // corners touching
};

// `ref` is the target at this instant (blend of two frames).
BalanceCommand balanceCommand(const Rig& rig, const RigPose& pose, const RagdollState& state,
                              const ReferenceMomentum& ref, const Eigen::Vector3d& gravity, double friction,
                              const BalanceGains& gains);

}  // namespace poise::validation
