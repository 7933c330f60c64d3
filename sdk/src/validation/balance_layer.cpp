#include "validation/balance_layer.hpp"

#include <cmath>

#include "validation/contact_distribution.hpp"

namespace poise::validation {

namespace {

Eigen::Vector3d rotationVector(Eigen::Quaterniond q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return 2.0 * std::atan2(s, q.w()) * q.vec() / s;
}

// Whether `link` is joint j's child or beyond it.
bool beyond(const Rig& rig, int j, int link) {
  for (int a = link; a >= 0; a = rig.links[a].parent)
    if (a == rig.joints[j].child) return true;
  return false;
}

Eigen::Vector3d jointPoint(const Rig& rig, const RigPose& pose, int j) {
  const RigJoint& joint = rig.joints[j];
  return pose[joint.parent].p + pose[joint.parent].q * joint.anchor_parent;
}

Eigen::Matrix3d worldInertia(const Rig& rig, const RigPose& pose, int l) {
  const Eigen::Matrix3d R = pose[l].q.toRotationMatrix();
  return R * rig.links[l].inertia * R.transpose();
}

}  // namespace

ReferenceMomentum referenceMomentum(const Rig& rig, const RigPose& prev, const RigPose& now, const RigPose& next,
                                    double h, const Eigen::Vector3d& gravity) {
  ReferenceMomentum r;
  std::vector<Eigen::Vector3d> v(kLinkCount), a(kLinkCount), w(kLinkCount), alpha(kLinkCount);
  double mass = 0.0;
  for (int l = 0; l < kLinkCount; ++l) {
    v[l] = (next[l].p - prev[l].p) / (2.0 * h);
    a[l] = (next[l].p - 2.0 * now[l].p + prev[l].p) / (h * h);
    const Eigen::Vector3d w_before = rotationVector(now[l].q * prev[l].q.conjugate()) / h;
    const Eigen::Vector3d w_after = rotationVector(next[l].q * now[l].q.conjugate()) / h;
    w[l] = 0.5 * (w_before + w_after);
    alpha[l] = (w_after - w_before) / h;
    const double m = rig.links[l].mass;
    mass += m;
    r.com += m * now[l].p;
    r.com_velocity += m * v[l];
    r.com_acceleration += m * a[l];
  }
  r.com /= mass;
  r.com_velocity /= mass;
  r.com_acceleration /= mass;
  // Each link's rate of angular momentum about its own COM, and the force its motion needs.
  std::vector<Eigen::Vector3d> spin_rate(kLinkCount), needed(kLinkCount);
  for (int l = 0; l < kLinkCount; ++l) {
    const Eigen::Matrix3d I = worldInertia(rig, now, l);
    spin_rate[l] = I * alpha[l] + w[l].cross(I * w[l]);
    needed[l] = rig.links[l].mass * (a[l] - gravity);
    r.angular_momentum_rate +=
        spin_rate[l] + (now[l].p - r.com).cross(rig.links[l].mass * (a[l] - r.com_acceleration));
    r.angular_momentum += I * w[l] + (now[l].p - r.com).cross(rig.links[l].mass * (v[l] - r.com_velocity));
  }
  r.root_orientation = now[kPelvis].q;
  r.root_omega = w[kPelvis];
  r.free_torque.assign(kJointCount, Eigen::Vector3d::Zero());
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector3d pivot = jointPoint(rig, now, j);
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (int l = 0; l < kLinkCount; ++l)
      if (beyond(rig, j, l)) t += spin_rate[l] + (now[l].p - pivot).cross(needed[l]);
    r.free_torque[j] = now[rig.joints[j].child].q.conjugate() * t;
  }
  return r;
}

ReferenceMomentum blend(const ReferenceMomentum& a, const ReferenceMomentum& b, double t) {
  ReferenceMomentum r;
  auto mix = [t](const Eigen::Vector3d& x, const Eigen::Vector3d& y) -> Eigen::Vector3d { return (1.0 - t) * x + t * y; };
  r.com = mix(a.com, b.com);
  r.com_velocity = mix(a.com_velocity, b.com_velocity);
  r.com_acceleration = mix(a.com_acceleration, b.com_acceleration);
  r.angular_momentum = mix(a.angular_momentum, b.angular_momentum);
  r.angular_momentum_rate = mix(a.angular_momentum_rate, b.angular_momentum_rate);
  r.root_orientation = a.root_orientation.slerp(t, b.root_orientation).normalized();
  r.root_omega = mix(a.root_omega, b.root_omega);
  r.free_torque.resize(a.free_torque.size());
  for (size_t j = 0; j < a.free_torque.size() && j < b.free_torque.size(); ++j)
    r.free_torque[j] = mix(a.free_torque[j], b.free_torque[j]);
  return r;
}

std::vector<Eigen::Vector3d> contactJointTorques(const Rig& rig, const RigPose& pose,
                                                 const std::vector<Eigen::Vector3d>& forces) {
  std::vector<Eigen::Vector3d> out(kJointCount, Eigen::Vector3d::Zero());
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector3d pivot = jointPoint(rig, pose, j);
    for (size_t c = 0; c < rig.contacts.size() && c < forces.size(); ++c) {
      const ContactPoint& cp = rig.contacts[c];
      if (!beyond(rig, j, cp.link)) continue;
      const Eigen::Vector3d at = pose[cp.link].p + pose[cp.link].q * cp.body_point;
      out[j] += (at - pivot).cross(forces[c]);
    }
  }
  return out;
}

void linkVelocities(const Rig& rig, const RigPose& pose, const RagdollState& s, std::vector<Eigen::Vector3d>& v,
                    std::vector<Eigen::Vector3d>& w) {
  v.assign(kLinkCount, Eigen::Vector3d::Zero());
  w.assign(kLinkCount, Eigen::Vector3d::Zero());
  v[kPelvis] = s.root_velocity;
  w[kPelvis] = s.root_omega;
  for (int j = 0; j < kJointCount; ++j) {  // parents come first in the tree's order
    const int c = rig.joints[j].child, p = rig.joints[j].parent;
    const Eigen::Vector3d pivot = jointPoint(rig, pose, j);
    w[c] = w[p] + pose[c].q * s.joint_omega[j];
    v[c] = v[p] + w[p].cross(pivot - pose[p].p) + w[c].cross(pose[c].p - pivot);
  }
}

BalanceCommand balanceCommand(const Rig& rig, const RigPose& pose, const RagdollState& state,
                              const ReferenceMomentum& ref, const Eigen::Vector3d& gravity, double friction,
                              const BalanceGains& gains) {
  BalanceCommand out;
  out.joint_torque.assign(kJointCount, Eigen::Vector3d::Zero());
  out.contact_force.assign(rig.contacts.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> v, w;
  linkVelocities(rig, pose, state, v, w);
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_v = Eigen::Vector3d::Zero();
  for (int l = 0; l < kLinkCount; ++l) {
    mass += rig.links[l].mass;
    com += rig.links[l].mass * pose[l].p;
    com_v += rig.links[l].mass * v[l];
  }
  com /= mass;
  com_v /= mass;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // whole body, about its COM
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();  // angular, about the COM
  for (int l = 0; l < kLinkCount; ++l) {
    const Eigen::Vector3d d = pose[l].p - com;
    const Eigen::Matrix3d I = worldInertia(rig, pose, l);
    inertia += I + rig.links[l].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    momentum += I * w[l] + d.cross(rig.links[l].mass * (v[l] - com_v));
  }
  const double wc = 2.0 * M_PI * gains.com_frequency_hz, wo = 2.0 * M_PI * gains.orientation_frequency_hz;
  const Eigen::Vector3d com_acc = ref.com_acceleration + wc * wc * (ref.com - com) +
                                  2.0 * gains.damping_ratio * wc * (ref.com_velocity - com_v);
  // Orientation feedback on the root, damping on the whole body's angular momentum: the root's
  // own angular velocity answers every joint torque at once (the pelvis is light), the body's
  // momentum only the ground, which is what this layer acts through.
  out.wanted_force = mass * (com_acc - gravity);
  out.wanted_moment = ref.angular_momentum_rate +
                      wo * wo * (inertia * rotationVector(ref.root_orientation * pose[kPelvis].q.conjugate())) +
                      2.0 * gains.damping_ratio * wo * (ref.angular_momentum - momentum);
  // The ground cannot be asked for more than a few body weights (an unreachable wish would only
  // make the joints fight).
  const double cap = gains.max_support * mass * gravity.norm();
  if (cap > 0.0 && out.wanted_force.norm() > cap) out.wanted_force *= cap / out.wanted_force.norm();

  ContactForceProblem problem;
  problem.normal = Eigen::Vector3d::UnitY();  // the ground plane y = 0 (a slope turns gravity)
  problem.friction = friction;
  problem.reference = com;
  problem.force = out.wanted_force;
  problem.moment = out.wanted_moment;
  std::vector<int> which;
  for (size_t c = 0; c < rig.contacts.size(); ++c) {
    const ContactPoint& cp = rig.contacts[c];
    const Eigen::Vector3d at = pose[cp.link].p + pose[cp.link].q * cp.body_point;
    if (at.y() > gains.contact_height) continue;
    problem.points.push_back(at);
    which.push_back(static_cast<int>(c));
  }
  out.touching = static_cast<int>(which.size());
  if (which.empty()) return out;
  const ContactForces forces = distributeContactForces(problem);
  for (size_t i = 0; i < which.size(); ++i) out.contact_force[which[i]] = forces.forces[i];
  const std::vector<Eigen::Vector3d> jt = contactJointTorques(rig, pose, out.contact_force);
  for (int j = 0; j < kJointCount; ++j) out.joint_torque[j] = -(pose[rig.joints[j].child].q.conjugate() * jt[j]);
  return out;
}

}  // namespace poise::validation
