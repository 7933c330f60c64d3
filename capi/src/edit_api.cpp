// Editing and transitions through the C API: poise_result_edit, poise_clip_transition and
// what they add to a result (poise_result_get_edit, poise_result_get_increment).
#include <cmath>
#include <cstddef>

#include "capi_objects.hpp"

using namespace poise;
using namespace poise::capi;

namespace {


[[noreturn]] void bad(const char* fn, const std::string& m) {
  throw Error(ErrorCode::InvalidArgument, std::string(fn) + ": " + m);
}

bool nonNegative(double v) { return v >= 0.0 && std::isfinite(v); }

// The extra weights, separations and H shared by both defs.
template <class Def>
void applyEditTerms(const Def& d, CleanupOptions& o, const char* fn) {
  for (double v : d.edit_weights)
    if (!nonNegative(v)) bad(fn, "edit_weights must be finite and >= 0");
  o.weights.com_over_feet = d.edit_weights[POISE_EDIT_WEIGHT_COM_OVER_FEET];
  o.weights.knee_direction = d.edit_weights[POISE_EDIT_WEIGHT_KNEE_DIRECTION];
  o.weights.foot_ground_velocity = d.edit_weights[POISE_EDIT_WEIGHT_FOOT_GROUND_VELOCITY];
  if (!nonNegative(d.foot_load_spread)) bad(fn, "foot_load_spread must be finite and >= 0");
  o.weights.foot_load_spread = d.foot_load_spread;
  if (!(d.foot_velocity_height_m > 0.0) || !std::isfinite(d.foot_velocity_height_m))
    bad(fn, "foot_velocity_height_m must be positive");
  o.foot_velocity_height_m = d.foot_velocity_height_m;
  if (!nonNegative(d.min_foot_separation_m) || !nonNegative(d.min_hand_hip_separation_m) ||
      d.min_foot_separation_m > 1.0 || d.min_hand_hip_separation_m > 1.0)
    bad(fn, "separations must be in [0, 1] m");
  o.min_foot_separation_m = d.min_foot_separation_m;
  o.min_hand_hip_separation_m = d.min_hand_hip_separation_m;
  if (!nonNegative(d.max_seconds)) bad(fn, "max_seconds must be >= 0");
  o.max_seconds = d.max_seconds;
  if (d.max_iterations < 0) bad(fn, "max_iterations must be >= 0");
  if (d.max_iterations > 0) o.max_iterations = d.max_iterations;
}

std::vector<double> scheduleFrom(int32_t count, const double* values, const char* fn) {
  if (count < 0 || count > POISE_MAX_SCHEDULE) bad(fn, "schedule_count out of range");
  std::vector<double> s(values, values + count);
  for (double v : s)
    if (!(v > 0.0) || !std::isfinite(v)) bad(fn, "schedule values must be positive");
  return s;
}

}  // namespace

extern "C" {

POISE_API void poise_edit_def_default(poise_edit_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  const EditOptions o;
  def->struct_size = sizeof *def;
  def->slope_step_deg = o.slope_step_deg;
  def->heading_step_deg = o.heading_step_deg;
  def->stride_step_m = o.stride_step_m;
  def->frames_step = o.frames_step;
  def->edit_weights[POISE_EDIT_WEIGHT_COM_OVER_FEET] = o.solve.weights.com_over_feet;
  def->edit_weights[POISE_EDIT_WEIGHT_KNEE_DIRECTION] = o.solve.weights.knee_direction;
  def->edit_weights[POISE_EDIT_WEIGHT_FOOT_GROUND_VELOCITY] = o.solve.weights.foot_ground_velocity;
  def->foot_velocity_height_m = o.solve.foot_velocity_height_m;
  def->foot_load_spread = o.solve.weights.foot_load_spread;
}

POISE_API poise_status poise_result_edit(const poise_result* start_handle, const poise_edit_def* def,
                                         poise_result** out) {
  static const char* fn = "poise_result_edit";
  if (out) *out = nullptr;
  ResultCall call;
  if (poise_status s = openResult(start_handle, fn, call)) return s;
  Context* ctx = call.ctx.get();
  return guarded(ctx, fn, [&]() -> poise_status {
    if (!out) return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": out is NULL");
    poise_edit_def d;
    poise_edit_def_default(&d);
    if (def && !readDef(def, d, offsetof(poise_edit_def, foot_load_spread)))
      return structSizeError(ctx, std::string(fn) + ": def", def->struct_size, offsetof(poise_edit_def, foot_load_spread), sizeof d);
    const Result& start = *call.result;
    EditOptions o;
    o.solve = start.run.settings;
    o.solve.target_frames.clear();
    applyEditTerms(d, o.solve, fn);
    o.target.slope_deg = d.slope_deg;
    o.target.heading_deg = d.heading_deg;
    o.target.stride_m = d.stride_m;
    o.target.frames = d.frames;
    o.slope_step_deg = d.slope_step_deg;
    o.heading_step_deg = d.heading_step_deg;
    o.stride_step_m = d.stride_step_m;
    o.frames_step = d.frames_step;
    for (double v : {d.slope_step_deg, d.heading_step_deg, d.stride_step_m})
      if (!(v > 0.0) || !std::isfinite(v)) bad(fn, "increment sizes must be positive");
    if (d.frames_step < 1) bad(fn, "frames_step must be at least 1");
    if (d.schedule_count > 0) o.increment_schedule = scheduleFrom(d.schedule_count, d.schedule, fn);
    if (ctx) ctx->log(POISE_LOG_INFO, std::string(fn) + ": started");
    ProgressRelay progress(d.progress, d.progress_user_data);
    auto result = std::make_shared<Result>();
    result->run = runEdit(start.run, o, progress.callback());
    progress.finish(result->run.solve);
    result->context = start.context;
    result->clip = start.clip;  // no source: an edited cycle is re-timed, the page draws the rig
    result->inputs = start.inputs;
    return registerResult(result, ctx, fn, out);
  });
}

POISE_API void poise_transition_def_default(poise_transition_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  const TransitionOptions o = transitionOptions();
  def->struct_size = sizeof *def;
  def->gap_frames = o.gap_frames;
  def->blend_steepness = o.blend_steepness;
  def->edit_weights[POISE_EDIT_WEIGHT_COM_OVER_FEET] = o.solve.weights.com_over_feet;
  def->edit_weights[POISE_EDIT_WEIGHT_KNEE_DIRECTION] = o.solve.weights.knee_direction;
  def->edit_weights[POISE_EDIT_WEIGHT_FOOT_GROUND_VELOCITY] = o.solve.weights.foot_ground_velocity;
  def->foot_velocity_height_m = o.solve.foot_velocity_height_m;
  def->min_foot_separation_m = o.solve.min_foot_separation_m;
  def->min_hand_hip_separation_m = o.solve.min_hand_hip_separation_m;
  def->max_iterations = o.solve.max_iterations;
  def->foot_load_spread = o.solve.weights.foot_load_spread;
  def->gap_angular_velocity = o.solve.weights.gap_angular_velocity;
}

POISE_API poise_status poise_clip_transition(poise_clip* a_handle, const poise_clip* b_handle,
                                             const poise_transition_def* def, poise_result** out) {
  static const char* fn = "poise_clip_transition";
  if (out) *out = nullptr;
  if (!a_handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": clip A is NULL");
  auto a = findHandle<Clip>(a_handle, HandleKind::Clip);
  if (!a) return fail(ownerContext(a_handle).get(), POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": A is not a live clip handle");
  auto ctx_ptr = findHandle<Context>(reinterpret_cast<const void*>(a->context), HandleKind::Context);
  Context* ctx = ctx_ptr.get();
  return guarded(ctx, fn, [&]() -> poise_status {
    if (!out) return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": out is NULL");
    poise_transition_def d;
    poise_transition_def_default(&d);
    if (def && !readDef(def, d, offsetof(poise_transition_def, foot_load_spread)))
      return structSizeError(ctx, std::string(fn) + ": def", def->struct_size, offsetof(poise_transition_def, foot_load_spread), sizeof d);
    TransitionOptions o = transitionOptions();
    applyEditTerms(d, o.solve, fn);
    if (!nonNegative(d.gap_angular_velocity)) bad(fn, "gap_angular_velocity must be finite and >= 0");
    o.solve.weights.gap_angular_velocity = d.gap_angular_velocity;
    o.gap_frames = d.gap_frames;
    o.blend_steepness = d.blend_steepness;
    if (d.schedule_count > 0) o.solve.penalty_schedule = scheduleFrom(d.schedule_count, d.schedule, fn);
    TransitionPart part_a{&a->retarget.rig, framesInRange(a->retarget.reference, {d.a_start, d.a_end}, fn)};
    TransitionPart part_b;
    InputFiles inputs_b;
    if (d.b_result) {
      auto r = findHandle<Result>(d.b_result, HandleKind::Result);
      if (!r) return fail(ctx, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": def->b_result is not a live result");
      part_b.rig = &r->run.rig;
      part_b.frames = r->run.solve.solution.trajectory;
      // Back on the clip's ground, where A's frames are.
      part_b.frames.raise(-r->run.solve.ground_shift_m);
      inputs_b = r->inputs;
    } else {
      if (!b_handle) return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": clip B is NULL and no b_result");
      auto b = findHandle<Clip>(b_handle, HandleKind::Clip);
      if (!b) return fail(ctx, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": B is not a live clip handle");
      part_b.rig = &b->retarget.rig;
      part_b.frames = framesInRange(b->retarget.reference, {d.b_start, d.b_end}, fn);
      inputs_b = b->inputs;
    }
    if (ctx) ctx->log(POISE_LOG_INFO, std::string(fn) + ": started");
    ProgressRelay progress(d.progress, d.progress_user_data);
    auto result = std::make_shared<Result>();
    result->run = runTransition(part_a, part_b, firstFrameOf(a->retarget.reference, {d.a_start, d.a_end}),
                                runSourceOf(*a), o, progress.callback());
    progress.finish(result->run.solve);
    result->context = a->context;
    result->clip = a->id;  // no source: the page draws the rig through the gap
    result->inputs = a->inputs;
    result->inputs.add(inputs_b);
    return registerResult(result, ctx, fn, out);
  });
}

POISE_API poise_status poise_result_get_edit(const poise_result* handle, poise_edit_info* info) {
  static const char* fn = "poise_result_get_edit";
  ResultCall call;
  if (poise_status s = openResult(handle, fn, call)) return s;
  return guarded(call.ctx.get(), fn, [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": info is NULL");
    const Run& r = call.result->run;
    poise_edit_info f{};
    f.struct_size = sizeof f;
    f.kind = resultKind(r.kind);
    f.frame_count = r.solve.solution.trajectory.frames();
    f.increment_count = static_cast<int32_t>(r.increments.size());
    f.base_frames = r.edit_base_params.frames;
    f.gap_frames = r.gap_frames;
    f.contact_frames = r.checks.feet.contact_frames;
    f.slope_deg = r.edit_params.slope_deg;
    f.heading_deg = r.edit_params.heading_deg;
    f.stride_m = r.edit_params.stride_m > 0.0 ? r.edit_params.stride_m : r.edit_base_params.stride_m;
    f.base_stride_m = r.edit_base_params.stride_m;
    f.foot_sliding_mm = r.checks.feet.sliding_mm_per_contact_frame;
    f.foot_sliding_max_mm = r.checks.feet.sliding_max_mm;
    f.foot_clearance_mm = r.checks.feet.clearance_min_mm;
    for (int i = 0; i < 3; ++i) f.gravity[i] = r.solve.physics.gravity[i];
    f.stance_foot_frames = r.checks.feet.stance_foot_frames;
    f.single_corner_frames = r.checks.feet.single_corner_frames;
    f.max_corner_share_mean = r.checks.feet.max_corner_share_mean;
    if (!writeInfo(f, info, offsetof(poise_edit_info, stance_foot_frames)))
      return structSizeError(call.ctx.get(), std::string(fn) + ": info", info->struct_size, offsetof(poise_edit_info, stance_foot_frames), sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_result_get_increment(const poise_result* handle, int32_t index,
                                                  poise_edit_increment* info) {
  static const char* fn = "poise_result_get_increment";
  ResultCall call;
  if (poise_status s = openResult(handle, fn, call)) return s;
  return guarded(call.ctx.get(), fn, [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": info is NULL");
    const auto& incs = call.result->run.increments;
    if (index < 0 || index >= static_cast<int32_t>(incs.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE,
                  std::string(fn) + ": increment " + std::to_string(index) + " is not in [0, " +
                      std::to_string(incs.size()) + ")");
    const EditIncrement& i = incs[index];
    poise_edit_increment f{};
    f.struct_size = sizeof f;
    f.frames = i.params.frames;
    f.iterations = i.iterations;
    f.retried = i.retried ? 1 : 0;
    f.slope_deg = i.params.slope_deg;
    f.heading_deg = i.params.heading_deg;
    f.stride_m = i.params.stride_m;
    f.seconds = i.seconds;
    f.objective = i.objective;
    copyString(f.status, sizeof f.status, solveStatusName(i.status));
    if (!writeInfo(f, info, sizeof f))
      return structSizeError(call.ctx.get(), std::string(fn) + ": info", info->struct_size, sizeof f, sizeof f);
    return POISE_OK;
  });
}

}  // extern "C"
