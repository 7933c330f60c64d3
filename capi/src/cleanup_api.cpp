// Cleanup: the optimizer and the independent validation behind one call, and read access to
// the result.
#include <cmath>
#include <cstddef>
#include <cstdio>

#include "capi_objects.hpp"
#include "solve_settings.hpp"
#include "poise/report.hpp"

using namespace poise;
using namespace poise::capi;

namespace {

// The first 0.2 layouts: struct sizes below these are refused.
constexpr size_t kCleanupDefV1 = offsetof(poise_cleanup_def, in_place);
constexpr size_t kResultInfoV1 = offsetof(poise_result_info, input_hand_of_god_torque_max_bwm);
constexpr size_t kSolverStepV1 = offsetof(poise_solver_step, factorizations);

// MUMPS's figures into poise_result_info or poise_solver_step: -1 and zeros when not counted.
template <class Info>
void putLinearSolverWork(Info& f, const LinearSolverWork& w) {
  const bool c = w.counted();
  f.factorizations = c ? w.factorizations : -1;
  f.max_front_size = c ? w.max_front_size : 0;
  f.factorization_seconds = c ? w.factorization_seconds : 0.0;
  f.factorization_flops = c ? w.factorization_flops : 0.0;
  f.factor_entries = c ? static_cast<double>(w.factor_entries) : 0.0;
}

// The C def as the core's settings; the core checks the values.
SolveSettings optionsFrom(const poise_cleanup_def& d) {
  auto bad = [](const std::string& m) { throw Error(ErrorCode::InvalidArgument, "poise_clip_clean: " + m); };
  SolveSettings o;
  applySettings(d.settings, o);
  if (d.cyclic != 0 && d.cyclic != 1) bad("cyclic must be 0 or 1");
  if (d.offset_from_reference != 0 && d.offset_from_reference != 1) bad("offset_from_reference must be 0 or 1");
  if (d.keep_ground != 0 && d.keep_ground != 1) bad("keep_ground must be 0 or 1");
  o.physics.cyclic = d.cyclic != 0;
  o.offset_from_reference = d.offset_from_reference != 0;
  o.ground_from_frames = d.keep_ground == 0;
  o.physics.offset.yaw = d.cyclic_yaw;
  o.physics.offset.translation = Eigen::Vector3d(d.cyclic_translation[0], 0.0, d.cyclic_translation[2]);
  o.coarse_fps = d.coarse_fps;
  validateSettings(o);
  return o;
}

InPlaceOptions inPlaceFrom(const poise_cleanup_def& d) {
  auto bad = [](const std::string& m) { throw Error(ErrorCode::InvalidArgument, "poise_clip_clean: " + m); };
  if (d.in_place != POISE_IN_PLACE_AUTO && d.in_place != POISE_IN_PLACE_YES && d.in_place != POISE_IN_PLACE_NO)
    bad("in_place must be POISE_IN_PLACE_AUTO, _YES or _NO");
  if (d.keep_travel != 0 && d.keep_travel != 1) bad("keep_travel must be 0 or 1");
  InPlaceOptions o;
  o.mode = d.in_place == POISE_IN_PLACE_YES ? InPlaceMode::Yes : d.in_place == POISE_IN_PLACE_NO ? InPlaceMode::No
                                                                                               : InPlaceMode::Auto;
  o.keep_travel = d.keep_travel != 0;
  return o;
}

int32_t inPlaceModeCode(InPlaceMode m) {
  return m == InPlaceMode::Yes ? POISE_IN_PLACE_YES : m == InPlaceMode::No ? POISE_IN_PLACE_NO : POISE_IN_PLACE_AUTO;
}

void put(double* dst, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) dst[i] = v[i];
}

}  // namespace

namespace poise::capi {

CleanupJobDef cleanupJobDef(const poise_cleanup_def& def) {
  return {optionsFrom(def), inPlaceFrom(def), TimeRange{def.range_start, def.range_end}};
}

RunSource runSourceOf(const Clip& clip) {
  RunSource s;
  s.path = clip.source.source_path;
  s.animation = clip.source.animation_name;
  s.bone_map = clip.retarget.map.name;
  s.unit_name = clip.source.unit_name;
  s.unit_scale = clip.source.unit_scale;
  s.ground_offset_m = clip.retarget.ground_offset;
  s.retarget_rms_mm = clip.retarget.quality.rms_mm;
  s.warnings = clip.retarget.warnings;
  s.mass_from_stature = clip.retarget.mass_from_stature;
  return s;
}

int32_t resultKind(RunKind kind) {
  switch (kind) {
    case RunKind::Edit: return POISE_RESULT_EDIT;
    case RunKind::Transition: return POISE_RESULT_TRANSITION;
    case RunKind::Cleanup: break;
  }
  return POISE_RESULT_CLEANUP;
}

poise_status registerResult(const std::shared_ptr<Result>& result, Context* ctx, const char* fn, poise_result** out) {
  if (ctx)
    for (const std::string& w : result->run.warnings) ctx->log(POISE_LOG_WARNING, std::string(fn) + ": " + w);
  result->report_json = reportJson(result->run);
  result->id = HandleRegistry::instance().add(HandleKind::Result, result, result->context);
  *out = reinterpret_cast<poise_result*>(result->id);
  const CleanupResult& res = result->run.solve;
  if (res.solved()) return POISE_OK;
  const poise_status s = res.status == SolveStatus::Cancelled ? POISE_ERROR_CANCELLED : POISE_ERROR_SOLVER_FAILED;
  return fail(ctx, s, std::string(fn) + ": " + solveStatusName(res.status) + ": " + res.message);
}

}  // namespace poise::capi

namespace {
template <class Fill>
poise_status copyOut(const poise_result* handle, const char* fn, double* buffer, size_t capacity, size_t* required,
                     size_t per_frame, Fill fill) {
  ResultCall call;
  if (poise_status s = openResult(handle, fn, call)) return s;
  return guarded(call.ctx.get(), fn, [&]() -> poise_status {
    const Result& r = *call.result;
    const int frames = r.run.solve.solution.trajectory.frames();
    const size_t need = static_cast<size_t>(frames) * per_frame;
    if (required) *required = need;
    if (!buffer) return POISE_OK;
    if (capacity < need)
      return fail(call.ctx.get(), POISE_ERROR_BUFFER_TOO_SMALL,
                  std::string(fn) + ": capacity " + std::to_string(capacity) + " < " + std::to_string(need));
    for (int t = 0; t < frames; ++t) fill(r, t, buffer + t * per_frame);
    return POISE_OK;
  });
}
}  // namespace

extern "C" {

POISE_API void poise_cleanup_def_default(poise_cleanup_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->offset_from_reference = 1;
  poise_solve_settings_default(&def->settings);
  def->coarse_fps = SolveSettings{}.coarse_fps;
}

POISE_API poise_status poise_clip_clean(poise_clip* handle, const poise_cleanup_def* def, poise_result** out) {
  if (out) *out = nullptr;
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, "poise_clip_clean: clip is NULL");
  auto clip = findHandle<Clip>(handle, HandleKind::Clip);
  if (!clip) return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, "poise_clip_clean: not a live clip handle");
  auto ctx = findHandle<Context>(reinterpret_cast<const void*>(clip->context), HandleKind::Context);
  return guarded(ctx.get(), "poise_clip_clean", [&]() -> poise_status {
    if (!out) return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_clean: out is NULL");
    poise_cleanup_def d;
    poise_cleanup_def_default(&d);
    if (def && !readDef(def, d, kCleanupDefV1))
      return structSizeError(ctx.get(), "poise_clip_clean: def", def->struct_size, kCleanupDefV1, sizeof d);
    const SolveSettings options = optionsFrom(d);
    const InPlaceOptions in_place = inPlaceFrom(d);
    ProgressRelay progress(d.progress, d.progress_user_data);
    if (ctx) ctx->log(POISE_LOG_INFO, "poise_clip_clean: started");
    auto result = std::make_shared<Result>();
    result->run = runCleanup(clip->retarget.rig, clip->retarget.reference, TimeRange{d.range_start, d.range_end},
                             runSourceOf(*clip), options, progress.callback(), in_place);
    if (ctx && result->run.in_place && result->run.in_place->applied) {
      const Eigen::Vector3d v = result->run.in_place->travel_velocity;
      char buf[160];
      std::snprintf(buf, sizeof buf, "poise_clip_clean: in-place input, cleaned travelling at (%.3f, %.3f) m/s%s: ",
                    v.x(), v.z(), result->run.in_place->keep_travel ? "" : " (exports take it off again)");
      ctx->log(POISE_LOG_INFO, buf + result->run.in_place->detection.reason);
    }
    progress.finish(result->run.solve);
    result->context = clip->context;
    result->clip = clip->id;
    result->source = clip;
    result->inputs = clip->inputs;
    return registerResult(result, ctx.get(), "poise_clip_clean", out);
  });
}

POISE_API poise_status poise_result_destroy(poise_result* handle) {
  if (!handle) return POISE_OK;
  return guarded(ownerContext(handle).get(), "poise_result_destroy", [&]() -> poise_status {
    if (!HandleRegistry::instance().remove(reinterpret_cast<uintptr_t>(handle), HandleKind::Result))
      return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, "poise_result_destroy: not a live result handle");
    return POISE_OK;
  });
}

POISE_API poise_status poise_result_get_info(const poise_result* handle, poise_result_info* info) {
  ResultCall call;
  if (poise_status s = openResult(handle, "poise_result_get_info", call)) return s;
  return guarded(call.ctx.get(), "poise_result_get_info", [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_get_info: info is NULL");
    const Run& r = call.result->run;
    const CleanupResult& c = r.solve;
    poise_result_info f{};
    f.struct_size = sizeof f;
    f.solved = c.solved() ? 1 : 0;
    f.frame_count = c.solution.trajectory.frames();
    f.cyclic = c.physics.cyclic ? 1 : 0;
    f.step_count = static_cast<int32_t>(c.steps.size());
    f.total_iterations = c.total_iterations;
    f.variables = c.size.variables;
    f.constraints = c.size.constraints;
    f.jacobian_nonzeros = c.size.jacobian_nonzeros;
    f.hessian_nonzeros = c.size.hessian_nonzeros;
    f.total_seconds = c.total_seconds;
    f.scaling_mass = c.scaling.mass_kg;
    f.scaling_length = c.scaling.length_m;
    f.scaling_time = c.scaling.time_s;
    f.force_max_bw = r.checks.residuals.force_max_bw;
    f.torque_max_bwm = r.checks.residuals.torque_max_bwm;
    f.joint_gap_max_mm = r.checks.residuals.joint_gap_max_mm;
    f.penetration_max_mm = r.checks.residuals.penetration_max_mm;
    f.complementarity_max = r.checks.residuals.complementarity_max_reference;
    f.friction_cone_max_n = r.checks.residuals.friction_cone_max_n;
    f.input_hand_of_god_max_bw = r.checks.input_hand_of_god.force_max_bw;
    f.input_hand_of_god_mean_bw = r.checks.input_hand_of_god.force_mean_bw;
    f.output_hand_of_god_max_bw = r.checks.output_hand_of_god.force_max_bw;
    f.link_position_rms_mm = r.checks.deviation.link_position_rms_mm;
    f.com_rms_mm = r.checks.deviation.com_rms_mm;
    f.orientation_rms_deg = r.checks.deviation.orientation_rms_deg;
    f.cyclic_yaw = c.physics.offset.yaw;
    put(f.cyclic_translation, c.physics.offset.translation);
    copyString(f.status, sizeof f.status, solveStatusName(c.status));
    copyString(f.message, sizeof f.message, c.message);
    f.input_hand_of_god_torque_max_bwm = r.checks.input_hand_of_god.torque_max_bwm;
    f.output_hand_of_god_mean_bw = r.checks.output_hand_of_god.force_mean_bw;
    f.ground_shift_m = c.ground_shift_m;
    putLinearSolverWork(f, c.linearSolverWork());
    if (!writeInfo(f, info, kResultInfoV1))
      return structSizeError(call.ctx.get(), "poise_result_get_info: info", info->struct_size, kResultInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_result_get_in_place(const poise_result* handle, poise_in_place_info* info) {
  ResultCall call;
  if (poise_status s = openResult(handle, "poise_result_get_in_place", call)) return s;
  return guarded(call.ctx.get(), "poise_result_get_in_place", [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_get_in_place: info is NULL");
    poise_in_place_info f{};
    f.struct_size = sizeof f;
    if (const std::optional<InPlaceSection>& ip = call.result->run.in_place) {
      f.known = 1;
      f.mode = inPlaceModeCode(ip->mode);
      f.detected = ip->detection.detected ? 1 : 0;
      f.applied = ip->applied ? 1 : 0;
      f.removed_on_export = ip->removedOnExport() ? 1 : 0;
      f.stance_samples = ip->detection.stance_samples;
      put(f.travel_velocity, ip->travel_velocity);
      f.travel_speed = ip->travel_velocity.norm();
      put(f.stance_velocity, ip->detection.stance_velocity);
      put(f.hips_velocity, ip->detection.hips_velocity);
      f.coherent_fraction = ip->detection.coherent_fraction;
      copyString(f.reason, sizeof f.reason, ip->detection.reason);
    }
    if (!writeInfo(f, info, sizeof f))
      return structSizeError(call.ctx.get(), "poise_result_get_in_place: info", info->struct_size, sizeof f, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_result_get_step(const poise_result* handle, int32_t step, poise_solver_step* info) {
  ResultCall call;
  if (poise_status s = openResult(handle, "poise_result_get_step", call)) return s;
  return guarded(call.ctx.get(), "poise_result_get_step", [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_get_step: info is NULL");
    const auto& steps = call.result->run.solve.steps;
    if (step < 0 || step >= static_cast<int32_t>(steps.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE, "poise_result_get_step: step " + std::to_string(step) +
                                                                " is not in [0, " + std::to_string(steps.size()) + ")");
    const SolverStep& s = steps[step];
    poise_solver_step f{};
    f.struct_size = sizeof f;
    f.iterations = s.iterations;
    f.param = s.param;
    f.seconds = s.seconds;
    f.objective = s.objective;
    f.complementarity_max = s.complementarity_max;
    f.eval_seconds = s.eval_seconds;
    f.linear_solver_seconds = s.linear_solver_seconds;
    copyString(f.solver_status, sizeof f.solver_status, s.ipopt_status);
    putLinearSolverWork(f, s.linear_solver);
    if (!writeInfo(f, info, kSolverStepV1))
      return structSizeError(call.ctx.get(), "poise_result_get_step: info", info->struct_size, kSolverStepV1, sizeof f);
    return POISE_OK;
  });
}


POISE_API poise_status poise_result_get_trajectory(const poise_result* handle, double* buffer, size_t capacity,
                                                   size_t* required) {
  return copyOut(handle, "poise_result_get_trajectory", buffer, capacity, required, kLinkCount * 7,
                 [](const Result& r, int t, double* o) {
                   for (int l = 0; l < kLinkCount; ++l) {
                     const LinkPose& p = r.run.solve.solution.trajectory.pose(t, l);
                     const double v[7] = {p.p.x(), p.p.y(), p.p.z(), p.q.w(), p.q.x(), p.q.y(), p.q.z()};
                     std::memcpy(o + 7 * l, v, sizeof v);
                   }
                 });
}

POISE_API poise_status poise_result_get_joint_wrenches(const poise_result* handle, double* buffer, size_t capacity,
                                                       size_t* required) {
  return copyOut(handle, "poise_result_get_joint_wrenches", buffer, capacity, required, kJointCount * 6,
                 [](const Result& r, int t, double* o) {
                   for (int j = 0; j < kJointCount; ++j) {
                     put(o + 6 * j, r.run.solve.solution.jointForce(t, j));
                     put(o + 6 * j + 3, r.run.solve.solution.jointTorque(t, j));
                   }
                 });
}

POISE_API poise_status poise_result_get_contacts(const poise_result* handle, double* buffer, size_t capacity,
                                                 size_t* required) {
  ResultCall probe;
  if (poise_status s = openResult(handle, "poise_result_get_contacts", probe)) return s;
  const size_t contacts = static_cast<size_t>(probe.result->run.rig.contacts.size());
  return copyOut(handle, "poise_result_get_contacts", buffer, capacity, required, contacts * 4,
                 [contacts](const Result& r, int t, double* o) {
                   for (size_t k = 0; k < contacts; ++k) {
                     put(o + 4 * k, r.run.solve.solution.contactForce(t, static_cast<int>(k), static_cast<int>(contacts)));
                     const ContactPoint& c = r.run.rig.contacts[k];
                     const LinkPose& p = r.run.solve.solution.trajectory.pose(t, c.link);
                     o[4 * k + 3] = (p.p + p.q * c.body_point).y();
                   }
                 });
}

POISE_API poise_status poise_result_write_report(const poise_result* handle, const char* path) {
  ResultCall call;
  if (poise_status s = openResult(handle, "poise_result_write_report", call)) return s;
  return guarded(call.ctx.get(), "poise_result_write_report", [&]() -> poise_status {
    if (!path || !*path)
      return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_write_report: path is NULL or empty");
    writeOutputFile(path, call.result->report_json, call.result->inputs, "the report");
    return POISE_OK;
  });
}

}  // extern "C"
