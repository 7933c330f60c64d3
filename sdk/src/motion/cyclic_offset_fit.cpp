// The offset between cycles, fitted to the reference: the rotation about vertical and the
// horizontal translation that best carry the first frame onto the last (Procrustes in the
// ground plane over the link COMs, equally weighted).
#include <cmath>

#include "poise/solution.hpp"

namespace poise {

CyclicOffset cyclicOffsetFromReference(const LinkTrajectory& ref) {
  CyclicOffset off;
  if (ref.frames() < 2) return off;
  const int last = ref.frames() - 1;
  Eigen::Vector2d ca = Eigen::Vector2d::Zero(), cb = Eigen::Vector2d::Zero();
  for (int l = 0; l < kLinkCount; ++l) {
    ca += Eigen::Vector2d(ref.pose(0, l).p.x(), ref.pose(0, l).p.z()) / kLinkCount;
    cb += Eigen::Vector2d(ref.pose(last, l).p.x(), ref.pose(last, l).p.z()) / kLinkCount;
  }
  double C = 0.0, S = 0.0;
  for (int l = 0; l < kLinkCount; ++l) {
    const Eigen::Vector2d a = Eigen::Vector2d(ref.pose(0, l).p.x(), ref.pose(0, l).p.z()) - ca;
    const Eigen::Vector2d b = Eigen::Vector2d(ref.pose(last, l).p.x(), ref.pose(last, l).p.z()) - cb;
    // R_y(psi) (x, z) = (c x + s z, -s x + c z); maximize sum b . R a.
    C += a.x() * b.x() + a.y() * b.y();
    S += a.y() * b.x() - a.x() * b.y();
  }
  off.yaw = std::atan2(S, C);
  const Eigen::Vector3d a3(ca.x(), 0.0, ca.y()), b3(cb.x(), 0.0, cb.y());
  off.translation = b3 - off.rotation() * a3;
  off.translation.y() = 0.0;
  return off;
}

}  // namespace poise
