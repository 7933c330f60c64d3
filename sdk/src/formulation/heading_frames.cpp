#include "formulation/heading_frames.hpp"

#include <algorithm>
#include <cmath>

namespace poise::formulation {

std::vector<Eigen::Quaterniond> headingFrames(const Rig& rig, const LinkTrajectory& motion, bool cyclic,
                                              const CyclicOffset& offset) {
  const int T = motion.frames();
  std::vector<Eigen::Quaterniond> out(T, Eigen::Quaterniond::Identity());
  if (T == 0) return out;
  std::vector<Eigen::Vector3d> c(T);
  for (int t = 0; t < T; ++t) c[t] = motion.com(rig, t);
  const Eigen::Quaterniond r = offset.rotation();
  auto comAt = [&](int t) -> Eigen::Vector3d {
    if (!cyclic) return c[std::clamp(t, 0, T - 1)];
    int n = 0;
    while (t >= T) { t -= T; ++n; }
    while (t < 0) { t += T; --n; }
    Eigen::Vector3d x = c[t];
    for (; n > 0; --n) x = r * x + offset.translation;
    for (; n < 0; ++n) x = r.conjugate() * (x - offset.translation);
    return x;
  };
  const int k = std::max(1, std::min(5, T / 4));
  for (int t = 0; t < T; ++t) {
    const int a = cyclic ? t - k : std::max(t - k, 0), b = cyclic ? t + k : std::min(t + k, T - 1);
    Eigen::Vector3d v = comAt(b) - comAt(a);
    v.y() = 0.0;
    const double speed = b > a ? v.norm() / ((b - a) * motion.dt()) : 0.0;
    const Eigen::Vector3d facing = motion.pose(t, kPelvis).q * Eigen::Vector3d::UnitZ();
    const double yaw_f = std::atan2(facing.x(), facing.z());
    double yaw = yaw_f;
    if (speed > 1e-6) {
      const double yaw_v = std::atan2(v.x(), v.z());
      const double blend = std::clamp(speed / 0.3, 0.0, 1.0);
      yaw = yaw_f + blend * std::remainder(yaw_v - yaw_f, 2.0 * M_PI);
    }
    out[t] = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
  }
  return out;
}

}  // namespace poise::formulation
