#include <algorithm>
#include <cmath>
#include <vector>

#include "poise/error.hpp"
#include "poise/validation.hpp"

namespace poise {

Deviation deviationFrom(const Rig& rig, const LinkTrajectory& result, const LinkTrajectory& reference) {
  if (result.frames() != reference.frames())
    throw Error(ErrorCode::InvalidArgument, "deviation: result and reference differ in length");
  Deviation d;
  const int T = result.frames();
  if (T == 0) return d;
  std::vector<double> link_pos(kLinkCount, 0.0), link_ang(kLinkCount, 0.0);
  double pos = 0.0, ang = 0.0, com = 0.0;
  for (int t = 0; t < T; ++t) {
    double frame_pos = 0.0, frame_ang = 0.0;
    for (int l = 0; l < kLinkCount; ++l) {
      const double p = (result.pose(t, l).p - reference.pose(t, l).p).squaredNorm();
      const double a = result.pose(t, l).q.angularDistance(reference.pose(t, l).q);
      frame_pos += p;
      frame_ang += a * a;
      link_pos[l] += p;
      link_ang[l] += a * a;
    }
    const double c = (result.com(rig, t) - reference.com(rig, t)).squaredNorm();
    pos += frame_pos;
    ang += frame_ang;
    com += c;
    d.link_position_rms_mm_by_frame.push_back(1000.0 * std::sqrt(frame_pos / kLinkCount));
    d.orientation_rms_deg_by_frame.push_back(180.0 / M_PI * std::sqrt(frame_ang / kLinkCount));
    d.com_mm_by_frame.push_back(1000.0 * std::sqrt(c));
  }
  for (int l = 0; l < kLinkCount; ++l) {
    d.link_position_rms_mm_by_link.push_back(1000.0 * std::sqrt(link_pos[l] / T));
    d.orientation_rms_deg_by_link.push_back(180.0 / M_PI * std::sqrt(link_ang[l] / T));
  }
  d.link_position_rms_mm = 1000.0 * std::sqrt(pos / (T * kLinkCount));
  d.orientation_rms_deg = 180.0 / M_PI * std::sqrt(ang / (T * kLinkCount));
  d.com_rms_mm = 1000.0 * std::sqrt(com / T);
  return d;
}

}  // namespace poise
