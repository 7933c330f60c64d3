// glTF export of a clip's reference or of a cleanup result, onto the clip's source skeleton.
#include "capi_objects.hpp"
#include "poise/importers/gltf_export.hpp"

using namespace poise;
using namespace poise::capi;

namespace {
// A run whose frames are a range of its clip at the clip's frame times: a cleanup's, or an
// edit's that kept the cycle's length (one that changed it has no place in the clip).
bool isRangeOfClip(const Run& run) {
  if (run.kind == RunKind::Cleanup) return true;
  return run.kind == RunKind::Edit &&
         (run.edit_params.frames <= 0 || run.edit_params.frames == run.edit_base_params.frames);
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
  def->range_only = 0;
  def->seam_blend_frames = kSeamBlendFrames;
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
    if (d.seam_blend_frames < 0 || d.seam_blend_frames > 120)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_export_gltf: def->seam_blend_frames must be 0..120");
    bool whole_clip = false;
    const LinkTrajectory* motion = &clip->retarget.reference;
    int first = 0;
    double ground_shift = 0.0;
    InputFiles inputs = clip->inputs;
    if (d.result) {
      auto result = findHandle<Result>(d.result, HandleKind::Result);
      if (!result) return fail(ctx.get(), POISE_ERROR_INVALID_HANDLE, "poise_clip_export_gltf: def->result is not a live result");
      if (result->clip != clip->id)
        return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_export_gltf: def->result was not cleaned from this clip");
      motion = &result->run.solve.solution.trajectory;
      first = result->run.first_frame;
      // The cleanup moved its range onto that range's own ground; the file goes back to the
      // source's coordinates.
      ground_shift = result->run.solve.ground_shift_m;
      whole_clip = !d.range_only && isRangeOfClip(result->run);
      inputs.add(result->inputs);
    }
    GltfExportOptions o;
    o.include_meshes = d.include_meshes != 0;
    o.ground_shift = ground_shift;
    o.whole_clip = whole_clip;
    o.seam_blend_frames = d.seam_blend_frames;
    o.animation_name = d.animation_name && *d.animation_name ? d.animation_name
                       : clip->source.animation_name.empty() ? "poise" : clip->source.animation_name;
    if (d.rig_skeleton) exportRigGltf(path, inputs, clip->retarget.rig, *motion);
    else exportGltf(path, clip->scene.get(), clip->source, clip->retarget, *motion, first, o, inputs);
    if (ctx) ctx->log(POISE_LOG_INFO, "wrote '" + std::string(path) + "'");
    return POISE_OK;
  });
}

}  // extern "C"
