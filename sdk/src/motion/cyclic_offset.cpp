#include "poise/solution.hpp"

namespace poise {

// H(x) = Rz x + translation, with Rz the yaw about world Y; orientations turn with it.
LinkPose CyclicOffset::apply(const LinkPose& pose) const {
  const Eigen::Quaterniond r = rotation();
  return {r * pose.p + translation, r * pose.q};
}

// H^-1(x) = Rz^T (x - translation).
LinkPose CyclicOffset::applyInverse(const LinkPose& pose) const {
  const Eigen::Quaterniond r_inv = rotation().conjugate();
  return {r_inv * (pose.p - translation), r_inv * pose.q};
}

}  // namespace poise
