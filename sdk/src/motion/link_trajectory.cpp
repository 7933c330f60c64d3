#include <limits>
#include <algorithm>
#include <cmath>

#include "poise/error.hpp"
#include "poise/motion.hpp"

namespace poise {

LinkTrajectory::LinkTrajectory(int frames, double dt) : frames_(frames), dt_(dt) {
  if (frames < 0 || !(dt > 0.0) || !std::isfinite(dt))
    throw Error(ErrorCode::InvalidArgument, "trajectory: need frames >= 0 and a positive time step");
  poses_.resize(static_cast<size_t>(frames) * kLinkCount);
}

RigPose LinkTrajectory::frame(int t) const {
  return RigPose(poses_.begin() + t * kLinkCount, poses_.begin() + (t + 1) * kLinkCount);
}

void LinkTrajectory::setFrame(int t, const RigPose& pose) {
  for (int l = 0; l < kLinkCount; ++l) this->pose(t, l) = pose[l];
}

void LinkTrajectory::alignHemispheres() {
  for (int l = 0; l < kLinkCount; ++l)
    for (int t = 1; t < frames_; ++t) {
      Eigen::Quaterniond& q = pose(t, l).q;
      if (pose(t - 1, l).q.dot(q) < 0.0) q.coeffs() = -q.coeffs();
    }
}

Eigen::Vector3d LinkTrajectory::com(const Rig& rig, int t) const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int l = 0; l < kLinkCount; ++l) c += rig.links[l].mass * pose(t, l).p;
  return c / rig.total_mass;
}

double LinkTrajectory::lowestFootCorner(const Rig& rig) const {
  double lowest = std::numeric_limits<double>::infinity();
  for (int t = 0; t < frames_; ++t)
    for (const ContactPoint& c : rig.contacts) {
      const LinkPose& p = pose(t, c.link);
      lowest = std::min(lowest, (p.p + p.q * c.body_point).y());
    }
  return lowest;
}

void LinkTrajectory::raise(double dy) {
  for (LinkPose& p : poses_) p.p.y() += dy;
}

LinkTrajectory resample(const LinkTrajectory& in, double new_dt) {
  if (!(new_dt > 0.0) || !std::isfinite(new_dt))
    throw Error(ErrorCode::InvalidArgument, "resample: the time step must be positive");
  if (in.frames() == 0) return LinkTrajectory(0, new_dt);
  // A small tolerance keeps the last frame when the durations match up to rounding.
  const int frames = 1 + static_cast<int>(std::floor(in.duration() / new_dt + 1e-9));
  LinkTrajectory out(frames, new_dt);
  for (int k = 0; k < frames; ++k) {
    const double s = k * new_dt / in.dt();
    const int i = std::min(static_cast<int>(std::floor(s)), in.frames() - 1);
    const int j = std::min(i + 1, in.frames() - 1);
    const double w = std::clamp(s - i, 0.0, 1.0);
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose &a = in.pose(i, l), &b = in.pose(j, l);
      LinkPose& o = out.pose(k, l);
      o.p = (1.0 - w) * a.p + w * b.p;
      o.q = a.q.slerp(w, b.q).normalized();  // Eigen's slerp takes the short way round
    }
  }
  return out;
}

}  // namespace poise
