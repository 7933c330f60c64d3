// Validation by Bullet ragdoll playback (docs/ragdoll.md), and results read back from reports.
#include <cmath>
#include <cstddef>
#include <filesystem>

#include "capi_objects.hpp"
#include "poise/ragdoll.hpp"

using namespace poise;
using namespace poise::capi;

namespace {

constexpr size_t kValidateDefV1 = offsetof(poise_validate_def, controller);
constexpr size_t kValidationInfoV1 = offsetof(poise_validation_info, tracking_runs);

// The caller's def (NULL: defaults) as options, after both structs' sizes are checked; the
// ranges of substeps, cycles and the gains are checked by playRagdoll.
poise_status readOptions(Context* ctx, const char* fn, const poise_validate_def* def, const poise_validation_info* info,
                         RagdollOptions& o) {
  if (info && (info->struct_size < kValidationInfoV1 || info->struct_size > sizeof *info))
    return structSizeError(ctx, std::string(fn) + ": info", info->struct_size, kValidationInfoV1, sizeof *info);
  poise_validate_def d;
  poise_validate_def_default(&d);
  if (def && !readDef(def, d, kValidateDefV1))
    return structSizeError(ctx, std::string(fn) + ": def", def->struct_size, kValidateDefV1, sizeof d);
  if (d.self_collision != 0 && d.self_collision != 1)
    throw Error(ErrorCode::InvalidArgument, std::string(fn) + ": self_collision must be 0 or 1");
  if (d.solver_iterations < 1 || d.solver_iterations > 10000)
    throw Error(ErrorCode::InvalidArgument, std::string(fn) + ": solver_iterations must be 1..10000");
  if (d.controller != POISE_CONTROLLER_PD && d.controller != POISE_CONTROLLER_TRACKING)
    throw Error(ErrorCode::InvalidArgument, std::string(fn) + ": controller must be POISE_CONTROLLER_PD or _TRACKING");
  o.controller = d.controller == POISE_CONTROLLER_TRACKING ? RagdollController::Tracking : RagdollController::Pd;
  o.substeps = d.substeps;
  o.cycles = d.cycles;
  o.self_collision = d.self_collision != 0;
  o.solver_iterations = d.solver_iterations;
  o.pd_frequency_hz = d.pd_frequency_hz;
  o.pd_damping_ratio = d.pd_damping_ratio;
  return POISE_OK;
}

poise_ragdoll_run runInfo(const RagdollRun& r, bool played) {
  poise_ragdoll_run out{};
  out.played = played ? 1 : 0;
  out.fell_at_s = -1.0;
  if (!played) return out;
  out.feedforward = r.feedforward ? 1 : 0;
  out.frames = r.frames;
  out.fell = r.fell ? 1 : 0;
  out.fell_at_s = r.fell ? r.fell_at_s : -1.0;
  out.tracking_rms_mm = r.tracking_rms_mm;
  out.tracking_max_mm = r.tracking_max_mm;
  out.root_drift_m = r.root_drift_m;
  return out;
}

poise_status fillInfo(Context* ctx, const char* fn, const RagdollValidation& v, poise_validation_info* info) {
  if (!info) return POISE_OK;
  poise_validation_info f{};
  f.struct_size = sizeof f;
  f.runs[POISE_RAGDOLL_CLEANED_FF] = runInfo(v.cleaned_ff, v.has_cleaned);
  f.runs[POISE_RAGDOLL_CLEANED_PD] = runInfo(v.cleaned_pd, v.has_cleaned);
  f.runs[POISE_RAGDOLL_INPUT_PD] = runInfo(v.input_pd, true);
  f.tracking_runs[POISE_RAGDOLL_CLEANED_TRACKING - 3] = runInfo(v.cleaned_tracking, v.has_cleaned && v.has_tracking);
  f.tracking_runs[POISE_RAGDOLL_INPUT_TRACKING - 3] = runInfo(v.input_tracking, v.has_tracking);
  if (!writeInfo(f, info, kValidationInfoV1))
    return structSizeError(ctx, std::string(fn) + ": info", info->struct_size, kValidationInfoV1, sizeof f);
  return POISE_OK;
}

}  // namespace

POISE_API void poise_validate_def_default(poise_validate_def* def) {
  if (!def) return;
  const RagdollOptions o;
  *def = poise_validate_def{};
  def->struct_size = sizeof *def;
  def->substeps = o.substeps;
  def->cycles = o.cycles;
  def->self_collision = o.self_collision ? 1 : 0;
  def->solver_iterations = o.solver_iterations;
  def->pd_frequency_hz = o.pd_frequency_hz;
  def->pd_damping_ratio = o.pd_damping_ratio;
  def->controller = o.controller == RagdollController::Tracking ? POISE_CONTROLLER_TRACKING : POISE_CONTROLLER_PD;
}

POISE_API poise_status poise_result_validate(poise_result* handle, const poise_validate_def* def,
                                             poise_validation_info* info) {
  ResultCall call;
  if (poise_status s = openResult(handle, "poise_result_validate", call)) return s;
  Context* ctx = call.ctx.get();
  return guarded(ctx, "poise_result_validate", [&]() -> poise_status {
    RagdollOptions options;
    if (poise_status bad = readOptions(ctx, "poise_result_validate", def, info, options)) return bad;
    Result& r = *call.result;
    // Both or neither: a report that cannot be rebuilt leaves the earlier validation.
    Run validated = r.run;
    validateRun(validated, options);
    std::string report = reportJson(validated);
    const RagdollValidation& v = *validated.ragdoll;
    if (ctx)
      ctx->log(POISE_LOG_INFO, "ragdoll: cleaned with feedforward " + std::to_string(v.cleaned_ff.tracking_rms_mm) +
                                   " mm RMS, input " + std::to_string(v.input_pd.tracking_rms_mm) + " mm RMS");
    r.run = std::move(validated);
    r.report_json = std::move(report);
    return fillInfo(ctx, "poise_result_validate", *r.run.ragdoll, info);
  });
}

POISE_API poise_status poise_clip_validate(poise_clip* handle, const poise_validate_def* def,
                                           poise_validation_info* info) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_validate", call)) return s;
  Context* ctx = call.ctx.get();
  return guarded(ctx, "poise_clip_validate", [&]() -> poise_status {
    RagdollOptions options;
    if (poise_status bad = readOptions(ctx, "poise_clip_validate", def, info, options)) return bad;
    Clip& c = *call.clip;
    PhysicsSettings physics;  // the clip as it is: open, default gravity and friction
    c.ragdoll = validateInputOnRagdoll(c.retarget.rig, c.retarget.reference, physics, options);
    return fillInfo(ctx, "poise_clip_validate", *c.ragdoll, info);
  });
}

POISE_API poise_status poise_result_get_tracking_curve(const poise_result* handle, int32_t run, double* buffer,
                                                       size_t capacity, size_t* required) {
  ResultCall call;
  if (poise_status s = openResult(handle, "poise_result_get_tracking_curve", call)) return s;
  Context* ctx = call.ctx.get();
  return guarded(ctx, "poise_result_get_tracking_curve", [&]() -> poise_status {
    const Run& r = call.result->run;
    if (!r.ragdoll)
      return fail(ctx, POISE_ERROR_INVALID_ARGUMENT,
                  "poise_result_get_tracking_curve: the result was not validated (poise_result_validate)");
    if (run < POISE_RAGDOLL_CLEANED_FF || run > POISE_RAGDOLL_INPUT_TRACKING)
      return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, "poise_result_get_tracking_curve: unknown run " + std::to_string(run));
    if (run >= POISE_RAGDOLL_CLEANED_TRACKING && !r.ragdoll->has_tracking)
      return fail(ctx, POISE_ERROR_INVALID_ARGUMENT,
                  "poise_result_get_tracking_curve: the validation did not use POISE_CONTROLLER_TRACKING");
    const RagdollRun& which = run == POISE_RAGDOLL_CLEANED_FF         ? r.ragdoll->cleaned_ff
                              : run == POISE_RAGDOLL_CLEANED_PD       ? r.ragdoll->cleaned_pd
                              : run == POISE_RAGDOLL_INPUT_PD         ? r.ragdoll->input_pd
                              : run == POISE_RAGDOLL_CLEANED_TRACKING ? r.ragdoll->cleaned_tracking
                                                                      : r.ragdoll->input_tracking;
    const size_t n = which.error_mm.size();
    if (required) *required = n;
    if (!buffer) {
      if (!required) return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, "poise_result_get_tracking_curve: buffer and required are NULL");
      return POISE_OK;
    }
    if (capacity < n)
      return fail(ctx, POISE_ERROR_BUFFER_TOO_SMALL, "poise_result_get_tracking_curve: buffer holds " +
                                                         std::to_string(capacity) + " doubles, " + std::to_string(n) +
                                                         " needed");
    std::copy(which.error_mm.begin(), which.error_mm.end(), buffer);
    return POISE_OK;
  });
}

POISE_API poise_status poise_result_load_report(poise_context* handle, const char* path, poise_result** out) {
  if (out) *out = nullptr;
  std::shared_ptr<Context> ctx;
  if (poise_status s = openContext(handle, "poise_result_load_report", ctx)) return s;
  return guarded(ctx.get(), "poise_result_load_report", [&]() -> poise_status {
    if (!out) return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_load_report: out is NULL");
    if (!path || !*path) return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_load_report: path is NULL or empty");
    auto result = std::make_shared<Result>();
    result->run = runFromReport(path);
    result->inputs.add(path);
    result->inputs.add(result->run.source.path);
    result->report_json = reportJson(result->run);
    result->context = ctx->id;
    result->id = HandleRegistry::instance().add(HandleKind::Result, result, ctx->id);
    *out = reinterpret_cast<poise_result*>(result->id);
    return POISE_OK;
  });
}
