// A long take in windows: the plan, one window's solve and the join (poise/windows.hpp),
// translated to and from the C structs.
#include <cstddef>

#include "capi_objects.hpp"
#include "poise/windows.hpp"

using namespace poise;
using namespace poise::capi;

namespace {

constexpr size_t kCleanupDefV1 = offsetof(poise_cleanup_def, in_place);

// The clip, its context and the job its def and work folder describe; a status on failure.
struct WindowCall {
  std::shared_ptr<Clip> clip;
  std::shared_ptr<Context> ctx;
  WindowJob job;
  poise_cleanup_def def;
};

poise_status openJob(poise_clip* handle, const poise_cleanup_def* def, const char* work_dir, const char* fn,
                     WindowCall& call) {
  ClipCall c;
  if (poise_status s = openClip(handle, fn, c)) return s;
  call.clip = c.clip;
  call.ctx = c.ctx;
  if (!work_dir || !*work_dir) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": work_dir is NULL or empty");
  poise_cleanup_def_default(&call.def);
  if (def && !readDef(def, call.def, kCleanupDefV1))
    return structSizeError(call.ctx.get(), std::string(fn) + ": def", def->struct_size, kCleanupDefV1, sizeof call.def);
  const CleanupJobDef d = cleanupJobDef(call.def);
  call.job.rig = &call.clip->retarget.rig;
  call.job.clip = &call.clip->retarget.reference;
  call.job.range = d.range;
  call.job.source = runSourceOf(*call.clip);
  call.job.settings = d.settings;
  call.job.in_place = d.in_place;
  call.job.work_dir = work_dir;
  return POISE_OK;
}

poise_windows_plan_info planInfo(const WindowPlan& p) {
  poise_windows_plan_info f{};
  f.struct_size = sizeof f;
  f.window_count = static_cast<int32_t>(p.windows.size());
  f.first_frame = p.first_frame;
  f.frames = p.frames;
  f.overlap_frames = p.overlap_frames;
  f.window_seconds = p.window_s;
  f.overlap_seconds = p.overlap_s;
  return f;
}

poise_window_info windowInfo(const WindowRecord& r) {
  poise_window_info f{};
  f.struct_size = sizeof f;
  f.index = r.index;
  f.first_frame = r.first_frame;
  f.frames = r.frames;
  f.done = r.done;
  f.ok = r.ok;
  f.reused = r.reused;
  f.iterations = r.iterations;
  f.attempts = r.attempts;
  f.seconds = r.seconds;
  f.peak_rss_mb = r.peak_rss_mb;
  copyString(f.status, sizeof f.status, r.status);
  copyString(f.host, sizeof f.host, r.host);
  copyString(f.message, sizeof f.message, r.message);
  copyString(f.first_failure, sizeof f.first_failure, r.first_failure);
  return f;
}

}  // namespace

extern "C" {

POISE_API void poise_windows_def_default(poise_windows_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  const WindowOptions o;
  def->window_seconds = o.window_s;
  def->overlap_seconds = o.overlap_s;
}

POISE_API poise_status poise_clip_plan_windows(poise_clip* handle, const poise_cleanup_def* def,
                                               const poise_windows_def* windows, const char* work_dir,
                                               poise_windows_plan_info* plan) {
  const char* fn = "poise_clip_plan_windows";
  WindowCall call;
  if (poise_status s = openJob(handle, def, work_dir, fn, call)) return s;
  return guarded(call.ctx.get(), fn, [&]() -> poise_status {
    if (!plan) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": plan is NULL");
    poise_windows_def w;
    poise_windows_def_default(&w);
    if (windows && !readDef(windows, w, sizeof w))
      return structSizeError(call.ctx.get(), std::string(fn) + ": windows", windows->struct_size, sizeof w, sizeof w);
    WindowOptions o;
    o.window_s = w.window_seconds;
    o.overlap_s = w.overlap_seconds;
    o.options = w.options ? w.options : "";
    const WindowPlan p = planWindows(call.job, o);
    if (p.windows.size() > 1) writePlan(call.job.work_dir, p);
    if (!writeInfo(planInfo(p), plan, sizeof *plan))
      return structSizeError(call.ctx.get(), std::string(fn) + ": plan", plan->struct_size, sizeof *plan, sizeof *plan);
    return POISE_OK;
  });
}

POISE_API poise_status poise_windows_get_plan(const char* work_dir, poise_windows_plan_info* plan) {
  const char* fn = "poise_windows_get_plan";
  return guarded(nullptr, fn, [&]() -> poise_status {
    if (!work_dir || !plan) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": NULL argument");
    if (!writeInfo(planInfo(readPlan(work_dir)), plan, sizeof *plan))
      return structSizeError(nullptr, std::string(fn) + ": plan", plan->struct_size, sizeof *plan, sizeof *plan);
    return POISE_OK;
  });
}

POISE_API poise_status poise_windows_get_options(const char* work_dir, char* buffer, size_t capacity,
                                                 size_t* required) {
  const char* fn = "poise_windows_get_options";
  return guarded(nullptr, fn, [&]() -> poise_status {
    if (!work_dir) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": work_dir is NULL");
    const std::string text = readPlan(work_dir).options;
    if (required) *required = text.size() + 1;
    if (!buffer) return POISE_OK;
    if (capacity < text.size() + 1)
      return fail(nullptr, POISE_ERROR_BUFFER_TOO_SMALL,
                  std::string(fn) + ": capacity " + std::to_string(capacity) + " < " + std::to_string(text.size() + 1));
    std::memcpy(buffer, text.c_str(), text.size() + 1);
    return POISE_OK;
  });
}

POISE_API poise_status poise_windows_get_window(const char* work_dir, int32_t index, poise_window_info* info) {
  const char* fn = "poise_windows_get_window";
  return guarded(nullptr, fn, [&]() -> poise_status {
    if (!work_dir || !info) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": NULL argument");
    const WindowPlan plan = readPlan(work_dir);
    if (!writeInfo(windowInfo(readWindowRecord(work_dir, plan, index)), info, sizeof *info))
      return structSizeError(nullptr, std::string(fn) + ": info", info->struct_size, sizeof *info, sizeof *info);
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_solve_window(poise_clip* handle, const poise_cleanup_def* def, const char* work_dir,
                                               int32_t index, poise_window_info* info) {
  const char* fn = "poise_clip_solve_window";
  WindowCall call;
  if (poise_status s = openJob(handle, def, work_dir, fn, call)) return s;
  return guarded(call.ctx.get(), fn, [&]() -> poise_status {
    if (info && (info->struct_size < sizeof *info || info->struct_size > sizeof *info))
      return structSizeError(call.ctx.get(), std::string(fn) + ": info", info->struct_size, sizeof *info, sizeof *info);
    ProgressRelay progress(call.def.progress, call.def.progress_user_data);
    const WindowRecord r = solveWindow(call.job, index, progress.callback());
    if (info) writeInfo(windowInfo(r), info, sizeof *info);
    if (r.ok) return POISE_OK;
    return fail(call.ctx.get(), POISE_ERROR_SOLVER_FAILED,
                std::string(fn) + ": window " + std::to_string(index) + " " + r.status + ": " + r.message);
  });
}

POISE_API poise_status poise_clip_join_windows(poise_clip* handle, const poise_cleanup_def* def, const char* work_dir,
                                               poise_result** out) {
  const char* fn = "poise_clip_join_windows";
  if (out) *out = nullptr;
  WindowCall call;
  if (poise_status s = openJob(handle, def, work_dir, fn, call)) return s;
  return guarded(call.ctx.get(), fn, [&]() -> poise_status {
    if (!out) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": out is NULL");
    ProgressRelay progress(call.def.progress, call.def.progress_user_data);
    auto result = std::make_shared<Result>();
    result->run = joinWindows(call.job, progress.callback());
    progress.finish(result->run.solve);
    result->context = call.clip->context;
    result->clip = call.clip->id;
    result->source = call.clip;
    result->inputs = call.clip->inputs;
    return registerResult(result, call.ctx.get(), fn, out);
  });
}

}  // extern "C"
