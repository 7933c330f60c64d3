// The weight list and the one check of a solve's settings.
#include <cmath>
#include <string>

#include "poise/error.hpp"
#include "poise/settings.hpp"

namespace poise {

namespace {

struct WeightEntry {
  const char* name;
  double ObjectiveWeights::*field;
};

// The order is the C API's POISE_WEIGHT_* and never changes: new weights go at the end.
constexpr WeightEntry kWeights[kWeightCount] = {
    {"link_position", &ObjectiveWeights::link_position},
    {"com_position", &ObjectiveWeights::com_position},
    {"link_orientation", &ObjectiveWeights::link_orientation},
    {"angular_velocity", &ObjectiveWeights::angular_velocity},
    {"torque", &ObjectiveWeights::torque},
    {"contact_variability", &ObjectiveWeights::contact_variability},
    {"torque_variability", &ObjectiveWeights::torque_variability},
    {"foot_load_spread", &ObjectiveWeights::foot_load_spread},
    {"com_over_feet", &ObjectiveWeights::com_over_feet},
    {"knee_direction", &ObjectiveWeights::knee_direction},
    {"foot_ground_velocity", &ObjectiveWeights::foot_ground_velocity},
    {"gap_angular_velocity", &ObjectiveWeights::gap_angular_velocity},
};

[[noreturn]] void refuse(const std::string& field, const std::string& rule, double value) {
  char got[32];
  std::snprintf(got, sizeof got, "%g", value);
  throw Error(ErrorCode::InvalidArgument, "settings." + field + " must be " + rule + " (got " + got + ")");
}

void positive(const char* field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) refuse(field, "finite and > 0", v);
}
void nonNegative(const std::string& field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) refuse(field, "finite and >= 0", v);
}

}  // namespace

const char* weightName(int index) { return index >= 0 && index < kWeightCount ? kWeights[index].name : nullptr; }

double& weightAt(ObjectiveWeights& weights, int index) { return weights.*kWeights[index].field; }
double weightAt(const ObjectiveWeights& weights, int index) { return weights.*kWeights[index].field; }

void validateSettings(const SolveSettings& o) {
  const bool penalty = o.method == ComplementarityMethod::ExactPenalty;
  const auto& sched = penalty ? o.penalty_schedule : o.relaxation_schedule;
  if (sched.empty()) throw Error(ErrorCode::InvalidArgument, "settings.schedule is empty");
  for (double v : sched) positive("schedule", v);
  for (int i = 0; i < kWeightCount; ++i) nonNegative(std::string("weights.") + weightName(i), weightAt(o.weights, i));
  positive("friction", o.physics.friction);
  if (!o.physics.gravity.allFinite())
    throw Error(ErrorCode::InvalidArgument, "settings.gravity must be finite");
  if (!o.physics.offset.translation.allFinite() || !std::isfinite(o.physics.offset.yaw))
    throw Error(ErrorCode::InvalidArgument, "the cyclic offset must be finite");
  positive("orientation_limit_deg", o.orientation_limit_deg);
  positive("position_limit_m", o.position_limit_m);
  positive("free_orientation_limit_deg", o.free_orientation_limit_deg);
  positive("free_position_limit_m", o.free_position_limit_m);
  if (o.max_iterations < 1) refuse("max_iterations", ">= 1", o.max_iterations);
  nonNegative("max_seconds", o.max_seconds);
  if (!(o.tolerance > 0.0) || !(o.tolerance <= 1.0)) refuse("tolerance", "in (0, 1]", o.tolerance);
  nonNegative("unit_mass", o.unit_mass_kg);
  nonNegative("unit_length", o.unit_length_m);
  nonNegative("unit_time", o.unit_time_s);
  positive("foot_velocity_height_m", o.foot_velocity_height_m);
  nonNegative("min_foot_separation_m", o.min_foot_separation_m);
  nonNegative("min_hand_hip_separation_m", o.min_hand_hip_separation_m);
  if (o.min_foot_separation_m > 1.0) refuse("min_foot_separation_m", "in [0, 1]", o.min_foot_separation_m);
  if (o.min_hand_hip_separation_m > 1.0) refuse("min_hand_hip_separation_m", "in [0, 1]", o.min_hand_hip_separation_m);
  nonNegative("coarse_fps", o.coarse_fps);
  if (o.coarse_fps > 1000.0) refuse("coarse_fps", "in [0, 1000]", o.coarse_fps);
  if (o.fine_steps < 1) refuse("fine_steps", ">= 1", o.fine_steps);
}

}  // namespace poise
