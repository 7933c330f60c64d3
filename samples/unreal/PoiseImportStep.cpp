// Sketch of an Unreal editor import step that makes an imported animation physically valid
// through the Poise C API. Not built here; the Poise calls are exact, the Unreal side is the
// usual editor plumbing.
#include "CoreMinimal.h"
#include "Misc/ScopedSlowTask.h"
#include "Modules/ModuleManager.h"
#include "poise.h"

namespace {

// Progress: drives the editor's slow-task dialog; the user's Cancel stops the solve within
// one iteration (the result then holds the best point found, status "cancelled").
struct ProgressState {
  FScopedSlowTask* task = nullptr;
  float reported = 0.0f;
};

int32_t OnProgress(void* user, const poise_progress* p) {
  auto* s = static_cast<ProgressState*>(user);
  const float done = static_cast<float>(p->fraction);
  s->task->EnterProgressFrame(FMath::Max(0.0f, done - s->reported),
                              FText::FromString(FString::Printf(TEXT("Poise: step %d/%d, iteration %d"),
                                                                p->step + 1, p->step_count, p->iteration)));
  s->reported = done;
  return s->task->ShouldCancel() ? 1 : 0;
}

void OnLog(void*, int32_t level, const char* message) {
  // Runs on the thread that called into Poise; UE_LOG is thread-safe.
  if (level <= POISE_LOG_WARNING) UE_LOG(LogTemp, Warning, TEXT("Poise: %s"), UTF8_TO_TCHAR(message));
}

}  // namespace

// Called by the plugin after the FBX/glTF importer created the animation asset; SourceFile
// is the file on disk that was imported. Returns false (and logs why) when Poise fails.
bool CleanImportedAnimation(const FString& SourceFile, const FString& ReportPath) {
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) {
    UE_LOG(LogTemp, Error, TEXT("libpoise %s does not match poise.h"), UTF8_TO_TCHAR(poise_version_string()));
    return false;
  }
  // One context per import task: contexts are independent, so parallel imports are safe
  // (their solves queue inside libpoise: MUMPS is not thread-safe).
  poise_context_def cdef;
  poise_context_def_default(&cdef);
  cdef.log_callback = OnLog;
  poise_context* ctx = nullptr;
  if (poise_context_create(&cdef, &ctx) != POISE_OK) return false;

  poise_clip* clip = nullptr;
  if (poise_clip_load(ctx, TCHAR_TO_UTF8(*SourceFile), nullptr, &clip) != POISE_OK) {
    UE_LOG(LogTemp, Error, TEXT("%s"), UTF8_TO_TCHAR(poise_last_error(ctx)));
    poise_context_destroy(ctx);
    return false;
  }

  FScopedSlowTask task(1.0f, FText::FromString(TEXT("Making the animation physically valid")));
  task.MakeDialog(/*bShowCancelButton=*/true);
  ProgressState progress{&task};
  poise_cleanup_def def;
  poise_cleanup_def_default(&def);
  def.settings.max_seconds = 600.0;  // an editor step must end; the best point is kept when it hits
  def.progress = OnProgress;
  def.progress_user_data = &progress;
  poise_result* result = nullptr;
  const poise_status s = poise_clip_clean(clip, &def, &result);

  bool ok = false;
  if (result) {
    poise_result_info info;
    info.struct_size = sizeof info;
    poise_result_get_info(result, &info);
    UE_LOG(LogTemp, Display, TEXT("Poise: %s, hand of god %.3f -> %.3g bw"), UTF8_TO_TCHAR(info.status),
           info.input_hand_of_god_max_bw, info.output_hand_of_god_max_bw);
    // Per-frame link poses, caller-owned buffer: size query first.
    size_t need = 0;
    poise_result_get_trajectory(result, nullptr, 0, &need);
    TArray<double> poses;
    poses.SetNumUninitialized(static_cast<int32>(need));
    poise_result_get_trajectory(result, poses.GetData(), need, nullptr);
    // ... write poses back onto the skeleton's bones (or import libpoise's glTF export).
    poise_result_write_report(result, TCHAR_TO_UTF8(*ReportPath));
    ok = s == POISE_OK;
  } else {
    UE_LOG(LogTemp, Error, TEXT("%s"), UTF8_TO_TCHAR(poise_last_error(ctx)));
  }
  poise_context_destroy(ctx);  // destroys the clip and the result too
  return ok;
}
