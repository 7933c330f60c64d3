// Scenes (a file as read, before retargeting) and the one path from a scene to a clip that
// poise_clip_load, poise_clip_load_memory and poise_scene_load_clip all take.
#include <cmath>
#include <cstddef>
#include <functional>

#include "capi_objects.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"

using namespace poise;
using namespace poise::capi;

namespace poise::capi {

poise_status makeClip(const std::shared_ptr<Context>& ctx, std::shared_ptr<const SourceScene> scene,
                      const poise_import_def* def, poise_clip** out, const char* fn) {
  poise_import_def d;
  poise_import_def_default(&d);
  if (def && !readDef(def, d, offsetof(poise_import_def, bone_map_file)))
    return structSizeError(ctx.get(), std::string(fn) + ": def", def->struct_size, offsetof(poise_import_def, bone_map_file), sizeof d);
  if (!(d.total_mass >= 0.0) || !std::isfinite(d.total_mass) || d.total_mass > 1000.0)
    return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT,
                std::string(fn) + ": total_mass must be 0 (from the stature) or in (0, 1000] kg");
  if (!(d.unit_scale >= 0.0) || !std::isfinite(d.unit_scale))
    return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": unit_scale must be >= 0");
  const bool map_file = d.bone_map_file && *d.bone_map_file, map_json = d.bone_map_json && *d.bone_map_json;
  if (map_file && map_json)
    return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": give bone_map_file or bone_map_json, not both");
  ImportOptions io;
  io.animation_index = d.animation_index;
  if (d.animation_name) io.animation_name = d.animation_name;
  io.sample_rate = d.sample_rate;

  // The map first: a skeleton that is not a humanoid is refused as such, animation or not.
  const BoneMap map = map_file ? loadBoneMapFile(d.bone_map_file)
                      : map_json ? boneMapFromJson(d.bone_map_json)
                                 : detectBoneMap(scene->skeleton, scene->is_joint);
  auto clip = std::make_shared<Clip>();
  clip->animation_index = chooseAnimation(*scene, io);
  clip->source = sampleClip(*scene, io);
  RetargetOptions ro;
  ro.total_mass = d.total_mass;
  ro.unit_scale = d.unit_scale;
  clip->retarget = retarget(clip->source, map, ro);
  clip->bone_map_json = boneMapToJson(map);
  if (scene->source_path != kMemorySourcePath) clip->inputs.add(scene->source_path);
  if (map_file) clip->inputs.add(d.bone_map_file);
  clip->scene = std::move(scene);
  clip->context = ctx->id;
  clip->id = HandleRegistry::instance().add(HandleKind::Clip, clip, ctx->id);
  *out = reinterpret_cast<poise_clip*>(clip->id);
  ctx->log(POISE_LOG_INFO, "loaded '" + clip->source.source_path + "': " + std::to_string(clip->source.frames) +
                               " frames at " + std::to_string(clip->source.rate) + " Hz, bone map " + map.name +
                               ", unit " + clip->source.unit_name);
  for (const std::string& w : clip->retarget.warnings) ctx->log(POISE_LOG_WARNING, std::string(fn) + ": " + w);
  return POISE_OK;
}

}  // namespace poise::capi

namespace {

constexpr size_t kSceneInfoV1 = sizeof(poise_scene_info);
constexpr size_t kAnimationInfoV1 = offsetof(poise_animation_info, frame_rate);
constexpr size_t kBoneInfoV1 = sizeof(poise_bone_info);

struct SceneCall {
  std::shared_ptr<Scene> scene;
  std::shared_ptr<Context> ctx;
};

poise_status openScene(const poise_scene* handle, const char* fn, SceneCall& call) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": scene is NULL");
  call.scene = findHandle<Scene>(handle, HandleKind::Scene);
  if (!call.scene) return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live scene handle");
  call.ctx = findHandle<Context>(reinterpret_cast<const void*>(call.scene->context), HandleKind::Context);
  return POISE_OK;
}

poise_status sceneWith(poise_context* handle, poise_scene** out, const char* fn,
                       const std::function<SourceScene(ImportIsolation)>& read) {
  if (out) *out = nullptr;
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": ctx is NULL");
  auto ctx = findHandle<Context>(handle, HandleKind::Context);
  if (!ctx) return fail(nullptr, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live context handle");
  return guarded(ctx.get(), fn, [&]() -> poise_status {
    if (!out) return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": out is NULL");
    auto s = std::make_shared<Scene>();
    s->scene = std::make_shared<const SourceScene>(read(ctx->import_isolation));
    try {
      s->map = detectBoneMap(s->scene->skeleton, s->scene->is_joint);
      s->humanoid = true;
    } catch (const Error& e) {
      if (e.code() != ErrorCode::NotHumanoid) throw;
      s->not_humanoid = e.what();
    }
    s->context = ctx->id;
    s->id = HandleRegistry::instance().add(HandleKind::Scene, s, ctx->id);
    *out = reinterpret_cast<poise_scene*>(s->id);
    return POISE_OK;
  });
}

}  // namespace

extern "C" {

POISE_API poise_status poise_scene_load(poise_context* ctx, const char* path, poise_scene** out) {
  return sceneWith(ctx, out, "poise_scene_load", [&](ImportIsolation isolation) {
    if (!path) throw Error(ErrorCode::InvalidArgument, "poise_scene_load: path is NULL");
    return readScene(path, isolation);
  });
}

POISE_API poise_status poise_scene_load_memory(poise_context* ctx, const void* data, size_t size,
                                               const char* format_hint, poise_scene** out) {
  return sceneWith(ctx, out, "poise_scene_load_memory", [&](ImportIsolation isolation) {
    if (!data || size == 0) throw Error(ErrorCode::InvalidArgument, "poise_scene_load_memory: data is NULL or empty");
    if (!format_hint) throw Error(ErrorCode::InvalidArgument, "poise_scene_load_memory: format_hint is NULL");
    return readSceneFromMemory(data, size, format_hint, isolation);
  });
}

POISE_API poise_status poise_scene_destroy(poise_scene* handle) {
  if (!handle) return POISE_OK;
  return guarded(ownerContext(handle).get(), __func__, [&]() -> poise_status {
    if (!HandleRegistry::instance().remove(reinterpret_cast<uintptr_t>(handle), HandleKind::Scene))
      return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, "poise_scene_destroy: not a live scene handle");
    return POISE_OK;
  });
}

POISE_API poise_status poise_scene_get_info(const poise_scene* handle, poise_scene_info* info) {
  SceneCall call;
  if (poise_status s = openScene(handle, "poise_scene_get_info", call)) return s;
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_scene_get_info: info is NULL");
    const Scene& sc = *call.scene;
    const SourceScene& s = *sc.scene;
    poise_scene_info f{};
    f.struct_size = sizeof f;
    f.bone_count = static_cast<int32_t>(s.skeleton.bones.size());
    f.animation_count = static_cast<int32_t>(s.animations.size());
    f.mesh_count = static_cast<int32_t>(s.meshes.size());
    for (const SourceMesh& m : s.meshes) f.skinned_mesh_count += !m.joints.empty();
    f.humanoid = sc.humanoid ? 1 : 0;
    f.declared_unit = s.declared_unit;
    copyString(f.format, sizeof f.format, s.format);
    copyString(f.bone_map, sizeof f.bone_map, sc.humanoid ? sc.map.name : std::string());
    copyString(f.not_humanoid, sizeof f.not_humanoid, sc.not_humanoid);
    if (!writeInfo(f, info, kSceneInfoV1))
      return structSizeError(call.ctx.get(), "poise_scene_get_info: info", info->struct_size, kSceneInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_scene_get_animation(const poise_scene* handle, int32_t index, poise_animation_info* info) {
  SceneCall call;
  if (poise_status s = openScene(handle, "poise_scene_get_animation", call)) return s;
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_scene_get_animation: info is NULL");
    const auto& anims = call.scene->scene->animations;
    if (index < 0 || index >= static_cast<int32_t>(anims.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE,
                  "poise_scene_get_animation: index " + std::to_string(index) + " is not in [0, " +
                      std::to_string(anims.size()) + ")");
    poise_animation_info f{};
    f.struct_size = sizeof f;
    f.index = index;
    f.duration = anims[index].duration;
    f.channel_count = static_cast<int32_t>(anims[index].channels.size());
    copyString(f.name, sizeof f.name, anims[index].name);
    f.frame_rate = sourceFrameRate(anims[index]);
    f.frame_count = framesAt(anims[index], f.frame_rate);
    f.morph_channel_count = static_cast<int32_t>(anims[index].morph_channels.size());
    if (!writeInfo(f, info, kAnimationInfoV1))
      return structSizeError(call.ctx.get(), "poise_scene_get_animation: info", info->struct_size, kAnimationInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_scene_get_bone(const poise_scene* handle, int32_t index, poise_bone_info* info) {
  SceneCall call;
  if (poise_status s = openScene(handle, "poise_scene_get_bone", call)) return s;
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_scene_get_bone: info is NULL");
    const SourceScene& s = *call.scene->scene;
    if (index < 0 || index >= static_cast<int32_t>(s.skeleton.bones.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE, "poise_scene_get_bone: index " + std::to_string(index) +
                                                                " is not in [0, " + std::to_string(s.skeleton.bones.size()) + ")");
    poise_bone_info f{};
    f.struct_size = sizeof f;
    f.index = index;
    f.parent = s.skeleton.bones[index].parent;
    f.is_joint = index < static_cast<int32_t>(s.is_joint.size()) && s.is_joint[index] ? 1 : 0;
    copyString(f.name, sizeof f.name, s.skeleton.bones[index].name);
    if (!writeInfo(f, info, kBoneInfoV1))
      return structSizeError(call.ctx.get(), "poise_scene_get_bone: info", info->struct_size, kBoneInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_scene_load_clip(const poise_scene* handle, const poise_import_def* def, poise_clip** out) {
  if (out) *out = nullptr;
  SceneCall call;
  if (poise_status s = openScene(handle, "poise_scene_load_clip", call)) return s;
  if (!call.ctx) return fail(nullptr, POISE_ERROR_INVALID_HANDLE, "poise_scene_load_clip: the scene's context is gone");
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!out) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_scene_load_clip: out is NULL");
    return makeClip(call.ctx, call.scene->scene, def, out, "poise_scene_load_clip");
  });
}

}  // extern "C"
