// glTF export of a clip's reference or of a cleanup result, onto the clip's source skeleton.
#include "capi_objects.hpp"
#include "poise/importers/gltf_export.hpp"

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

POISE_API poise_status poise_clip_export_gltf(const poise_clip* handle, const char* path, const poise_export_def* def) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, "poise_clip_export_gltf: clip is NULL");
  auto clip = findHandle<Clip>(handle, HandleKind::Clip);
  if (!clip) return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, "poise_clip_export_gltf: not a live clip handle");
  auto ctx = findHandle<Context>(reinterpret_cast<const void*>(clip->context), HandleKind::Context);
  return guarded(ctx.get(), "poise_clip_export_gltf", [&]() -> poise_status {
    if (!path || !*path)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_export_gltf: path is NULL or empty");
    poise_export_def d;
    poise_export_def_default(&d);
    if (def && !readDef(def, d, sizeof(poise_export_def)))
      return structSizeError(ctx.get(), "poise_clip_export_gltf: def", def->struct_size, sizeof(poise_export_def), sizeof d);
    const LinkTrajectory* motion = &clip->retarget.reference;
    LinkTrajectory exported;
    int first = 0;
    double ground_shift = 0.0;
    InputFiles inputs = clip->inputs;
    if (d.result) {
      auto result = findHandle<Result>(d.result, HandleKind::Result);
      if (!result) return fail(ctx.get(), POISE_ERROR_INVALID_HANDLE, "poise_clip_export_gltf: def->result is not a live result");
      if (result->clip != clip->id)
        return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_export_gltf: def->result was not cleaned from this clip");
      // An in-place input comes back in place: the travel its cleanup added is taken off.
      exported = motionToExport(result->run);
      motion = &exported;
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
    if (d.rig_skeleton) exportRigGltf(path, inputs, clip->retarget.rig, *motion);
    else exportGltf(path, clip->scene.get(), clip->source, clip->retarget, *motion, first, o, inputs);
    if (ctx) ctx->log(POISE_LOG_INFO, "wrote '" + std::string(path) + "'");
    return POISE_OK;
  });
}

}  // extern "C"
