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
    o.solve = start.options;
    o.solve.target_frames.clear();
    applyEditTerms(d, o.solve, fn);
    o.target.slope_deg = d.slope_deg;
    o.target.heading_deg = d.heading_deg;
    o.target.stride_m = d.stride_m;
    o.target.frames = d.frames;
    validateEditParameters(o.target);  // throws InvalidArgument with the reason
    o.slope_step_deg = d.slope_step_deg;
    o.heading_step_deg = d.heading_step_deg;
    o.stride_step_m = d.stride_step_m;
    o.frames_step = d.frames_step;
    for (double v : {d.slope_step_deg, d.heading_step_deg, d.stride_step_m})
      if (!(v > 0.0) || !std::isfinite(v)) bad(fn, "increment sizes must be positive");
    if (d.frames_step < 1) bad(fn, "frames_step must be at least 1");
    if (d.schedule_count > 0) o.increment_schedule = scheduleFrom(d.schedule_count, d.schedule, fn);
    // The parameters are checked first, then the start.
    if (!start.edit_base || !start.cleanup.physics.cyclic)
      return fail(ctx, POISE_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": the start result is not cyclic (clean the clip with cyclic = 1 first)");
    if (!start.cleanup.solved())
      return fail(ctx, POISE_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": the start result is not solved (" + solveStatusName(start.cleanup.status) + ")");
    if (ctx) ctx->log(POISE_LOG_INFO, std::string(fn) + ": started");
    ProgressRelay progress(d.progress, d.progress_user_data);
    EditResult e = editCycle(start.rig, *start.edit_base, start.cleanup, start.edit_params, o, progress.callback());
    progress.finish(e.result);

    auto result = std::make_shared<Result>();
    result->kind = POISE_RESULT_EDIT;
    result->cleanup = std::move(e.result);
    result->options = o.solve;
    result->rig = start.rig;
    result->context = start.context;
    result->clip = start.clip;
    result->first_frame = start.first_frame;
    result->edit_base = start.edit_base;
    result->edit_params = e.params;
    result->edit_base_params = e.base;
    result->increments = start.increments;  // the whole path from the cleanup
    result->increments.insert(result->increments.end(), e.increments.begin(), e.increments.end());
    result->source_path = start.source_path;
    result->inputs = start.inputs;
    result->animation = start.animation;
    result->bone_map = start.bone_map;
    result->unit_name = start.unit_name;
    result->unit_scale = start.unit_scale;
    result->ground_offset_m = start.ground_offset_m;
    result->retarget_rms_mm = start.retarget_rms_mm;
    EditSection section;
    section.kind = "edit";
    section.params = e.params;
    if (section.params.stride_m <= 0.0) section.params.stride_m = e.base.stride_m;
    if (section.params.frames <= 0) section.params.frames = e.base.frames;
    section.base = e.base;
    section.increments = result->increments;
    completeResult(*result, &section);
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
    const LinkTrajectory frames_a = cutRange(a->retarget.reference, d.a_start, d.a_end, fn);
    LinkTrajectory frames_b;
    const Rig* rig_b = nullptr;
    InputFiles inputs_b;
    if (d.b_result) {
      auto r = findHandle<Result>(d.b_result, HandleKind::Result);
      if (!r) return fail(ctx, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": def->b_result is not a live result");
      frames_b = r->cleanup.solution.trajectory;
      // Back on the clip's ground, where A's frames are.
      frames_b.raise(-r->cleanup.ground_shift_m);
      rig_b = &r->rig;
      inputs_b = r->inputs;
    } else {
      if (!b_handle) return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": clip B is NULL and no b_result");
      auto b = findHandle<Clip>(b_handle, HandleKind::Clip);
      if (!b) return fail(ctx, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": B is not a live clip handle");
      frames_b = cutRange(b->retarget.reference, d.b_start, d.b_end, fn);
      rig_b = &b->retarget.rig;
      inputs_b = b->inputs;
    }
    // The transition is solved on A's rig. Two animations of one file share the skeleton's
    // rest pose but not quite the rig: each foot's sole is measured in its own animation's
    // stance (RobotExpressive's Idle and Walking differ so). B's link trajectories are world
    // poses that fit A's rig as well, so small differences are accepted (and logged); other
    // characters are refused.
    const Rig& rig = a->retarget.rig;
    bool same = std::abs(rig_b->total_mass - rig.total_mass) < 1e-6 && rig_b->links.size() == rig.links.size();
    double max_com_shift = 0.0, max_mass_change = 0.0;
    for (size_t l = 0; same && l < rig.links.size(); ++l) {
      max_mass_change = std::max(max_mass_change, std::abs(rig_b->links[l].mass - rig.links[l].mass));
      max_com_shift = std::max(max_com_shift, (rig_b->links[l].rest_com - rig.links[l].rest_com).norm());
    }
    same = same && max_mass_change <= 0.01 * rig.total_mass && max_com_shift <= 0.02 * rig.height;
    if (!same)
      return fail(ctx, POISE_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": A and B have different rigs (use two animations or ranges of one file)");
    if (ctx && (max_mass_change > 1e-6 || max_com_shift > 1e-4))
      ctx->log(POISE_LOG_WARNING, std::string(fn) + ": B's rig differs slightly from A's (link COM up to " +
                                      std::to_string(max_com_shift * 1000.0) + " mm, mass up to " +
                                      std::to_string(max_mass_change) + " kg); solving on A's rig");
    if (ctx) ctx->log(POISE_LOG_INFO, std::string(fn) + ": started");
    auto result = std::make_shared<Result>();
    result->kind = POISE_RESULT_TRANSITION;
    ProgressRelay progress(d.progress, d.progress_user_data);
    result->cleanup = transition(rig, frames_a, frames_b, o, progress.callback());
    progress.finish(result->cleanup);
    result->options = o.solve;
    result->rig = rig;
    result->context = a->context;
    result->clip = a->id;
    result->first_frame = d.a_end > d.a_start ? static_cast<int>(std::lround(d.a_start / a->retarget.reference.dt())) : 0;
    result->gap_frames = o.gap_frames;
    setSource(*result, *a);
    result->inputs.add(inputs_b);
    result->ground_offset_m = a->retarget.ground_offset + result->cleanup.ground_shift_m;
    EditSection section;
    section.kind = "transition";
    section.gap_frames = o.gap_frames;
    section.frames_a = frames_a.frames();
    section.frames_b = frames_b.frames();
    completeResult(*result, &section);
    return registerResult(result, ctx, fn, out);
  });
}

POISE_API poise_status poise_result_get_edit(const poise_result* handle, poise_edit_info* info) {
  static const char* fn = "poise_result_get_edit";
  ResultCall call;
  if (poise_status s = openResult(handle, fn, call)) return s;
  return guarded(call.ctx.get(), fn, [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": info is NULL");
    const Result& r = *call.result;
    poise_edit_info f{};
    f.struct_size = sizeof f;
    f.kind = r.kind;
    f.frame_count = r.cleanup.solution.trajectory.frames();
    f.increment_count = static_cast<int32_t>(r.increments.size());
    f.base_frames = r.edit_base_params.frames;
    f.gap_frames = r.gap_frames;
    f.contact_frames = r.feet.contact_frames;
    f.slope_deg = r.edit_params.slope_deg;
    f.heading_deg = r.edit_params.heading_deg;
    f.stride_m = r.edit_params.stride_m > 0.0 ? r.edit_params.stride_m : r.edit_base_params.stride_m;
    f.base_stride_m = r.edit_base_params.stride_m;
    f.foot_sliding_mm = r.feet.sliding_mm_per_contact_frame;
    f.foot_sliding_max_mm = r.feet.sliding_max_mm;
    f.foot_clearance_mm = r.feet.clearance_min_mm;
    for (int i = 0; i < 3; ++i) f.gravity[i] = r.cleanup.physics.gravity[i];
    f.stance_foot_frames = r.feet.stance_foot_frames;
    f.single_corner_frames = r.feet.single_corner_frames;
    f.max_corner_share_mean = r.feet.max_corner_share_mean;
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
    const auto& incs = call.result->increments;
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
