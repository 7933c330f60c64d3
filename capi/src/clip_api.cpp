// Clips: import + retarget, and read-only views of the rig and reference they hold.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>

#include "capi_objects.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget_report.hpp"

using namespace poise;
using namespace poise::capi;

namespace {

constexpr size_t kImportDefV1 = offsetof(poise_import_def, bone_map_file);  // 0.1.0's first layout
constexpr size_t kClipInfoV1 = offsetof(poise_clip_info, animation_index);
constexpr size_t kLinkBonesV1 = sizeof(poise_link_bones);
constexpr size_t kRigInfoV1 = sizeof(poise_rig_info);
constexpr size_t kLinkInfoV1 = sizeof(poise_link_info);
constexpr size_t kContactInfoV1 = sizeof(poise_contact_info);

// Resolves a clip handle and the context its errors go to. Returns a status != OK (already
// recorded) when the handle is bad.
poise_status loadWith(poise_context* handle, const poise_import_def* def, poise_clip** out, const char* fn,
                      const std::function<SourceScene(ImportIsolation)>& read) {
  if (out) *out = nullptr;
  std::shared_ptr<Context> ctx;
  if (poise_status s = openContext(handle, fn, ctx)) return s;
  return guarded(ctx.get(), fn, [&]() -> poise_status {
    if (!out) return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": out is NULL");
    if (def && (def->struct_size < kImportDefV1 || def->struct_size > sizeof(poise_import_def)))
      return structSizeError(ctx.get(), std::string(fn) + ": def", def->struct_size, kImportDefV1, sizeof(poise_import_def));
    return makeClip(ctx, std::make_shared<const SourceScene>(read(ctx->import_isolation)), def, out, fn);
  });
}

void put3(double* dst, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) dst[i] = v[i];
}

}  // namespace

extern "C" {

POISE_API void poise_import_def_default(poise_import_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->animation_index = 0;
  def->animation_name = nullptr;
  def->sample_rate = 60.0;
  def->total_mass = 0.0;  // from the stature
  def->unit_scale = 0.0;
  def->bone_map_file = nullptr;
  def->bone_map_json = nullptr;
}

POISE_API poise_status poise_clip_load(poise_context* ctx, const char* path, const poise_import_def* def,
                                       poise_clip** out) {
  return loadWith(ctx, def, out, "poise_clip_load", [&](ImportIsolation isolation) {
    if (!path) throw Error(ErrorCode::InvalidArgument, "poise_clip_load: path is NULL");
    return readScene(path, isolation);
  });
}

POISE_API poise_status poise_clip_load_memory(poise_context* ctx, const void* data, size_t size,
                                              const char* format_hint, const poise_import_def* def,
                                              poise_clip** out) {
  return loadWith(ctx, def, out, "poise_clip_load_memory", [&](ImportIsolation isolation) {
    if (!data || size == 0) throw Error(ErrorCode::InvalidArgument, "poise_clip_load_memory: data is NULL or empty");
    if (!format_hint) throw Error(ErrorCode::InvalidArgument, "poise_clip_load_memory: format_hint is NULL");
    return readSceneFromMemory(data, size, format_hint, isolation);
  });
}

POISE_API poise_status poise_clip_destroy(poise_clip* handle) {
  if (!handle) return POISE_OK;
  return guarded(ownerContext(handle).get(), "poise_clip_destroy", [&]() -> poise_status {
    if (!HandleRegistry::instance().remove(reinterpret_cast<uintptr_t>(handle), HandleKind::Clip))
      return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, "poise_clip_destroy: not a live clip handle");
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_info(const poise_clip* handle, poise_clip_info* info) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_info", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_get_info", [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_info: info is NULL");
    const Clip& c = *call.clip;
    poise_clip_info f{};
    f.struct_size = sizeof f;
    f.frame_count = c.retarget.reference.frames();
    f.frame_rate = 1.0 / c.retarget.reference.dt();
    f.duration = c.retarget.reference.duration();
    f.source_bone_count = static_cast<int32_t>(c.source.skeleton.bones.size());
    f.unmapped_bone_count = static_cast<int32_t>(c.retarget.unmapped_bones.size());
    f.unit_scale = c.source.unit_scale;
    f.ground_offset = c.retarget.ground_offset;
    f.retarget_max_mm = c.retarget.quality.max_mm;
    f.retarget_rms_mm = c.retarget.quality.rms_mm;
    copyString(f.bone_map, sizeof f.bone_map, c.retarget.map.name);
    copyString(f.unit_name, sizeof f.unit_name, c.source.unit_name);
    copyString(f.animation_name, sizeof f.animation_name, c.source.animation_name);
    f.animation_index = c.animation_index;
    f.animation_count = c.scene ? static_cast<int32_t>(c.scene->animations.size()) : 1;
    f.mesh_count = c.scene ? static_cast<int32_t>(c.scene->meshes.size()) : 0;
    f.warning_count = static_cast<int32_t>(c.retarget.warnings.size());
    f.mass_from_stature = c.retarget.mass_from_stature ? 1 : 0;
    if (c.scene && c.animation_index >= 0 && c.animation_index < static_cast<int>(c.scene->animations.size())) {
      const SourceAnimation& a = c.scene->animations[c.animation_index];
      f.source_frame_rate = sourceFrameRate(a);
      f.source_frame_count = framesAt(a, f.source_frame_rate);
      f.source_duration = std::max(0.0, a.duration - animationStart(a));
    }
    if (!writeInfo(f, info, kClipInfoV1))
      return structSizeError(call.ctx.get(), "poise_clip_get_info: info", info->struct_size, kClipInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_rig(const poise_clip* handle, poise_rig_info* info) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_rig", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_get_rig", [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_rig: info is NULL");
    const Rig& rig = call.clip->retarget.rig;
    poise_rig_info f{};
    f.struct_size = sizeof f;
    f.link_count = static_cast<int32_t>(rig.links.size());
    f.joint_count = static_cast<int32_t>(rig.joints.size());
    f.contact_count = static_cast<int32_t>(rig.contacts.size());
    f.dof = rig.dof();
    f.total_mass = rig.total_mass;
    f.height = rig.height;
    put3(f.rest_com, rig.restCom());
    if (!writeInfo(f, info, kRigInfoV1))
      return structSizeError(call.ctx.get(), "poise_clip_get_rig: info", info->struct_size, kRigInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_link(const poise_clip* handle, int32_t link, poise_link_info* info) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_link", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_get_link", [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_link: info is NULL");
    const Rig& rig = call.clip->retarget.rig;
    if (link < 0 || link >= static_cast<int32_t>(rig.links.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE,
                  "poise_clip_get_link: link " + std::to_string(link) + " is not in [0, " +
                      std::to_string(rig.links.size()) + ")");
    const RigLink& l = rig.links[link];
    poise_link_info f{};
    f.struct_size = sizeof f;
    f.index = link;
    f.parent = l.parent;
    f.shape = l.shape.kind == Shape::Kind::Box ? POISE_SHAPE_BOX : POISE_SHAPE_CAPSULE;
    f.mass = l.mass;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f.inertia[3 * r + c] = l.inertia(r, c);
    put3(f.shape_size, l.shape.size);
    f.shape_orientation[0] = l.shape.orientation.w();
    f.shape_orientation[1] = l.shape.orientation.x();
    f.shape_orientation[2] = l.shape.orientation.y();
    f.shape_orientation[3] = l.shape.orientation.z();
    put3(f.rest_com, l.rest_com);
    if (link > 0) {
      put3(f.joint_anchor_child, rig.joints[link - 1].anchor_child);
      put3(f.joint_anchor_parent, rig.joints[link - 1].anchor_parent);
    }
    copyString(f.name, sizeof f.name, l.name);
    if (!writeInfo(f, info, kLinkInfoV1))
      return structSizeError(call.ctx.get(), "poise_clip_get_link: info", info->struct_size, kLinkInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_contact(const poise_clip* handle, int32_t contact, poise_contact_info* info) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_contact", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_get_contact", [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_contact: info is NULL");
    const Rig& rig = call.clip->retarget.rig;
    if (contact < 0 || contact >= static_cast<int32_t>(rig.contacts.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE,
                  "poise_clip_get_contact: contact " + std::to_string(contact) + " is not in [0, " +
                      std::to_string(rig.contacts.size()) + ")");
    const ContactPoint& c = rig.contacts[contact];
    poise_contact_info f{};
    f.struct_size = sizeof f;
    f.link = c.link;
    put3(f.body_point, c.body_point);
    copyString(f.name, sizeof f.name, c.name);
    if (!writeInfo(f, info, kContactInfoV1))
      return structSizeError(call.ctx.get(), "poise_clip_get_contact: info", info->struct_size, kContactInfoV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_reference(const poise_clip* handle, double* buffer, size_t capacity,
                                                size_t* required) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_reference", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_get_reference", [&]() -> poise_status {
    const LinkTrajectory& ref = call.clip->retarget.reference;
    const size_t need = static_cast<size_t>(ref.frames()) * kLinkCount * 7;
    if (required) *required = need;
    if (!buffer) return POISE_OK;
    if (capacity < need)
      return fail(call.ctx.get(), POISE_ERROR_BUFFER_TOO_SMALL,
                  "poise_clip_get_reference: capacity " + std::to_string(capacity) + " < " + std::to_string(need));
    double* o = buffer;
    for (int t = 0; t < ref.frames(); ++t)
      for (int l = 0; l < kLinkCount; ++l) {
        const LinkPose& p = ref.pose(t, l);
        *o++ = p.p.x(); *o++ = p.p.y(); *o++ = p.p.z();
        *o++ = p.q.w(); *o++ = p.q.x(); *o++ = p.q.y(); *o++ = p.q.z();
      }
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_unmapped_bone(const poise_clip* handle, int32_t index, const char** name) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_unmapped_bone", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_get_unmapped_bone", [&]() -> poise_status {
    if (!name) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_unmapped_bone: name is NULL");
    *name = nullptr;
    const auto& bones = call.clip->retarget.unmapped_bones;
    if (index < 0 || index >= static_cast<int32_t>(bones.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE, "poise_clip_get_unmapped_bone: index out of range");
    *name = bones[index].c_str();
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_link_bones(const poise_clip* handle, int32_t link, poise_link_bones* info) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_link_bones", call)) return s;
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!info) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_link_bones: info is NULL");
    if (link < 0 || link >= kLinkCount)
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE,
                  "poise_clip_get_link_bones: link " + std::to_string(link) + " is not in [0, 20)");
    const Clip& c = *call.clip;
    const ResolvedBoneMap r = resolveBoneMap(c.source.skeleton, c.retarget.map);
    auto nameOf = [&](int b) { return b < 0 ? std::string() : c.source.skeleton.bones[b].name; };
    poise_link_bones f{};
    f.struct_size = sizeof f;
    f.link = link;
    f.joint_bone = r.joint[link];
    f.driver_bone = r.driver[link];
    f.end_bone = r.end[link];
    f.toward_bone = r.toward[link];
    f.toward_fraction = r.fraction[link];
    copyString(f.link_name, sizeof f.link_name, linkName(link));
    copyString(f.joint, sizeof f.joint, nameOf(r.joint[link]));
    copyString(f.driver, sizeof f.driver, nameOf(r.driver[link]));
    copyString(f.end, sizeof f.end, nameOf(r.end[link]));
    copyString(f.toward, sizeof f.toward, nameOf(r.toward[link]));
    if (!writeInfo(f, info, kLinkBonesV1))
      return structSizeError(call.ctx.get(), "poise_clip_get_link_bones: info", info->struct_size, kLinkBonesV1, sizeof f);
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_bone_map_json(const poise_clip* handle, const char** json) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_bone_map_json", call)) return s;
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!json) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_bone_map_json: json is NULL");
    *json = call.clip->bone_map_json.c_str();
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_write_bone_map(const poise_clip* handle, const char* path) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_write_bone_map", call)) return s;
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!path || !*path) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_write_bone_map: path is NULL or empty");
    writeOutputFile(path, call.clip->bone_map_json + "\n", call.clip->inputs, "the bone map");
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_get_warning(const poise_clip* handle, int32_t index, const char** text) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_get_warning", call)) return s;
  return guarded(call.ctx.get(), __func__, [&]() -> poise_status {
    if (!text) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_get_warning: text is NULL");
    *text = nullptr;
    const auto& w = call.clip->retarget.warnings;
    if (index < 0 || index >= static_cast<int32_t>(w.size()))
      return fail(call.ctx.get(), POISE_ERROR_OUT_OF_RANGE, "poise_clip_get_warning: index out of range");
    *text = w[index].c_str();
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_check_output(const poise_clip* handle, const char* path) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_check_output", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_check_output", [&]() -> poise_status {
    if (!path || !*path) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_check_output: path is NULL or empty");
    call.clip->inputs.refuse(path, "an output");
    return POISE_OK;
  });
}

POISE_API poise_status poise_clip_write_report(const poise_clip* handle, const char* path) {
  ClipCall call;
  if (poise_status s = openClip(handle, "poise_clip_write_report", call)) return s;
  return guarded(call.ctx.get(), "poise_clip_write_report", [&]() -> poise_status {
    if (!path || !*path) return fail(call.ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_clip_write_report: path is NULL or empty");
    const Clip& c = *call.clip;
    writeOutputFile(path, retargetReportJson(c.source, c.retarget, c.ragdoll ? &*c.ragdoll : nullptr), c.inputs,
                    "the report");
    return POISE_OK;
  });
}

}  // extern "C"
