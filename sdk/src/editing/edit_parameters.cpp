// Edit parameters: what an edit asks for, as the cyclic offset and gravity it solves under.
#include "poise/edit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "editing/cycle_geometry.hpp"

namespace poise {

using namespace editing;

namespace {

// The point the edited offsets are built about: the pelvis at the cycle's first frame, on
// the ground. An offset's yaw turns about the world origin, so its translation alone says
// nothing of the travel: a cycle 1 m from the origin turned by 10 degrees moves 0.17 m more.
Eigen::Vector3d cycleCentre(const EditBase& base) {
  Eigen::Vector3d c = base.targets.frames() > 0 ? base.targets.pose(0, kPelvis).p : Eigen::Vector3d::Zero();
  c.y() = 0.0;
  return c;
}

// Horizontal travel of the unedited clip per cycle, at that point.
Eigen::Vector3d travelChord(const EditBase& base) {
  const Eigen::Vector3d c = cycleCentre(base);
  Eigen::Vector3d d = base.offset.rotation() * c + base.offset.translation - c;
  d.y() = 0.0;
  return d;
}

// Horizontal direction of travel of the unedited clip.
Eigen::Vector3d travelDirection(const EditBase& base) {
  const Eigen::Vector3d d = travelChord(base);
  if (d.norm() > 1e-3) return d.normalized();
  Eigen::Vector3d f = base.targets.pose(0, kPelvis).q * Eigen::Vector3d::UnitZ();
  f.y() = 0.0;
  return f.norm() > 1e-6 ? f.normalized() : Eigen::Vector3d::UnitZ();
}

}  // namespace

void validateEditParameters(const EditParameters& p) {
  if (!std::isfinite(p.slope_deg) || !std::isfinite(p.heading_deg) || !std::isfinite(p.stride_m))
    bad("edit: parameters must be finite");
  if (std::abs(p.slope_deg) >= 60.0) bad("edit: slope must lie within (-60, 60) degrees");
  if (std::abs(p.heading_deg) > 360.0) bad("edit: heading change per cycle must lie within [-360, 360] degrees");
  if (p.stride_m < 0.0 || p.stride_m > 5.0) bad("edit: stride must be 0 (the clip's own) or in (0, 5] m");
  if (p.frames != 0 && (p.frames < 4 || p.frames > 1000)) bad("edit: frames per cycle must be 0 or in [4, 1000]");
}

EditParameters baseParameters(const EditBase& base) {
  EditParameters p;
  p.stride_m = travelChord(base).norm();
  p.frames = base.targets.frames();
  return p;
}

CyclicOffset editedOffset(const EditBase& base, const EditParameters& p) {
  validateEditParameters(p);
  const EditParameters own = baseParameters(base);
  const double stride = p.stride_m > 0.0 ? p.stride_m : own.stride_m;
  const double turn = p.heading_deg * kDeg;
  CyclicOffset o;
  o.yaw = base.offset.yaw + turn;
  // The chord of a turning cycle points half the turn away from the start's travel; the
  // translation is what takes the cycle's centre along that chord after the turn.
  const Eigen::Vector3d c = cycleCentre(base);
  const Eigen::Vector3d chord = stride * (yawRotation(0.5 * turn) * travelDirection(base));
  o.translation = c + chord - o.rotation() * c;
  o.translation.y() = 0.0;
  return o;
}

Eigen::Vector3d editedGravity(const EditBase& base, const EditParameters& p) {
  validateEditParameters(p);
  const double g = base.gravity.norm();
  const double a = p.slope_deg * kDeg;
  // Walking uphill along d on a slope seen in the slope's own frame (flat ground): gravity
  // pulls back down the slope.
  return g * (-std::sin(a) * travelDirection(base) - std::cos(a) * Eigen::Vector3d::UnitY());
}

}  // namespace poise
