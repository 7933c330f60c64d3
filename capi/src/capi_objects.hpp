// What the C handles stand for, and the error plumbing every entry point goes through.
#pragma once
#include <exception>
#include <memory>
#include <optional>
#include <new>
#include <cstring>
#include <string>
#include <vector>

#include "handle_registry.hpp"
#include "poise.h"
#include "poise/ragdoll.hpp"
#include "poise/report.hpp"
#include "poise/error.hpp"
#include "poise/pipeline.hpp"
#include "poise/run.hpp"
#include "poise/importers/isolated_import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/importers/source_scene.hpp"
#include "poise/validation.hpp"
#include "poise/output_file.hpp"
#include "poise/source_clip.hpp"

namespace poise::capi {

struct Context {
  uintptr_t id = 0;
  int32_t log_level = POISE_LOG_WARNING;
  poise_log_fn log_callback = nullptr;
  void* log_user_data = nullptr;
  ImportIsolation import_isolation = ImportIsolation::ChildProcess;  // how its files are read
  std::string last_error;

  void log(int32_t level, const std::string& message) const;
};

struct Clip {
  uintptr_t id = 0;
  uintptr_t context = 0;
  std::shared_ptr<const SourceScene> scene;  // the file as read: meshes for the export
  int animation_index = 0;
  SourceClip source;
  RetargetResult retarget;
  std::string bone_map_json;  // built once, for poise_clip_get_bone_map_json
  InputFiles inputs;          // its file and bone map file: no output may replace them
  std::optional<RagdollValidation> ragdoll;  // the input on the ragdoll, after poise_clip_validate
};

// A file as read (poise_scene): what it holds and the bone map detected for it.
struct Scene {
  uintptr_t id = 0;
  uintptr_t context = 0;
  std::shared_ptr<const SourceScene> scene;
  bool humanoid = false;
  BoneMap map;                // the detected map when humanoid
  std::string not_humanoid;   // why not, otherwise
};

// A result is the clip it was made from plus the SDK's complete run of the job.
struct Result {
  uintptr_t id = 0;
  uintptr_t context = 0;
  uintptr_t clip = 0;  // the clip it was made from (0: read from a report)
  // That clip, kept alive with the result: the HTML report draws its character and the
  // export writes onto its skeleton.
  std::shared_ptr<const Clip> source;
  Run run;
  InputFiles inputs;        // every file the result was made from: no output may replace them
  std::string report_json;  // reportJson(run), rebuilt whenever the run changes
};

// A handle looked up for one call: the object and its context, kept alive for the call.
struct ResultCall {
  std::shared_ptr<Result> result;
  std::shared_ptr<Context> ctx;
};

struct ClipCall {
  std::shared_ptr<Clip> clip;
  std::shared_ptr<Context> ctx;
};

// The caller's progress callback under poise.h's rules: one call per solver iteration (not
// at a step's starting point), a fraction that never decreases, and one last call with
// done = 1 and fraction 1 (finish) when the solve ended uncancelled.
class ProgressRelay {
 public:
  ProgressRelay(poise_progress_fn fn, void* user) : fn_(fn), user_(user) {}
  CleanupProgressFn callback();
  void finish(const CleanupResult& result);

 private:
  poise_progress_fn fn_;
  void* user_;
  poise_progress last_{};
  bool cancelled_ = false;
};

// Handle checks shared by the calls: NULL and dead handles get a status, recorded on this thread.
poise_status openResult(const poise_result* handle, const char* fn, ResultCall& call);
poise_status openClip(const poise_clip* handle, const char* fn, ClipCall& call);
poise_status openContext(poise_context* handle, const char* fn, std::shared_ptr<Context>& ctx);

// The report header's fields of a clip (file, animation, bone map, units, ground).
RunSource runSourceOf(const Clip& clip);
// A cleanup def (defaults filled in) as the core's settings, in-place options and range.
struct CleanupJobDef {
  SolveSettings settings;
  InPlaceOptions in_place;
  TimeRange range;
};
CleanupJobDef cleanupJobDef(const poise_cleanup_def& def);
// Registers a finished run as a result's handle into *out and returns the status its solve
// deserves (a solve that did not reach its optimum is a failure with the result kept).
poise_status registerResult(const std::shared_ptr<Result>& result, Context* ctx, const char* fn, poise_result** out);
int32_t resultKind(RunKind kind);

poise_status toStatus(ErrorCode code);

// Where messages go (poise.h, "Errors"): a failure is recorded on this thread and, when the
// call concerns a live context, on it too; a success clears both.
poise_status fail(Context* ctx, poise_status status, const std::string& message);
void succeeded(Context* ctx);
// The live context a handle belongs or belonged to (destroyed handles too), or null: a stale
// handle's failure is reported on its context.
std::shared_ptr<Context> ownerContext(const void* handle);
const char* threadLastError();

// `message` prefixed with the name of the function that failed, unless it already is: the
// core's messages name the file or value, the prefix says which call.
std::string withFunction(const char* fn, const std::string& message);

// Runs f, turning every exception into a status and a message naming fn; nothing escapes.
template <class F>
poise_status guarded(Context* ctx, const char* fn, F&& f) noexcept {
  try {
    const poise_status s = f();
    if (s == POISE_OK) succeeded(ctx);
    return s;
  } catch (const Error& e) {
    return fail(ctx, toStatus(e.code()), withFunction(fn, e.what()));
  } catch (const std::bad_alloc&) {
    return fail(ctx, POISE_ERROR_OUT_OF_MEMORY, withFunction(fn, "out of memory"));
  } catch (const std::exception& e) {
    return fail(ctx, POISE_ERROR_INTERNAL, withFunction(fn, std::string("internal error: ") + e.what()));
  } catch (...) {
    return fail(ctx, POISE_ERROR_INTERNAL, withFunction(fn, "internal error: unknown exception"));
  }
}

// Scene + import def -> a registered clip (shared by poise_clip_load* and poise_scene_load_clip).
poise_status makeClip(const std::shared_ptr<Context>& ctx, std::shared_ptr<const SourceScene> scene,
                      const poise_import_def* def, poise_clip** out, const char* fn);

// Copies a caller's def struct over `out` (which holds the defaults). Returns false when
// struct_size is below `min_size` (the first published layout) or above what we know.
template <class T>
bool readDef(const T* in, T& out, size_t min_size) {
  if (in->struct_size < min_size || in->struct_size > sizeof(T)) return false;
  std::memcpy(&out, in, in->struct_size);
  out.struct_size = sizeof(T);
  return true;
}

// Copies a filled info struct into the caller's, as much as its struct_size holds.
template <class T>
bool writeInfo(const T& filled, T* out, size_t min_size) {
  const uint32_t size = out->struct_size;
  if (size < min_size || size > sizeof(T)) return false;
  std::memcpy(out, &filled, size);
  out->struct_size = size;
  return true;
}

void copyString(char* dst, size_t capacity, const std::string& src);

// The failure for a struct whose struct_size this library cannot take.
poise_status structSizeError(Context* ctx, const std::string& where, uint32_t got, size_t smallest, size_t largest);

}  // namespace poise::capi
