// Characteristic units by the chapter's least-squares fit (eq. 4.14-4.15): every term of the
// problem has a typical magnitude u_i and dimension exponents (n_m, n_l, n_t); in units
// (M, L, T) it reads u_i / (M^n_m L^n_l T^n_t). Choose ln M, ln L, ln T to bring all the
// scaled magnitudes as close to 1 as possible: sum_i (ln u_i - n_i . ln U)^2 -> min.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "poise/scaling.hpp"

namespace poise {

namespace {
struct Magnitude {
  double value;
  double nm, nl, nt;
};
}  // namespace

Scaling fitScaling(const Rig& rig, const LinkTrajectory& ref, const PhysicsSettings& physics,
                   const ObjectiveWeights& w) {
  const double dt = ref.dt();
  const double g = physics.gravity.norm() > 0.0 ? physics.gravity.norm() : 9.81;
  const double weight = rig.total_mass * g;
  double mean_mass = 0.0, mean_inertia = 0.0;
  for (const RigLink& l : rig.links) {
    mean_mass += l.mass / kLinkCount;
    mean_inertia += l.inertia.trace() / 3.0 / kLinkCount;
  }
  // Typical link speeds and angular speeds of this reference (RMS over frames and links).
  double v2 = 0.0, w2 = 0.0;
  int n = 0;
  for (int t = 0; t + 1 < ref.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      v2 += ((ref.pose(t + 1, l).p - ref.pose(t, l).p) / dt).squaredNorm();
      w2 += (2.0 / dt * (ref.pose(t + 1, l).q * ref.pose(t, l).q.conjugate()).vec()).squaredNorm();
      ++n;
    }
  const double speed = n ? std::max(std::sqrt(v2 / n), 0.1) : 1.0;
  const double spin = n ? std::max(std::sqrt(w2 / n), 0.5) : 1.0;
  auto positive = [](double v) { return std::max(v, 1e-12); };

  // The magnitudes that enter the scaled problem: its variables, its parameters, and the
  // weights of its objective terms (each weight carries the inverse dimension of its term).
  const std::vector<Magnitude> terms = {
      {rig.restCom().y(), 0, 1, 0},        // link positions
      {weight / 2.0, 1, 1, -2},            // joint forces
      {0.1 * weight, 1, 2, -2},            // joint torques (~0.1 bw x 1 m)
      {weight / 4.0, 1, 1, -2},            // contact forces (4 corners carry the body)
      {speed, 0, 1, -1},                   // slip speeds, gamma
      {0.05, 0, 1, 0},                     // contact gaps
      {mean_mass, 1, 0, 0},                // link masses
      {dt, 0, 0, 1},                       // the time step
      {g, 0, 1, -2},                       // gravity
      {mean_inertia, 1, 2, 0},             // link inertias
      {spin, 0, 0, -1},                    // angular velocities
      // The orientation term m (1 - S) is in kg, so its weight times a mass is dimensionless
      // and says nothing about units; it is left out.
      {positive(w.link_position * mean_mass), 0, -2, 0},  // w m: 1 / m^2
      {positive(w.com_position), 0, -2, 0},               // 1 / m^2
      {positive(w.angular_velocity), 0, 0, 2},
      {positive(w.torque), -2, -4, 4},
      {positive(w.contact_variability), -2, -2, 4},
      {positive(w.torque_variability), -2, -4, 4},
  };
  Eigen::MatrixXd A(terms.size(), 3);
  Eigen::VectorXd b(terms.size());
  for (size_t i = 0; i < terms.size(); ++i) {
    A.row(i) << terms[i].nm, terms[i].nl, terms[i].nt;
    b[i] = std::log(terms[i].value);
  }
  const Eigen::Vector3d lnU = A.colPivHouseholderQr().solve(b);
  Scaling s;
  s.enabled = true;
  s.mass_kg = std::exp(lnU[0]);
  s.length_m = std::exp(lnU[1]);
  s.time_s = std::exp(lnU[2]);
  return s;
}

}  // namespace poise
