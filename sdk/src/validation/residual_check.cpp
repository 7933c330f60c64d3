// Newton-Euler, joint, ground-contact and complementarity residuals of a Solution, recomputed
// from its trajectory and forces with the discretization of docs/method.md. Nothing here
// is shared with the optimizer's formulation, so a bug there cannot cancel out here.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "poise/error.hpp"
#include "poise/validation.hpp"

namespace poise {

namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();  // ground y = 0, normal +Y

// Link poses of frames -1..T: those outside 0..T-1 exist only for cyclic motions, where
// frame T = H(frame 0) and frame -1 = H^-1(frame T-1).
class Frames {
 public:
  Frames(const LinkTrajectory& trajectory, const CyclicOffset& offset)
      : trajectory_(trajectory), offset_(offset) {}

  LinkPose pose(int t, int link) const {
    const int frames = trajectory_.frames();
    LinkPose p = t < 0          ? offset_.applyInverse(trajectory_.pose(frames - 1, link))
                 : t >= frames ? offset_.apply(trajectory_.pose(0, link))
                               : trajectory_.pose(t, link);
    p.q.normalize();  // a rotation matrix needs a unit quaternion
    return p;
  }

 private:
  const LinkTrajectory& trajectory_;
  const CyclicOffset& offset_;
};

// World angular velocity over [a, b]: (2/dt) vec(q_b conj(q_a)). q and -q are the same
// orientation, so the product is taken the short way round (what the same-hemisphere
// constraint ensures in the optimizer; a cyclic wrap may flip the sign).
Eigen::Vector3d angularVelocity(const LinkPose& a, const LinkPose& b, double dt) {
  const Eigen::Quaterniond d = b.q * a.q.conjugate();
  return (d.w() < 0.0 ? -2.0 : 2.0) / dt * d.vec();
}

// Angular momentum over [a, b] about the COM, world: R_a I R_a^T w.
Eigen::Vector3d angularMomentum(const Eigen::Matrix3d& inertia, const LinkPose& a,
                                const LinkPose& b, double dt) {
  const Eigen::Matrix3d R = a.q.toRotationMatrix();
  return R * inertia * R.transpose() * angularVelocity(a, b, dt);
}

Eigen::Vector3d cornerPosition(const Rig& rig, const LinkPose& foot, int contact) {
  return foot.p + foot.q * rig.contacts[contact].body_point;
}

void requireSize(size_t actual, size_t expected, const char* what) {
  if (actual != expected)
    throw Error(ErrorCode::InvalidArgument, std::string("residual check: ") + what + " has " +
                                                std::to_string(actual) + " entries, expected " +
                                                std::to_string(expected));
}

}  // namespace

ResidualReport checkResiduals(const Rig& rig, const Solution& solution,
                              const PhysicsSettings& physics) {
  const LinkTrajectory& trajectory = solution.trajectory;
  const int frames = trajectory.frames();
  const int contacts = static_cast<int>(rig.contacts.size());
  requireSize(rig.links.size(), kLinkCount, "rig links");
  requireSize(rig.joints.size(), kJointCount, "rig joints");
  requireSize(solution.joint_force.size(), size_t(frames) * kJointCount, "joint_force");
  requireSize(solution.joint_torque.size(), size_t(frames) * kJointCount, "joint_torque");
  requireSize(solution.contact_force.size(), size_t(frames) * contacts, "contact_force");

  const double dt = trajectory.dt();
  const double mu = physics.friction;
  const Eigen::Vector3d& g = physics.gravity;
  const double bw = rig.total_mass * g.norm();
  const Frames at(trajectory, physics.offset);

  ResidualReport report;
  report.force_max_per_link_n.assign(kLinkCount, 0.0);
  report.torque_max_per_link_nm.assign(kLinkCount, 0.0);

  // Newton-Euler at every dynamics frame.
  const int first = physics.cyclic ? 0 : 1;
  const int last = physics.cyclic ? frames - 1 : frames - 2;
  for (int t = first; t <= last; ++t) {
    std::array<Eigen::Vector3d, kLinkCount> force, torque;  // residuals being accumulated
    std::array<LinkPose, kLinkCount> now;
    for (int l = 0; l < kLinkCount; ++l) {
      const RigLink& link = rig.links[l];
      const LinkPose prev = at.pose(t - 1, l), next = at.pose(t + 1, l);
      now[l] = at.pose(t, l);
      force[l] = link.mass * (next.p - 2.0 * now[l].p + prev.p) / (dt * dt) - link.mass * g;
      torque[l] = (angularMomentum(link.inertia, now[l], next, dt) -
                   angularMomentum(link.inertia, prev, now[l], dt)) / dt;
    }
    // Joint j pushes its child with (f, tau) at the joint point and its parent with the
    // opposite; the residual subtracts what each link receives.
    for (int j = 0; j < kJointCount; ++j) {
      const RigJoint& joint = rig.joints[j];
      const Eigen::Vector3d& f = solution.jointForce(t, j);
      const Eigen::Vector3d& tau = solution.jointTorque(t, j);
      const Eigen::Vector3d r_child = now[joint.child].q * joint.anchor_child;
      const Eigen::Vector3d r_parent = now[joint.parent].q * joint.anchor_parent;
      force[joint.child] -= f;
      torque[joint.child] -= tau + r_child.cross(f);
      force[joint.parent] += f;
      torque[joint.parent] += tau + r_parent.cross(f);
    }
    for (int k = 0; k < contacts; ++k) {
      const int l = rig.contacts[k].link;
      const Eigen::Vector3d& f = solution.contactForce(t, k, contacts);
      force[l] -= f;
      torque[l] -= (now[l].q * rig.contacts[k].body_point).cross(f);
    }
    Eigen::Vector3d whole = Eigen::Vector3d::Zero();
    for (int l = 0; l < kLinkCount; ++l) {
      whole += force[l];
      report.force_max_per_link_n[l] = std::max(report.force_max_per_link_n[l], force[l].norm());
      report.torque_max_per_link_nm[l] = std::max(report.torque_max_per_link_nm[l], torque[l].norm());
    }
    report.whole_body_force_max_n = std::max(report.whole_body_force_max_n, whole.norm());
  }
  for (int l = 0; l < kLinkCount; ++l) {
    report.force_max_n = std::max(report.force_max_n, report.force_max_per_link_n[l]);
    report.torque_max_nm = std::max(report.torque_max_nm, report.torque_max_per_link_nm[l]);
  }
  if (bw > 0.0) {
    report.force_max_bw = report.force_max_n / bw;
    report.torque_max_bwm = report.torque_max_nm / bw;
  }

  // Kinematic and contact checks at every frame.
  for (int t = 0; t < frames; ++t) {
    const RigPose pose = trajectory.frame(t);
    for (int j = 0; j < kJointCount; ++j) {
      const double gap = (jointPositionFromChild(rig, pose, j) - jointPositionFromParent(rig, pose, j)).norm();
      report.joint_gap_max_mm = std::max(report.joint_gap_max_mm, 1000.0 * gap);
    }
    for (int k = 0; k < contacts; ++k) {
      const int l = rig.contacts[k].link;
      const Eigen::Vector3d x = cornerPosition(rig, at.pose(t, l), k);
      const double height = kUp.dot(x);
      const Eigen::Vector3d& f = solution.contactForce(t, k, contacts);
      const double normal = kUp.dot(f);
      // The friction model is the pyramid of docs/method.md (directions +-X, +-Z): its bound is
      // on |f_x| + |f_z|, which a sliding corner's force reaches; the round cone's |f_t| does not
      // when it slides off the axes.
      const double tangential = std::abs(f.x()) + std::abs(f.z());
      report.penetration_max_mm = std::max(report.penetration_max_mm, -1000.0 * height);
      report.friction_cone_max_n =
          std::max({report.friction_cone_max_n, tangential - mu * normal, -normal});
      report.complementarity_gap_max =
          std::max(report.complementarity_gap_max, std::max(height, 0.0) * std::max(normal, 0.0));
      if (t >= 1) {
        // Slipping is allowed only with the friction force on the cone's edge.
        const Eigen::Vector3d v = (x - cornerPosition(rig, at.pose(t - 1, l), k)) / dt;
        const double slip = (v - kUp.dot(v) * kUp).norm();
        report.complementarity_slip_max = std::max(
            report.complementarity_slip_max, slip * std::max(0.0, mu * normal - tangential));
      }
    }
  }
  // The same two products in the chapter's reference units (8 kg, 0.5 m, 0.025 s: force unit
  // 6400 N, length 0.5 m, velocity 20 m/s), comparable with the solver's schedule values.
  const double ref_force = 8.0 * 0.5 / (0.025 * 0.025);
  report.complementarity_max_reference = std::max(report.complementarity_gap_max / (ref_force * 0.5),
                                                  report.complementarity_slip_max / (ref_force * 20.0));
  return report;
}

}  // namespace poise
