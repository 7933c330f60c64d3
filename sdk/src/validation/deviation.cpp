#include <algorithm>
#include <cmath>

#include "poise/error.hpp"
#include "poise/validation.hpp"

namespace poise {

Deviation deviationFrom(const Rig& rig, const LinkTrajectory& result, const LinkTrajectory& reference) {
  if (result.frames() != reference.frames())
    throw Error(ErrorCode::InvalidArgument, "deviation: result and reference differ in length");
  Deviation d;
  const int T = result.frames();
  if (T == 0) return d;
  double pos = 0.0, ang = 0.0, com = 0.0;
  for (int t = 0; t < T; ++t) {
    for (int l = 0; l < kLinkCount; ++l) {
      pos += (result.pose(t, l).p - reference.pose(t, l).p).squaredNorm();
      const double a = result.pose(t, l).q.angularDistance(reference.pose(t, l).q);
      ang += a * a;
    }
    com += (result.com(rig, t) - reference.com(rig, t)).squaredNorm();
  }
  d.link_position_rms_mm = 1000.0 * std::sqrt(pos / (T * kLinkCount));
  d.orientation_rms_deg = 180.0 / M_PI * std::sqrt(ang / (T * kLinkCount));
  d.com_rms_mm = 1000.0 * std::sqrt(com / T);
  return d;
}

}  // namespace poise
