// `poise info`: a file's skeleton, animations, detected bone map, the mapping per rig link,
// the bones left over and the rig, as text or (--json) one JSON object.
#include <cstdio>
#include <string>
#include <vector>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "json_text.hpp"
#include "result_printing.hpp"

namespace poise_cli {
namespace {

const OptionGroup kInfoOptions = {
    "info",
    {{"--json", nullptr, nullptr, "print the same as one JSON object"},
     {"--map-template", nullptr, "OUT.json", "write the bone map chosen as an editable map file (for --map)"}}};

// The bone map chosen, as a file to edit and give back with --map; the clip's warnings.
int writeMapTemplate(poise_context* ctx, const poise_clip* clip, const std::string& path, bool json) {
  if (path.empty() || !clip) return 0;
  if (poise_status s = poise_clip_write_bone_map(clip, path.c_str())) return failWith(ctx, s);
  if (!json) std::printf("bone map template written to %s\n", path.c_str());
  return 0;
}
std::string massAndWarningsJson(const poise_clip* clip, const poise_clip_info& ci) {
  poise_rig_info rig;
  rig.struct_size = sizeof rig;
  poise_clip_get_rig(clip, &rig);
  char num[64];
  std::snprintf(num, sizeof num, "%.9g", rig.total_mass);
  std::string j = ",\"total_mass_kg\":" + std::string(num) + ",\"mass_from_stature\":" +
                  (ci.mass_from_stature ? "true" : "false") + ",\"warnings\":[";
  for (int32_t i = 0; i < ci.warning_count; ++i) {
    const char* text = nullptr;
    if (!poise_clip_get_warning(clip, i, &text)) j += std::string(i ? "," : "") + jsonString(text);
  }
  return j + "]";
}
void printWarnings(const poise_clip* clip, int32_t count) {
  for (int32_t i = 0; i < count; ++i) {
    const char* text = nullptr;
    if (!poise_clip_get_warning(clip, i, &text)) std::printf("warning: %s\n", text);
  }
}

void printMapping(const poise_clip* clip) {
  std::printf("\n%-12s %-24s %-24s %s\n", "link", "joint bone", "driver bone", "end bone / joint placement");
  for (int32_t l = 0; l < 20; ++l) {
    poise_link_bones lb;
    lb.struct_size = sizeof lb;
    if (poise_clip_get_link_bones(clip, l, &lb)) continue;
    std::printf("%-12s %-24s %-24s", lb.link_name, lb.joint, lb.driver);
    if (lb.end[0]) std::printf(" end %s", lb.end);
    if (lb.toward[0]) std::printf(" %.2f of the way to %s", lb.toward_fraction, lb.toward);
    std::printf("\n");
  }
}

void printRig(const poise_clip* clip) {
  poise_rig_info rig;
  rig.struct_size = sizeof rig;
  poise_clip_get_rig(clip, &rig);
  std::printf("\n%-12s %-12s %8s  %-8s %s\n", "link", "parent", "mass kg", "shape", "size m");
  for (int32_t l = 0; l < rig.link_count; ++l) {
    poise_link_info li;
    li.struct_size = sizeof li;
    if (poise_clip_get_link(clip, l, &li)) continue;
    poise_link_info parent;
    parent.struct_size = sizeof parent;
    const char* pname = li.parent >= 0 && !poise_clip_get_link(clip, li.parent, &parent) ? parent.name : "-";
    std::printf("%-12s %-12s %8.3f  %-8s %.3f %.3f %.3f\n", li.name, pname, li.mass,
                li.shape == POISE_SHAPE_BOX ? "box" : "capsule", li.shape_size[0], li.shape_size[1],
                li.shape_size[2]);
  }
}

int runInfo(const Invocation& inv) {
  if (inv.positionals.size() != 1) return usageError(inv, "one input file, IN");
  const std::string& input = inv.positionals[0];
  InputSettings in;
  if (!readInputSettings(inv, in)) return 2;
  if (in.all_animations()) in.anim.clear();  // every animation is listed; the mapping is the first's
  const bool json = inv.has("--json");
  std::string map_template;
  if (!readString(inv, "--map-template", map_template)) return 2;
  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  SceneHandle scene;
  if (poise_status s = poise_scene_load(ctx.get(), input.c_str(), receive(scene))) return failWith(ctx.get(), s);
  poise_scene_info si;
  si.struct_size = sizeof si;
  poise_scene_get_info(scene.get(), &si);
  int rc = 0;
  ClipHandle clip;
  std::string clip_error;
  if (si.humanoid || !in.map.empty()) {
    const poise_import_def def = importDef(scene.get(), in);
    if (poise_status s = poise_scene_load_clip(scene.get(), &def, receive(clip))) {
      clip_error = std::string(poise_last_error(ctx.get())) + " (" + poise_status_name(s) + ")";
      rc = 1;
    }
  } else {
    clip_error = std::string(si.not_humanoid) + " (POISE_ERROR_NOT_HUMANOID)";
    rc = 1;
  }
  poise_clip_info ci;
  ci.struct_size = sizeof ci;
  if (clip) poise_clip_get_info(clip.get(), &ci);
  if (int written = writeMapTemplate(ctx.get(), clip.get(), map_template, json)) return written;

  if (json) {
    std::string j = "{\"file\":" + jsonString(input.c_str()) + ",\"format\":" + jsonString(si.format);
    char num[64];
    std::snprintf(num, sizeof num, "%.9g", si.declared_unit);
    j += ",\"declared_unit\":" + std::string(num) + ",\"meshes\":" + std::to_string(si.mesh_count) +
         ",\"skinned_meshes\":" + std::to_string(si.skinned_mesh_count) + ",\"bones\":[";
    for (int32_t i = 0; i < si.bone_count; ++i) {
      poise_bone_info bi;
      bi.struct_size = sizeof bi;
      if (poise_scene_get_bone(scene.get(), i, &bi)) continue;
      j += std::string(i ? "," : "") + "{\"name\":" + jsonString(bi.name) + ",\"parent\":" + std::to_string(bi.parent) +
           ",\"joint\":" + (bi.is_joint ? "true" : "false") + "}";
    }
    j += "],\"animations\":[";
    for (int32_t i = 0; i < si.animation_count; ++i) {
      poise_animation_info ai;
      ai.struct_size = sizeof ai;
      if (poise_scene_get_animation(scene.get(), i, &ai)) continue;
      std::snprintf(num, sizeof num, "%.6g", ai.duration);
      char rate[32];
      std::snprintf(rate, sizeof rate, "%.9g", ai.frame_rate);
      j += std::string(i ? "," : "") + "{\"index\":" + std::to_string(i) + ",\"name\":" + jsonString(ai.name) +
           ",\"duration\":" + num + ",\"frame_rate\":" + rate + ",\"frames\":" + std::to_string(ai.frame_count) +
           ",\"channels\":" + std::to_string(ai.channel_count) +
           ",\"morph_channels\":" + std::to_string(ai.morph_channel_count) + "}";
    }
    j += "],\"humanoid\":" + std::string(si.humanoid ? "true" : "false") + ",\"detected_bone_map\":" +
         jsonString(si.bone_map);
    if (!si.humanoid) j += ",\"not_humanoid\":" + jsonString(si.not_humanoid);
    if (clip) {
      poise_rig_info rig;
      rig.struct_size = sizeof rig;
      poise_clip_get_rig(clip.get(), &rig);
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    ",\"clip\":{\"animation\":%s,\"animation_index\":%d,\"frames\":%d,\"rate\":%g,"
                    "\"source_frames\":%d,\"source_rate\":%.9g,\"bone_map\":%s,\"unit\":%s,\"unit_scale\":%.9g,\"rig_height_m\":%.6g,"
                    "\"retarget_rms_mm\":%.6g,\"retarget_max_mm\":%.6g,\"mapping\":{",
                    jsonString(ci.animation_name).c_str(), ci.animation_index, ci.frame_count, ci.frame_rate,
                    ci.source_frame_count, ci.source_frame_rate, jsonString(ci.bone_map).c_str(), jsonString(ci.unit_name).c_str(), ci.unit_scale, rig.height,
                    ci.retarget_rms_mm, ci.retarget_max_mm);
      j += buf;
      for (int32_t l = 0; l < 20; ++l) {
        poise_link_bones lb;
        lb.struct_size = sizeof lb;
        if (poise_clip_get_link_bones(clip.get(), l, &lb)) continue;
        j += std::string(l ? "," : "") + jsonString(lb.link_name) + ":{\"joint\":" + jsonString(lb.joint) +
             ",\"driver\":" + jsonString(lb.driver) + ",\"end\":" + jsonString(lb.end) +
             ",\"toward\":" + jsonString(lb.toward) + "}";
      }
      j += "},\"unused_bones\":[";
      for (int32_t i = 0; i < ci.unmapped_bone_count; ++i) {
        const char* name = nullptr;
        if (!poise_clip_get_unmapped_bone(clip.get(), i, &name)) j += std::string(i ? "," : "") + jsonString(name);
      }
      j += "]" + massAndWarningsJson(clip.get(), ci) + "}";
    }
    if (!clip_error.empty()) j += ",\"error\":" + jsonString(clip_error.c_str());
    j += "}";
    std::printf("%s\n", j.c_str());
  } else {
    std::printf("file: %s (%s), %d bones, %d meshes (%d skinned)", input.c_str(), si.format, si.bone_count,
                si.mesh_count, si.skinned_mesh_count);
    if (si.declared_unit > 0) std::printf(", declares %.6g m per unit", si.declared_unit);
    std::printf("\nanimations: %d\n", si.animation_count);
    for (int32_t i = 0; i < si.animation_count; ++i) {
      poise_animation_info ai;
      ai.struct_size = sizeof ai;
      if (poise_scene_get_animation(scene.get(), i, &ai)) continue;
      std::printf("  %2d  %-32s %8.3f s  %6g Hz %6d frames  %d channels", i, ai.name[0] ? ai.name : "(unnamed)",
                  ai.duration, ai.frame_rate, ai.frame_count, ai.channel_count);
      if (ai.morph_channel_count > 0)
        std::printf(", %d morph weight channel%s", ai.morph_channel_count, ai.morph_channel_count > 1 ? "s" : "");
      std::printf("\n");
    }
    std::printf("skeleton (* = skin joint or animated):\n");
    std::vector<int> depth(static_cast<size_t>(si.bone_count), 0);
    for (int32_t i = 0; i < si.bone_count; ++i) {
      poise_bone_info bi;
      bi.struct_size = sizeof bi;
      if (poise_scene_get_bone(scene.get(), i, &bi)) continue;
      depth[i] = bi.parent >= 0 && bi.parent < i ? depth[bi.parent] + 1 : 0;
      std::printf("  %*s%s%s\n", 2 * depth[i], "", bi.name, bi.is_joint ? " *" : "");
    }
    if (si.humanoid) std::printf("detected bone map: %s\n", si.bone_map);
    else std::printf("not a humanoid: %s\n", si.not_humanoid);
    if (clip) {
      std::printf("\n");
      printClipSummary(clip.get());
      printWarnings(clip.get(), ci.warning_count);
      printMapping(clip.get());
      if (ci.unmapped_bone_count > 0) {
        std::printf("\nbones merged into a link or left over:");
        for (int32_t i = 0; i < ci.unmapped_bone_count; ++i) {
          const char* name = nullptr;
          if (!poise_clip_get_unmapped_bone(clip.get(), i, &name)) std::printf(" %s", name);
        }
        std::printf("\n");
      }
      printRig(clip.get());
    }
    if (!clip_error.empty()) std::fprintf(stderr, "poise: %s\n", clip_error.c_str());
  }
  return rc;
}

}  // namespace

const Command kInfoCommand = {
    "info",
    "print a file's skeleton, animations, bone map, mapping and rig",
    "info IN [options]",
    "Print the file's skeleton, animations (each with its own frame rate, the most common key\n"
    "interval, its frame count and duration), detected bone map, the mapping per rig link, the\n"
    "bones left over and the rig (--json: the same as one JSON object). --map-template OUT.json\n"
    "writes the map chosen as a bone map file to edit and give back with --map.\n",
    {&kInputOptions, &kInfoOptions},
    runInfo};

}  // namespace poise_cli
