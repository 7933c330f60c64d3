// In-place detection from the planted feet (poise/in_place.hpp). A corner counts as planted
// by its height alone: in an in-place clip the stance foot moves at walking speed, so speed
// cannot tell stance from swing; the most common velocity of the planted samples is then the
// belt's, robust to the heel and toe rolling at either end of a stance.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "poise/in_place.hpp"

namespace poise {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

// The most common velocity: from the median, the mean of the samples near it, a few times
// over. Corners rolling at heel strike and toe off skew the median toward the swing.
Eigen::Vector3d commonVelocity(const std::vector<Eigen::Vector3d>& samples) {
  std::vector<double> x, z;
  for (const Eigen::Vector3d& s : samples) {
    x.push_back(s.x());
    z.push_back(s.z());
  }
  Eigen::Vector3d v(median(x), 0.0, median(z));
  for (int pass = 0; pass < 10; ++pass) {
    const double radius = std::max(0.1, 0.2 * v.norm());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (const Eigen::Vector3d& s : samples)
      if ((s - v).norm() <= radius) {
        sum += s;
        ++n;
      }
    if (n == 0) break;
    v = sum / n;
  }
  return v;
}

// The least-squares slope of the pelvis' horizontal path.
Eigen::Vector3d hipsVelocity(const LinkTrajectory& frames) {
  const int T = frames.frames();
  if (T < 2) return Eigen::Vector3d::Zero();
  const double mean_t = 0.5 * (T - 1) * frames.dt();
  Eigen::Vector3d mean_p = Eigen::Vector3d::Zero();
  for (int t = 0; t < T; ++t) mean_p += frames.pose(t, kPelvis).p / T;
  Eigen::Vector3d num = Eigen::Vector3d::Zero();
  double den = 0.0;
  for (int t = 0; t < T; ++t) {
    const double dt = t * frames.dt() - mean_t;
    num += dt * (frames.pose(t, kPelvis).p - mean_p);
    den += dt * dt;
  }
  Eigen::Vector3d v = num / den;
  v.y() = 0.0;
  return v;
}

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

const char* inPlaceModeName(InPlaceMode mode) {
  switch (mode) {
    case InPlaceMode::Yes: return "yes";
    case InPlaceMode::No: return "no";
    case InPlaceMode::Auto: break;
  }
  return "auto";
}

InPlaceDetection detectInPlace(const Rig& rig, const LinkTrajectory& frames) {
  InPlaceDetection d;
  const int T = frames.frames();
  d.hips_velocity = hipsVelocity(frames);
  if (T < 2) {
    d.reason = "too few frames to tell";
    return d;
  }
  // The ground: the median over frames of the lowest corner, where a foot stands in a walk or
  // a run; the single lowest corner can be a stumble or a T-pose 40-90 mm below the stances.
  std::vector<double> lowest(T, std::numeric_limits<double>::infinity());
  for (const ContactPoint& c : rig.contacts)
    for (int t = 0; t < T; ++t) {
      const LinkPose& p = frames.pose(t, c.link);
      lowest[t] = std::min(lowest[t], (p.p + p.q * c.body_point).y());
    }
  const double ground = median(lowest);
  // Per foot and frame pair, the corner lowest over the two: the pivot of a rolling foot, still
  // on still ground from heel strike to toe off.
  std::vector<Eigen::Vector3d> all;
  for (int foot : {kFootL, kFootR})
    for (int t = 0; t + 1 < T; ++t) {
      const LinkPose &pa = frames.pose(t, foot), &pb = frames.pose(t + 1, foot);
      double best = std::numeric_limits<double>::infinity();
      Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
      for (const ContactPoint& c : rig.contacts) {
        if (c.link != foot) continue;
        const Eigen::Vector3d ca = pa.p + pa.q * c.body_point, cb = pb.p + pb.q * c.body_point;
        if (ca.y() + cb.y() < best) {
          best = ca.y() + cb.y();
          a = ca;
          b = cb;
        }
      }
      if (!std::isfinite(best) || a.y() - ground > kInPlaceContactHeightM || b.y() - ground > kInPlaceContactHeightM)
        continue;
      Eigen::Vector3d v = (b - a) / frames.dt();
      v.y() = 0.0;
      all.push_back(v);
    }
  d.stance_samples = static_cast<int>(all.size());
  d.stance_velocity = commonVelocity(all);
  const double speed = d.stance_velocity.norm();
  const double tolerance = std::max(0.1, 0.35 * speed);
  int coherent = 0;
  for (const Eigen::Vector3d& v : all) coherent += (v - d.stance_velocity).norm() <= tolerance;
  d.coherent_fraction = all.empty() ? 0.0 : static_cast<double>(coherent) / all.size();

  if (d.stance_samples < kInPlaceMinSamples) {
    d.reason = format("too few planted foot corners to tell (%.0f corner-frames, %.0f needed)", d.stance_samples,
                      kInPlaceMinSamples);
    return d;
  }
  if (speed < kInPlaceMinSpeedMps) {
    d.reason = format("the planted feet are still (%.2f m/s)", speed);
    return d;
  }
  if (d.coherent_fraction < kInPlaceMinCoherent) {
    d.reason = format("the planted feet do not move together (%.0f %% at their common %.2f m/s)",
                      100.0 * d.coherent_fraction, speed);
    return d;
  }
  const double hips = d.hips_velocity.norm();
  if (hips > kInPlaceMaxHipsFraction * speed) {
    d.reason = format("the hips travel (%.2f m/s) while the planted feet slide (%.2f m/s): foot skating, not in place",
                      hips, speed);
    return d;
  }
  d.detected = true;
  d.reason = format("the planted feet move backwards together at %.2f m/s while the hips stay (%.2f m/s)", speed, hips);
  return d;
}

LinkTrajectory withTravel(const LinkTrajectory& frames, const Eigen::Vector3d& velocity) {
  LinkTrajectory out = frames;
  const Eigen::Vector3d v(velocity.x(), 0.0, velocity.z());
  for (int t = 0; t < out.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) out.pose(t, l).p += v * (t * out.dt());
  return out;
}

}  // namespace poise
