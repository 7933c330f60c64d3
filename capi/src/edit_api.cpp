// Editing and transitions through the C API: poise_result_edit, poise_clip_transition and
// what they add to a result (poise_result_get_edit, poise_result_get_increment).
#include <cmath>
#include <cstddef>

#include "capi_objects.hpp"
#include "solve_settings.hpp"

using namespace poise;
using namespace poise::capi;

namespace {


[[noreturn]] void bad(const char* fn, const std::string& m) {
  throw Error(ErrorCode::InvalidArgument, std::string(fn) + ": " + m);
}

// The first 0.2 layouts.
constexpr size_t kEditDefV1 = sizeof(poise_edit_def);
constexpr size_t kTransitionDefV1 = sizeof(poise_transition_def);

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
  def->settings = settingsOf(o.solve);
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
    if (def && !readDef(def, d, kEditDefV1))
      return structSizeError(ctx, std::string(fn) + ": def", def->struct_size, kEditDefV1, sizeof d);
    const Result& start = *call.result;
    EditOptions o;
    // A cold increment (a new cycle length) runs the start's whole schedule; the def's
    // schedule is each warm increment's.
    o.solve = start.run.settings;
    o.solve.target_frames.clear();
    const SolveSettings& was = start.run.settings;
    applySettings(d.settings, o.solve);
    o.solve.penalty_schedule = was.penalty_schedule;
    o.solve.relaxation_schedule = was.relaxation_schedule;
    if (o.solve.method != was.method) bad(fn, "settings.method must be the start's (an edit continues its solve)");
    if (!(o.solve.physics.gravity - was.physics.gravity).isZero(1e-12))
      bad(fn, "settings.gravity must be the start's (slope_deg turns it)");
    o.solve.physics.gravity = was.physics.gravity;  // exactly the start's; friction is the def's
    const std::vector<double> increments = scheduleOf(d.settings);
    if (!increments.empty()) o.increment_schedule = increments;
    validateSettings(o.solve);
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
  def->settings = settingsOf(o.solve);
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
    if (def && !readDef(def, d, kTransitionDefV1))
      return structSizeError(ctx, std::string(fn) + ": def", def->struct_size, kTransitionDefV1, sizeof d);
    TransitionOptions o = transitionOptions();
    applySettings(d.settings, o.solve);
    validateSettings(o.solve);
    o.gap_frames = d.gap_frames;
    o.blend_steepness = d.blend_steepness;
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
