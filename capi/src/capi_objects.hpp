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
#include "poise/cleanup.hpp"
#include "poise/edit.hpp"
#include "poise/transition.hpp"
#include "poise/report.hpp"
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

struct Result {
  uintptr_t id = 0;
  // The clip it was cleaned from, kept alive with the result (the HTML report draws the
  // source character and names the input file it must not overwrite).
  std::shared_ptr<const Clip> source;
  std::vector<CleanupProgress> progress;  // every solver iteration, for the HTML report
  uintptr_t context = 0;
  uintptr_t clip = 0;          // the clip it was cleaned from
  int first_frame = 0;         // the clip frame its first optimized frame stands for
  std::string report_json;     // built once, when the result is made
  CleanupResult cleanup;
  ResidualReport residuals;
  HandOfGod input_hand_of_god, output_hand_of_god;
  Deviation deviation;
  Rig rig;
  int contacts = 0;
  // Editing and synthesis (poise_result_edit, poise_clip_transition).
  int32_t kind = POISE_RESULT_CLEANUP;
  CleanupOptions options;                      // what the solve used (an edit continues with it)
  std::shared_ptr<const EditBase> edit_base;   // cyclic results: the unedited cycle
  EditParameters edit_params;                  // as reached (cleanup: all zero)
  EditParameters edit_base_params;             // the clip's own stride and frames
  std::vector<EditIncrement> increments;
  FootMetrics feet;
  int gap_frames = 0;
  std::string source_path, animation, bone_map, unit_name;  // for the reports of later edits
  InputFiles inputs;  // every file the result was made from: no output may replace them
  double unit_scale = 1.0, ground_offset_m = 0.0, retarget_rms_mm = 0.0;
  std::optional<EditSection> edit_section;     // the report's "edit", kept for rebuilds
  std::optional<RagdollValidation> ragdoll;    // after poise_result_validate: "bullet"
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
// done = 1 and fraction 1 (finish) when the solve ended uncancelled. `history` (may be null)
// gets every iteration the core reports, starting points included, for the HTML report.
class ProgressRelay {
 public:
  ProgressRelay(poise_progress_fn fn, void* user, std::vector<CleanupProgress>* history = nullptr)
      : fn_(fn), user_(user), history_(history) {}
  CleanupProgressFn callback();
  void finish(const CleanupResult& result);

 private:
  poise_progress_fn fn_;
  void* user_;
  std::vector<CleanupProgress>* history_;
  poise_progress last_{};
  bool cancelled_ = false;
};

// Handle checks shared by the calls: NULL and dead handles get a status, recorded on this thread.
poise_status openResult(const poise_result* handle, const char* fn, ResultCall& call);
poise_status openClip(const poise_clip* handle, const char* fn, ClipCall& call);
poise_status openContext(poise_context* handle, const char* fn, std::shared_ptr<Context>& ctx);

// Frames start..end s of a reference (end <= start: all of it); bad ranges throw naming fn.
LinkTrajectory cutRange(const LinkTrajectory& ref, double start, double end, const char* fn);

// Validation, foot metrics and the JSON report of a filled result (cleanup, edit or
// transition); its header fields (source_path...) come from setSource.
void setSource(Result& result, const Clip& clip);
void completeResult(Result& result, const EditSection* edit);
// Rebuilds result.report_json from its parts (completeResult's last step; again after a
// validation adds the "bullet" section).
void rebuildReport(Result& result);
// Registers the result's handle into *out and returns the status its solve deserves.
poise_status registerResult(const std::shared_ptr<Result>& result, Context* ctx, const char* fn, poise_result** out);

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
