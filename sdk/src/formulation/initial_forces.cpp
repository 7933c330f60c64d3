// The starting forces of the solve: contact and joint forces and torques that make the
// reference balance as well as it can, instead of zeros that leave gravity unopposed.
//
// Per frame, from the reference poses and the same finite differences as the dynamics rows:
// each link's required force m (a - g) and torque dh/dt; the whole body's sum is shared among
// the foot corners near the ground by nonnegative least squares over the generators of the
// friction pyramid (n, n + mu d_i), and what the ground cannot give is left at the root.
// Joint forces and torques then follow from the leaves to the root, one link at a time.
#include <algorithm>
#include <cmath>

#include "formulation/cleanup_problem.hpp"
#include "util/nnls.hpp"

namespace poise::formulation {

namespace {
// Corners this close to the frame's lowest one, and below this height, may carry force (m).
constexpr double kSupportBand = 0.03, kSupportHeight = 0.10;

Eigen::Vector3d angularMomentum(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, const Eigen::Matrix3d& I,
                                double dt) {  // R0 I R0^T w over [q0, q1], as in AngularMomentumChange
  const Eigen::Vector3d w = (2.0 / dt) * (q1 * q0.conjugate()).vec();
  const Eigen::Matrix3d R = q0.toRotationMatrix();
  return R * (I * (R.transpose() * w));
}
}  // namespace

void CleanupProblem::initializeForces() {
  const Units& u = units_;
  const double L = u.length, mu = options_.physics.friction;
  const Eigen::Vector3d g = options_.physics.gravity * (u.time * u.time / u.length);
  const bool cyclic = options_.physics.cyclic;
  for (int j = 0; j < kJointCount; ++j)
    if (rig_.joints[j].parent >= rig_.joints[j].child) return;  // the recursion needs parents first
  if (frames_ < 3 && !cyclic) return;

  struct Pose {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
  };
  auto pose = [&](int t, int l) {  // scaled; neighbours across the cycle mapped like the rows
    const int w = wrap(t);
    const LinkPose& r = ref_.pose(w, l);
    Pose s{r.p / L, r.q};
    if (cyclic && (t < 0 || t >= frames_)) {
      const FrameMap m = mapFor(t);
      s.p = m.rot * s.p + m.shift;
      s.q = m.rot * s.q;
    }
    return s;
  };

  for (int t = 0; t < frames_; ++t) {
    // Open clips have no dynamics rows at their ends; those frames take their neighbour's values.
    const int c = cyclic ? t : std::clamp(t, 1, frames_ - 2);
    std::array<Eigen::Vector3d, kLinkCount> force, torque, position;
    std::array<Eigen::Matrix3d, kLinkCount> rot;
    Eigen::Vector3d total_f = Eigen::Vector3d::Zero(), total_n = Eigen::Vector3d::Zero();
    for (int l = 0; l < kLinkCount; ++l) {
      const double m = rig_.links[l].mass / u.mass;
      const Eigen::Matrix3d I = rig_.links[l].inertia / (u.mass * L * L);
      const Pose a = pose(c - 1, l), b = pose(c, l), d = pose(c + 1, l);
      force[l] = m * ((d.p - 2.0 * b.p + a.p) / (dt_ * dt_) - g);
      torque[l] = (angularMomentum(b.q, d.q, I, dt_) - angularMomentum(a.q, b.q, I, dt_)) / dt_;
      position[l] = b.p;
      rot[l] = b.q.toRotationMatrix();
      total_f += force[l];
      total_n += torque[l] + b.p.cross(force[l]);
    }

    // Ground forces: the corners near the ground, 5 pyramid generators each.
    std::vector<int> support;
    std::vector<Eigen::Vector3d> corner(contacts_);
    double lowest = 1e30;
    for (int k = 0; k < contacts_; ++k) {
      const int l = rig_.contacts[k].link;
      corner[k] = position[l] + rot[l] * (rig_.contacts[k].body_point / L);
      lowest = std::min(lowest, corner[k].y());
    }
    for (int k = 0; k < contacts_; ++k)
      if (corner[k].y() * L < kSupportHeight && (corner[k].y() - lowest) * L < kSupportBand) support.push_back(k);
    std::vector<Eigen::Vector3d> contact_force(contacts_, Eigen::Vector3d::Zero());
    std::vector<Eigen::VectorXd> coef(contacts_);
    if (!support.empty()) {
      const int n = 5 * static_cast<int>(support.size());
      Eigen::MatrixXd A(6, n);
      for (size_t s = 0; s < support.size(); ++s)
        for (int i = 0; i < 5; ++i) {
          const Eigen::Vector3d gen = Eigen::Vector3d::UnitY() + (i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(mu * kTangent[i - 1]));
          A.block<3, 1>(0, 5 * s + i) = gen;
          A.block<3, 1>(3, 5 * s + i) = corner[support[s]].cross(gen);
        }
      Eigen::VectorXd rhs(6);
      rhs << total_f, total_n;
      const Eigen::VectorXd x = nonnegativeLeastSquares(A, rhs);
      for (size_t s = 0; s < support.size(); ++s) {
        const int k = support[s];
        coef[k] = x.segment<5>(5 * s);
        contact_force[k] = A.block<3, 5>(0, 5 * s) * coef[k];
      }
    }

    // Joints, leaves first: link l's Newton and Euler rows solved for its proximal joint.
    std::array<Eigen::Vector3d, kJointCount> jf, jt;
    for (int l = kLinkCount - 1; l >= 1; --l) {
      const int j = l - 1;
      Eigen::Vector3d fsum = force[l], nsum = torque[l];
      for (int k = 0; k < contacts_; ++k)
        if (rig_.contacts[k].link == l) {
          fsum -= contact_force[k];
          nsum -= (rot[l] * (rig_.contacts[k].body_point / L)).cross(contact_force[k]);
        }
      for (int jc = 0; jc < kJointCount; ++jc)
        if (rig_.joints[jc].parent == l) {
          fsum += jf[jc];
          nsum += jt[jc] + (rot[l] * (rig_.joints[jc].anchor_parent / L)).cross(jf[jc]);
        }
      jf[j] = fsum;
      jt[j] = nsum - (rot[l] * (rig_.joints[j].anchor_child / L)).cross(jf[j]);
    }
    for (int j = 0; j < kJointCount; ++j)
      for (int i = 0; i < 3; ++i) {
        nlp_.setInitial(f(t, j) + i, jf[j][i]);
        nlp_.setInitial(tau(t, j) + i, jt[j][i]);
      }
    for (int k = 0; k < contacts_; ++k) {
      if (coef[k].size() == 0) continue;
      const int base = contact(t, k);
      nlp_.setInitial(base + kLambda, coef[k].sum());
      for (int i = 0; i < 4; ++i) nlp_.setInitial(base + kBeta + i, mu * coef[k][1 + i]);
      nlp_.setInitial(base + kSlackCone, mu * coef[k][0]);  // mu lambda - sum beta
    }
  }
}

}  // namespace poise::formulation
