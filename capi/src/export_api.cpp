// Export of a clip's reference or of a cleanup result onto the clip's source skeleton: glTF
// binary only (poise_clip_export_gltf), the format the path's extension names
// (poise_clip_export: .glb, .fbx, .bvh), and several of them (every animation of a file)
// into one .glb.
#include <cstddef>
#include <set>

#include "capi_objects.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/motion_export.hpp"

using namespace poise;
using namespace poise::capi;

namespace {

constexpr size_t kExportDefV1 = offsetof(poise_export_def, keep_units);  // 0.2's layout
constexpr size_t kExportItemV1 = sizeof(poise_export_item);

// The rate an export is written at: the def's, else the source's own, else the solve's.
double exportRate(const Clip& clip, double asked) {
  if (asked != 0.0) return asked;
  if (clip.scene && clip.animation_index >= 0 && clip.animation_index < static_cast<int>(clip.scene->animations.size())) {
    const double source = sourceFrameRate(clip.scene->animations[clip.animation_index]);
    if (source > 0.0) return source;
  }
  return clip.source.rate;
}

// A run whose frames are a range of its clip at the clip's frame times: a cleanup's, or an
// edit's that kept the cycle's length (one that changed it has no place in the clip).
bool isRangeOfClip(const Run& run) {
  if (run.kind == RunKind::Cleanup) return true;
  return run.kind == RunKind::Edit &&
         (run.edit_params.frames <= 0 || run.edit_params.frames == run.edit_base_params.frames);
}

// One clip's motion (its reference, or a result cleaned from it) as an export animation.
// Returns a status when the result does not belong to the clip.
poise_status exportOf(Context* ctx, const char* fn, const Clip& clip, const poise_result* result_handle,
                      const char* name, double asked_rate, const poise_export_def& d, InputFiles& inputs,
                      ExportAnimation& out) {
  ExportMotion m;
  m.clip = &clip.source;
  m.retarget = &clip.retarget;
  m.animation_index = clip.animation_index;
  m.name = name && *name ? name : clip.source.animation_name.empty() ? "poise" : clip.source.animation_name;
  std::shared_ptr<Result> result;
  LinkTrajectory exported;
  if (result_handle) {
    result = findHandle<Result>(result_handle, HandleKind::Result);
    if (!result) return fail(ctx, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": the result is not a live result");
    if (result->clip != clip.id)
      return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": the result was not cleaned from its clip");
    // An in-place input comes back in place: the travel its cleanup added is taken off.
    exported = motionToExport(result->run);
    m.motion = &exported;
    m.first_clip_frame = result->run.first_frame;
    // The cleanup moved its range onto that range's own ground; the file goes back to the
    // source's coordinates.
    m.ground_shift = result->run.solve.ground_shift_m;
    m.whole_clip = !d.range_only && isRangeOfClip(result->run);
    m.seam_blend_frames = d.seam_blend_frames;
    inputs.add(result->inputs);
  }
  out = exportAnimation(clip.scene.get(), m, exportRate(clip, asked_rate));
  return POISE_OK;
}

// The def's fields that every export checks the same way; a status when one is out of range.
poise_status checkExportDef(Context* ctx, const std::string& fn, const poise_export_def& d) {
  if (d.keep_units != 0 && d.keep_units != 1)
    return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, fn + ": def->keep_units must be 0 or 1");
  if (d.root_motion < POISE_ROOT_MOTION_HIPS || d.root_motion > POISE_ROOT_MOTION_IN_PLACE)
    return fail(ctx, POISE_ERROR_INVALID_ARGUMENT,
                fn + ": def->root_motion must be POISE_ROOT_MOTION_HIPS, _ROOT_BONE or _IN_PLACE (0-2)");
  if (d.range_only != 0 && d.range_only != 1)
    return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, fn + ": def->range_only must be 0 or 1");
  if (d.seam_blend_frames < 0 || d.seam_blend_frames > 120)
    return fail(ctx, POISE_ERROR_INVALID_ARGUMENT, fn + ": def->seam_blend_frames must be 0..120");
  return POISE_OK;
}

// The writer's options for `d` on `clip`'s skeleton (units, root motion and its floor).
GltfExportOptions exportOptions(const poise_export_def& d, const Clip& clip) {
  GltfExportOptions o;
  o.include_meshes = d.include_meshes != 0;
  ExportSkeletonOptions es;
  es.keep_units = d.keep_units != 0;
  es.root_motion = d.root_motion == POISE_ROOT_MOTION_ROOT_BONE  ? RootMotion::RootBone
                   : d.root_motion == POISE_ROOT_MOTION_IN_PLACE ? RootMotion::InPlace
                                                                 : RootMotion::Hips;
  o.skeleton = skeletonOptionsFor(clip.source, clip.retarget, es);
  return o;
}

bool sameSkeleton(const SourceSkeleton& a, const SourceSkeleton& b) {
  if (a.bones.size() != b.bones.size()) return false;
  for (size_t i = 0; i < a.bones.size(); ++i)
    if (a.bones[i].name != b.bones[i].name || a.bones[i].parent != b.bones[i].parent) return false;
  return true;
}

}  // namespace

extern "C" {

POISE_API void poise_export_def_default(poise_export_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->include_meshes = 1;
  def->result = nullptr;
  def->animation_name = nullptr;
  def->rig_skeleton = 0;
  def->reserved = 0;
  def->keep_units = 0;
  def->root_motion = POISE_ROOT_MOTION_HIPS;
  def->frame_rate = 0.0;
  def->range_only = 0;
  def->seam_blend_frames = kSeamBlendFrames;
}

POISE_API void poise_export_item_default(poise_export_item* item) {
  if (!item) return;
  std::memset(item, 0, sizeof *item);
  item->struct_size = sizeof *item;
  item->clip = nullptr;
  item->result = nullptr;
  item->animation_name = nullptr;
}

}  // extern "C"

namespace {

// Both exports; `by_extension` picks the writer from the path (poise_clip_export).
poise_status exportClip(const char* fn, const poise_clip* handle, const char* path, const poise_export_def* def,
                        bool by_extension) {
  const std::string name = fn;
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, name + ": clip is NULL");
  auto clip = findHandle<Clip>(handle, HandleKind::Clip);
  if (!clip) return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, name + ": not a live clip handle");
  auto ctx = findHandle<Context>(reinterpret_cast<const void*>(clip->context), HandleKind::Context);
  return guarded(ctx.get(), fn, [&]() -> poise_status {
    if (!path || !*path)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, name + ": path is NULL or empty");
    poise_export_def d;
    poise_export_def_default(&d);
    if (def && !readDef(def, d, kExportDefV1))
      return structSizeError(ctx.get(), name + ": def", def->struct_size, kExportDefV1, sizeof d);
    if (poise_status s = checkExportDef(ctx.get(), name, d)) return s;
    InputFiles inputs = clip->inputs;
    if (d.rig_skeleton && by_extension && motionFormatOf(path) != MotionFormat::Glb)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, name + ": def->rig_skeleton writes glTF binary only (.glb)");
    if (d.rig_skeleton) {
      const LinkTrajectory* motion = &clip->retarget.reference;
      if (d.result) {
        auto result = findHandle<Result>(d.result, HandleKind::Result);
        if (!result) return fail(ctx.get(), POISE_ERROR_INVALID_HANDLE, name + ": def->result is not a live result");
        if (result->clip != clip->id)
          return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, name + ": def->result was not cleaned from this clip");
        motion = &result->run.solve.solution.trajectory;
        inputs.add(result->inputs);
      }
      exportRigGltf(path, inputs, clip->retarget.rig, *motion);
    } else {
      // The output is checked before anything is resampled or retargeted again.
      if (by_extension) {
        checkExportPath(path, clip->source, inputs);
      } else {
        InputFiles guarded_inputs = inputs;
        guarded_inputs.add(clip->source.source_path);
        guarded_inputs.refuse(path, "the glTF export");
        requireGlbPath(path);
      }
      ExportAnimation a;
      if (poise_status s = exportOf(ctx.get(), (name + ": def->result").c_str(), *clip, d.result, d.animation_name,
                                    d.frame_rate, d, inputs, a))
        return s;
      if (by_extension) exportAnimationFile(path, clip->scene.get(), clip->source, a, exportOptions(d, *clip), inputs);
      else exportGltfAnimations(path, clip->scene.get(), clip->source, {std::move(a)}, exportOptions(d, *clip), inputs);
    }
    if (ctx) ctx->log(POISE_LOG_INFO, "wrote '" + std::string(path) + "'");
    return POISE_OK;
  });
}

}  // namespace

extern "C" {

POISE_API poise_status poise_clip_export_gltf(const poise_clip* handle, const char* path, const poise_export_def* def) {
  return exportClip("poise_clip_export_gltf", handle, path, def, false);
}

POISE_API poise_status poise_clip_export(const poise_clip* handle, const char* path, const poise_export_def* def) {
  return exportClip("poise_clip_export", handle, path, def, true);
}

POISE_API poise_status poise_export_gltf_multi(const poise_export_item* items, int32_t count, const char* path,
                                               const poise_export_def* def) {
  constexpr const char* fn = "poise_export_gltf_multi";
  if (!items || count < 1) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": no items");
  const uint32_t stride = items[0].struct_size;
  if (stride < kExportItemV1 || stride > sizeof(poise_export_item))
    return structSizeError(nullptr, std::string(fn) + ": items", stride, kExportItemV1, sizeof(poise_export_item));
  auto item = [&](int32_t i) {
    return reinterpret_cast<const poise_export_item*>(reinterpret_cast<const char*>(items) + static_cast<size_t>(i) * stride);
  };
  std::vector<std::shared_ptr<Clip>> clips;
  for (int32_t i = 0; i < count; ++i) {
    if (item(i)->struct_size != stride)
      return structSizeError(nullptr, std::string(fn) + ": item " + std::to_string(i) + " (not the first's size)",
                             item(i)->struct_size, kExportItemV1, sizeof(poise_export_item));
    if (!item(i)->clip)
      return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": item " + std::to_string(i) + " has no clip");
    auto clip = findHandle<Clip>(item(i)->clip, HandleKind::Clip);
    if (!clip)
      return fail(ownerContext(item(i)->clip).get(), POISE_ERROR_INVALID_HANDLE,
                  std::string(fn) + ": item " + std::to_string(i) + "'s clip is not a live clip handle");
    clips.push_back(clip);
  }
  auto ctx = findHandle<Context>(reinterpret_cast<const void*>(clips[0]->context), HandleKind::Context);
  return guarded(ctx.get(), fn, [&]() -> poise_status {
    if (!path || !*path) return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": path is NULL or empty");
    poise_export_def d;
    poise_export_def_default(&d);
    if (def && !readDef(def, d, kExportDefV1))
      return structSizeError(ctx.get(), std::string(fn) + ": def", def->struct_size, kExportDefV1, sizeof d);
    if (poise_status s = checkExportDef(ctx.get(), fn, d)) return s;
    if (d.result || (d.animation_name && *d.animation_name) || d.rig_skeleton)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": def->result, def->animation_name and def->rig_skeleton are per item here (leave them unset)");
    InputFiles inputs;
    for (const auto& c : clips) {
      if (!sameSkeleton(c->source.skeleton, clips[0]->source.skeleton))
        return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT,
                    std::string(fn) + ": the clips do not share one skeleton (they must come from one file)");
      inputs.add(c->inputs);
      inputs.add(c->source.source_path);
    }
    inputs.refuse(path, "the glTF export");
    requireGlbPath(path);
    std::vector<ExportAnimation> animations(clips.size());
    std::set<std::string> names;
    for (size_t i = 0; i < clips.size(); ++i) {
      const std::string where = std::string(fn) + ": item " + std::to_string(i) + "'s result";
      if (poise_status s = exportOf(ctx.get(), where.c_str(), *clips[i], item(static_cast<int32_t>(i))->result,
                                    item(static_cast<int32_t>(i))->animation_name, d.frame_rate, d, inputs, animations[i]))
        return s;
      if (!names.insert(animations[i].name).second)
        return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT,
                    std::string(fn) + ": two animations are named '" + animations[i].name + "'");
    }
    exportGltfAnimations(path, clips[0]->scene.get(), clips[0]->source, animations, exportOptions(d, *clips[0]), inputs);
    if (ctx) ctx->log(POISE_LOG_INFO, "wrote '" + std::string(path) + "' (" + std::to_string(count) + " animations)");
    return POISE_OK;
  });
}

}  // extern "C"
