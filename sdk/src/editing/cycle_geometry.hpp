// Small geometry shared by the edits and the transition: turns about vertical, pose blends.
#pragma once
#include <cmath>
#include <string>

#include "poise/error.hpp"
#include "poise/motion.hpp"

namespace poise::editing {

constexpr double kDeg = M_PI / 180.0;

[[noreturn]] inline void bad(const std::string& m) { throw Error(ErrorCode::InvalidArgument, m); }

inline Eigen::Quaterniond yawRotation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
}

inline LinkPose lerpPose(const LinkPose& a, const LinkPose& b, double w) {
  LinkPose p;
  p.p = (1.0 - w) * a.p + w * b.p;
  p.q = a.q.slerp(w, b.q).normalized();
  return p;
}

}  // namespace poise::editing
