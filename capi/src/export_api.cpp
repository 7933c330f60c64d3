// Export of a clip's reference or of a cleanup result onto the clip's source skeleton: glTF
// binary only (poise_clip_export_gltf), or the format the path's extension names
// (poise_clip_export: .glb, .fbx, .bvh).
#include "capi_objects.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/motion_export.hpp"

using namespace poise;
using namespace poise::capi;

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
    if (def && !readDef(def, d, sizeof(poise_export_def)))
      return structSizeError(ctx.get(), name + ": def", def->struct_size, sizeof(poise_export_def), sizeof d);
    const LinkTrajectory* motion = &clip->retarget.reference;
    int first = 0;
    double ground_shift = 0.0;
    InputFiles inputs = clip->inputs;
    if (d.result) {
      auto result = findHandle<Result>(d.result, HandleKind::Result);
      if (!result) return fail(ctx.get(), POISE_ERROR_INVALID_HANDLE, name + ": def->result is not a live result");
      if (result->clip != clip->id)
        return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, name + ": def->result was not cleaned from this clip");
      motion = &result->run.solve.solution.trajectory;
      first = result->run.first_frame;
      // The cleanup moved its range onto that range's own ground; the file goes back to the
      // source's coordinates.
      ground_shift = result->run.solve.ground_shift_m;
      inputs.add(result->inputs);
    }
    GltfExportOptions o;
    o.include_meshes = d.include_meshes != 0;
    o.ground_shift = ground_shift;
    o.animation_name = d.animation_name && *d.animation_name ? d.animation_name
                       : clip->source.animation_name.empty() ? "poise" : clip->source.animation_name;
    if (d.rig_skeleton && by_extension && motionFormatOf(path) != MotionFormat::Glb)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, name + ": def->rig_skeleton writes glTF binary only (.glb)");
    if (d.rig_skeleton) exportRigGltf(path, inputs, clip->retarget.rig, *motion);
    else if (by_extension) exportMotion(path, clip->scene.get(), clip->source, clip->retarget, *motion, first, o, inputs);
    else exportGltf(path, clip->scene.get(), clip->source, clip->retarget, *motion, first, o, inputs);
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

}  // extern "C"
