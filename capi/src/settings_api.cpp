// poise_solve_settings: the one settings struct of cleanup, edit and transition, translated
// to and from the core's; the values are checked by the core (validateSettings).
#include "capi_objects.hpp"
#include "solve_settings.hpp"

using namespace poise;
using namespace poise::capi;

static_assert(POISE_WEIGHT_COUNT == kWeightCount, "poise.h's weights are the core's list");
static_assert(POISE_WEIGHT_COUNT <= POISE_MAX_WEIGHTS, "the weights fit poise_solve_settings.weights");

namespace poise::capi {

poise_solve_settings settingsOf(const SolveSettings& o) {
  poise_solve_settings s{};
  s.method = o.method == ComplementarityMethod::ExactPenalty ? POISE_METHOD_PENALTY : POISE_METHOD_RELAXATION;
  s.scaling = o.scaling ? 1 : 0;
  s.max_iterations = o.max_iterations;
  for (int i = 0; i < POISE_WEIGHT_COUNT; ++i) s.weights[i] = weightAt(o.weights, i);
  s.friction = o.physics.friction;
  for (int i = 0; i < 3; ++i) s.gravity[i] = o.physics.gravity[i];
  s.orientation_limit_deg = o.orientation_limit_deg;
  s.position_limit_m = o.position_limit_m;
  s.max_seconds = o.max_seconds;
  s.tolerance = o.tolerance;
  s.unit_mass = o.unit_mass_kg;
  s.unit_length = o.unit_length_m;
  s.unit_time = o.unit_time_s;
  s.foot_velocity_height_m = o.foot_velocity_height_m;
  s.min_foot_separation_m = o.min_foot_separation_m;
  s.min_hand_hip_separation_m = o.min_hand_hip_separation_m;
  return s;
}

std::vector<double> scheduleOf(const poise_solve_settings& s) {
  if (s.schedule_count < 0 || s.schedule_count > POISE_MAX_SCHEDULE)
    throw Error(ErrorCode::InvalidArgument, "settings.schedule_count must be in [0, " +
                                                std::to_string(POISE_MAX_SCHEDULE) + "]");
  return std::vector<double>(s.schedule, s.schedule + s.schedule_count);
}

void applySettings(const poise_solve_settings& s, SolveSettings& o) {
  if (s.method != POISE_METHOD_PENALTY && s.method != POISE_METHOD_RELAXATION)
    throw Error(ErrorCode::InvalidArgument, "settings.method is not a POISE_METHOD_*");
  if (s.scaling != 0 && s.scaling != 1) throw Error(ErrorCode::InvalidArgument, "settings.scaling must be 0 or 1");
  o.method = s.method == POISE_METHOD_PENALTY ? ComplementarityMethod::ExactPenalty : ComplementarityMethod::Relaxation;
  const std::vector<double> schedule = scheduleOf(s);
  if (!schedule.empty())
    (o.method == ComplementarityMethod::ExactPenalty ? o.penalty_schedule : o.relaxation_schedule) = schedule;
  o.scaling = s.scaling != 0;
  o.max_iterations = s.max_iterations;
  for (int i = 0; i < POISE_WEIGHT_COUNT; ++i) weightAt(o.weights, i) = s.weights[i];
  // A weight this version does not know would be silently dropped: refused instead.
  for (int i = POISE_WEIGHT_COUNT; i < POISE_MAX_WEIGHTS; ++i)
    if (s.weights[i] != 0.0)
      throw Error(ErrorCode::InvalidArgument, "settings.weights[" + std::to_string(i) +
                                                  "] is not a weight of this version (POISE_WEIGHT_COUNT is " +
                                                  std::to_string(POISE_WEIGHT_COUNT) + "); leave it 0");
  o.physics.friction = s.friction;
  o.physics.gravity = Eigen::Vector3d(s.gravity[0], s.gravity[1], s.gravity[2]);
  o.orientation_limit_deg = s.orientation_limit_deg;
  o.position_limit_m = s.position_limit_m;
  o.max_seconds = s.max_seconds;
  o.tolerance = s.tolerance;
  o.unit_mass_kg = s.unit_mass;
  o.unit_length_m = s.unit_length;
  o.unit_time_s = s.unit_time;
  o.foot_velocity_height_m = s.foot_velocity_height_m;
  o.min_foot_separation_m = s.min_foot_separation_m;
  o.min_hand_hip_separation_m = s.min_hand_hip_separation_m;
}

}  // namespace poise::capi

extern "C" {

POISE_API void poise_solve_settings_default(poise_solve_settings* settings) {
  if (settings) *settings = settingsOf(SolveSettings{});
}

POISE_API const char* poise_weight_name(int32_t index) { return weightName(index); }

POISE_API poise_status poise_result_get_settings(const poise_result* handle, poise_solve_settings* settings) {
  ResultCall call;
  if (poise_status s = openResult(handle, "poise_result_get_settings", call)) return s;
  return guarded(call.ctx.get(), "poise_result_get_settings", [&]() -> poise_status {
    if (!settings)
      return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_get_settings: settings is NULL");
    const SolveSettings& o = call.result->run.settings;
    *settings = settingsOf(o);
    const auto& schedule = o.method == ComplementarityMethod::ExactPenalty ? o.penalty_schedule : o.relaxation_schedule;
    settings->schedule_count = static_cast<int32_t>(std::min<size_t>(schedule.size(), POISE_MAX_SCHEDULE));
    for (int32_t i = 0; i < settings->schedule_count; ++i) settings->schedule[i] = schedule[i];
    return POISE_OK;
  });
}

}  // extern "C"
