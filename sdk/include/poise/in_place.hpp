// In-place input: a locomotion clip exported "in place" (the hips do not travel, the stance
// feet slide backwards as on a treadmill). Cleaned as it is, the optimizer tracks the sliding
// feet (a moonwalk); cleaned as the travelling motion it stands for, the stance feet are still.
// Detection, and the travel added to (and later taken off) a trajectory (docs/method.md).
#pragma once
#include <Eigen/Core>
#include <string>

#include "poise/motion.hpp"
#include "poise/rig.hpp"

namespace poise {

// What the feet and the hips of a trajectory say about in-place motion.
struct InPlaceDetection {
  bool detected = false;
  // Over the foot-frame pairs in contact (the foot's lowest corner within
  // kInPlaceContactHeightM of the ground, the median over frames of the lowest corner, at both
  // frames): that corner's most common horizontal velocity (the mean of those near it, from
  // the median on), m/s.
  Eigen::Vector3d stance_velocity = Eigen::Vector3d::Zero();
  // The pelvis' horizontal velocity, the least-squares slope of its path over the frames.
  Eigen::Vector3d hips_velocity = Eigen::Vector3d::Zero();
  int stance_samples = 0;          // foot-frame pairs in contact
  double coherent_fraction = 0.0;  // of those, the share moving with the common velocity
  std::string reason;              // why it is, or is not, in place (one sentence)
  // The velocity that makes the stance feet still: -stance_velocity.
  Eigen::Vector3d travelVelocity() const { return -stance_velocity; }
};

// The thresholds of detection: stance feet moving together at this speed at least, while the
// hips move at most this fraction of it.
constexpr double kInPlaceContactHeightM = 0.03;
constexpr double kInPlaceMinSpeedMps = 0.25;
constexpr double kInPlaceMaxHipsFraction = 0.3;
constexpr double kInPlaceMinCoherent = 0.35;
constexpr int kInPlaceMinSamples = 8;

// Detects in-place motion: enough stance samples, their common velocity at least
// kInPlaceMinSpeedMps, at least kInPlaceMinCoherent of them within max(0.1 m/s, 35 %) of it,
// and the hips' velocity at most
// kInPlaceMaxHipsFraction of the stance speed. Standing and travelling clips have still
// stance feet and are not in place.
InPlaceDetection detectInPlace(const Rig& rig, const LinkTrajectory& frames);

// Whether a cleanup looks for in-place input (auto), always treats it so, or never.
enum class InPlaceMode { Auto, Yes, No };

struct InPlaceOptions {
  InPlaceMode mode = InPlaceMode::Auto;
  // Exports of the result keep the travel added (default: they take it off again, so an
  // in-place input comes back in place).
  bool keep_travel = false;
};

// What a cleanup did about in-place input, for its report and the C API.
struct InPlaceSection {
  InPlaceMode mode = InPlaceMode::Auto;
  InPlaceDetection detection;
  bool applied = false;       // the travel was added to the reference before the solve
  bool keep_travel = false;   // exports keep it
  Eigen::Vector3d travel_velocity = Eigen::Vector3d::Zero();  // added, m/s (zero unless applied)
  // Exports take the travel off: applied and not kept.
  bool removedOnExport() const { return applied && !keep_travel; }
};

const char* inPlaceModeName(InPlaceMode mode);  // "auto", "yes", "no"

// Every link moved horizontally by velocity * (t * dt), frame 0 unchanged: a constant
// travel added (a negative velocity takes it off again).
LinkTrajectory withTravel(const LinkTrajectory& frames, const Eigen::Vector3d& velocity);

}  // namespace poise
