// Foot sliding and clearance from the trajectory, load shares from the contact forces
// (poise/validation.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "poise/validation.hpp"

namespace poise {

namespace {

void addLoadShares(const Rig& rig, const Solution& solution, double body_weight, FootMetrics& m) {
  const int K = static_cast<int>(rig.contacts.size());
  const int T = solution.trajectory.frames();
  if (K == 0 || static_cast<int>(solution.contact_force.size()) != T * K) return;
  double share_sum = 0.0;
  for (int foot : {kFootL, kFootR})
    for (int t = 0; t < T; ++t) {
      double total = 0.0, most = 0.0;
      for (int k = 0; k < K; ++k)
        if (rig.contacts[k].link == foot) {
          const double n = std::max(0.0, solution.contactForce(t, k, K).y());
          total += n;
          most = std::max(most, n);
        }
      if (!(total >= 0.1 * body_weight) || !(total > 0.0)) continue;
      ++m.stance_foot_frames;
      share_sum += most / total;
      if (most >= 0.9 * total) ++m.single_corner_frames;
    }
  if (m.stance_foot_frames > 0) m.max_corner_share_mean = share_sum / m.stance_foot_frames;
}

}  // namespace

FootMetrics footMetrics(const Rig& rig, const Solution& solution, const PhysicsSettings& physics,
                        double contact_height_m) {
  FootMetrics m;
  addLoadShares(rig, solution, rig.total_mass * physics.gravity.norm(), m);
  const LinkTrajectory& motion = solution.trajectory;
  const int T = motion.frames();
  if (T < 2) return m;
  auto corner = [&](int t, const ContactPoint& c) {
    if (t >= 0) {
      const LinkPose& p = motion.pose(t, c.link);
      return Eigen::Vector3d(p.p + p.q * c.body_point);
    }
    const LinkPose p = physics.offset.applyInverse(motion.pose(T - 1, c.link));  // cyclic: frame -1
    return Eigen::Vector3d(p.p + p.q * c.body_point);
  };
  double sum = 0.0;
  for (const ContactPoint& c : rig.contacts) {
    for (int t = physics.cyclic ? 0 : 1; t < T; ++t) {
      const Eigen::Vector3d a = corner(t - 1, c), b = corner(t, c);
      if (a.y() > contact_height_m || b.y() > contact_height_m) continue;
      const double d = 1000.0 * Eigen::Vector2d(b.x() - a.x(), b.z() - a.z()).norm();
      sum += d;
      m.sliding_max_mm = std::max(m.sliding_max_mm, d);
      ++m.contact_frames;
    }
  }
  if (m.contact_frames > 0) m.sliding_mm_per_contact_frame = sum / m.contact_frames;
  m.clearance_min_mm = std::numeric_limits<double>::infinity();
  for (int foot : {kFootL, kFootR}) {
    double peak = -std::numeric_limits<double>::infinity();
    for (int t = 0; t < T; ++t) {
      double lowest = std::numeric_limits<double>::infinity();
      for (const ContactPoint& c : rig.contacts)
        if (c.link == foot) lowest = std::min(lowest, corner(t, c).y());
      if (std::isfinite(lowest)) peak = std::max(peak, lowest);
    }
    if (std::isfinite(peak)) m.clearance_min_mm = std::min(m.clearance_min_mm, 1000.0 * peak);
  }
  if (!std::isfinite(m.clearance_min_mm)) m.clearance_min_mm = 0.0;
  return m;
}

}  // namespace poise
