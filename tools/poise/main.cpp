// The `poise` command: the asset-pipeline face of Poise. It uses only the public C API, so
// everything it can do an engine plugin can do too.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "poise.h"
#include "../common/openblas_kernel.hpp"
#include "batch.hpp"
#include "validate_command.hpp"

namespace {

const char* kUsage =
    "usage: poise <command> [options]\n"
    "\n"
    "commands:\n"
    "  clean [IN] [--anim NAME|INDEX] [--map MAP.json] [-o OUT.glb] [--report R.json]\n"
    "        [--range START:END] [--cyclic] [--method penalty|relaxation] [--no-scaling]\n"
    "        [--friction MU] [--max-iterations N] [--max-seconds S] [--mass KG]\n"
    "        [--cyclic-offset YAW_DEG,DX,DZ] [--schedule P1,P2,...] [--keep-ground] [--quiet]\n"
    "        [--validate [--cycles N] [--substeps N] [--pd-hz F] [--no-self-collision]]\n"
    "        [--html OUT.html]\n"
    "        import IN (default: the bundled CMU 01_01 jump), retarget it, optimize it into a\n"
    "        physically valid motion and write the JSON report (default: <name>.report.json);\n"
    "        -o also writes the cleaned motion on the source skeleton as glTF binary\n"
    "        (--rig-skeleton: the rig itself, a box per link, for debugging); --html writes\n"
    "        a self-contained HTML report that plays the input beside the cleaned motion,\n"
    "        with the contact, hand-of-god, torque and solver plots (opens offline).\n"
    "        START and END are seconds of the clip; with --cyclic the range's last frame is\n"
    "        the first frame of the next cycle, unless --cyclic-offset gives the rotation about\n"
    "        vertical (degrees) and translation (m) between cycles; then every frame of the\n"
    "        range is optimized. The range is moved so its lowest foot corner touches the\n"
    "        ground, unless --keep-ground keeps the whole clip's ground. --schedule gives rho\n"
    "        (penalty, default 1e3,1e5,1e6,1e7) or alpha (relaxation, default 1e-4,...,1e-8) per\n"
    "        continuation step. --validate plays the result on the Bullet ragdoll (see validate)\n"
    "        and adds its \"bullet\" section to the report.\n"
    "  retarget IN [--anim NAME|INDEX] [--map MAP.json] [-o OUT.glb [--rig-skeleton]]\n"
    "        [--report R.json] [--mass KG]\n"
    "        import and retarget only: -o writes the retargeted reference on the source\n"
    "        skeleton as glTF binary (a preview of the mapping); the report holds the rig and\n"
    "        the reference (written by default when there is no -o)\n"
    "  info IN [--json] [--anim NAME|INDEX] [--map MAP.json] [--mass KG]\n"
    "        print the file's skeleton, animations, detected bone map, the mapping per rig\n"
    "        link, the bones left over and the rig (--json: the same as one JSON object)\n"
    ;
const char* kUsageTail =
    "  version\n"
    "        print the library version\n"
    "\n"
    "--anim takes an animation's name or, when no animation has that name, its index.\n"
    "--map takes a bone map JSON file (docs/ARCHITECTURE.md, \"Bone map files\"), which\n"
    "overrides detection.\n"
    "\n"
    "exit codes:\n"
    "  0  done: every clip solved (clean, batch), or the command succeeded\n"
    "  1  a file could not be processed or a solve did not reach an optimum (its report is\n"
    "     still written, with its status); batch: at least one clip failed\n"
    "  2  bad usage: unknown command or option, missing argument, unreadable IN_DIR\n"
    "  130  batch: interrupted (SIGINT/SIGTERM); clips not run are listed as interrupted\n";

void printUsage(std::FILE* to = stderr) {
  std::fputs(kUsage, to);
  std::fputs(poise_cli::kValidateUsage, to);
  std::fputs(poise_cli::kBatchUsage, to);
  std::fputs(kUsageTail, to);
}

struct Args {
  std::string command, input, report, output, anim, map, html;
  bool json = false, rig_skeleton = false;
  double mass = 70.0;
  double range_start = 0.0, range_end = 0.0;
  bool cyclic = false, scaling = true, quiet = false, keep_ground = false, validate = false;
  poise_cli::RagdollFlags ragdoll;
  int method = POISE_METHOD_PENALTY;
  double friction = 0.0;  // 0: library default
  int max_iterations = 0;
  std::vector<double> schedule;  // empty: the method's default
  double max_seconds = 0.0;
  bool given_offset = false;
  double yaw_deg = 0.0, dx = 0.0, dz = 0.0;
};

bool number(const std::string& v, double& out) {
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  return end && !*end && !v.empty();
}

bool parse(int argc, char** argv, Args& a) {
  if (argc < 2) return false;
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&](std::string& v) {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    std::string v;
    if (s == "--report") {
      if (!next(a.report)) return false;
    } else if (s == "--html") {
      if (!next(a.html)) return false;
    } else if (s == "--anim") {
      if (!next(a.anim)) return false;
    } else if (s == "--map") {
      if (!next(a.map)) return false;
    } else if (s == "--json") {
      a.json = true;
    } else if (s == "--rig-skeleton") {
      a.rig_skeleton = true;
    } else if (s == "--mass") {
      if (!next(v) || !number(v, a.mass)) return false;
    } else if (s == "-o" || s == "--output") {
      if (!next(a.output)) return false;
    } else if (s == "--range") {
      if (!next(v)) return false;
      const size_t colon = v.find(':');
      if (colon == std::string::npos || !number(v.substr(0, colon), a.range_start) ||
          !number(v.substr(colon + 1), a.range_end) || a.range_end <= a.range_start)
        return false;
    } else if (s == "--cyclic") {
      a.cyclic = true;
    } else if (s == "--cyclic-offset") {
      if (!next(v) || std::sscanf(v.c_str(), "%lf,%lf,%lf", &a.yaw_deg, &a.dx, &a.dz) != 3) return false;
      a.given_offset = a.cyclic = true;
    } else if (s == "--no-scaling") {
      a.scaling = false;
    } else if (s == "--keep-ground") {
      a.keep_ground = true;
    } else if (s == "--validate") {
      a.validate = true;
    } else if (s == "--cycles" || s == "--substeps") {
      double n;
      if (!next(v) || !number(v, n) || n < 1 || n > 1000 || n != static_cast<int>(n)) return false;
      (s == "--cycles" ? a.ragdoll.cycles : a.ragdoll.substeps) = static_cast<int>(n);
    } else if (s == "--pd-hz") {
      if (!next(v) || !number(v, a.ragdoll.pd_hz) || a.ragdoll.pd_hz < 0) return false;
    } else if (s == "--no-self-collision") {
      a.ragdoll.no_self_collision = true;
    } else if (s == "--quiet") {
      a.quiet = true;
    } else if (s == "--method") {
      if (!next(v) || (v != "penalty" && v != "relaxation")) return false;
      a.method = v == "penalty" ? POISE_METHOD_PENALTY : POISE_METHOD_RELAXATION;
    } else if (s == "--friction") {
      if (!next(v) || !number(v, a.friction)) return false;
    } else if (s == "--max-iterations") {
      double n;
      if (!next(v) || !number(v, n) || n < 1) return false;
      a.max_iterations = static_cast<int>(n);
    } else if (s == "--max-seconds") {
      if (!next(v) || !number(v, a.max_seconds)) return false;
    } else if (s == "--schedule") {  // rho or alpha per continuation step, comma-separated
      if (!next(v)) return false;
      a.schedule.clear();
      size_t pos = 0;
      while (pos <= v.size()) {
        const size_t comma = std::min(v.find(',', pos), v.size());
        double x;
        if (!number(v.substr(pos, comma - pos), x) || !(x > 0.0) || a.schedule.size() >= POISE_MAX_SCHEDULE) return false;
        a.schedule.push_back(x);
        pos = comma + 1;
      }
    } else if (!s.empty() && s[0] == '-') {
      std::fprintf(stderr, "poise: unknown option '%s'\n", s.c_str());
      return false;
    } else if (a.input.empty()) {
      a.input = s;
    } else {
      return false;
    }
  }
  return true;
}

std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

void logToStderr(void*, int32_t level, const char* message) {
  if (level == POISE_LOG_ERROR) return;  // errors are printed once, from poise_last_error
  static const char* names[] = {"error", "warning", "info", "debug"};
  std::fprintf(stderr, "poise %s: %s\n", names[level < 0 || level > 3 ? 0 : level], message);
}

int failWith(poise_context* ctx, poise_status s) {
  std::fprintf(stderr, "poise: %s (%s)\n", poise_last_error(ctx), poise_status_name(s));
  return 1;
}

// --anim: a name when the file has an animation by that name, else an index.
void chooseAnimation(const poise_scene* scene, const std::string& anim, poise_import_def& def) {
  if (anim.empty()) return;
  poise_scene_info info;
  info.struct_size = sizeof info;
  if (poise_scene_get_info(scene, &info) == POISE_OK) {
    for (int32_t i = 0; i < info.animation_count; ++i) {
      poise_animation_info ai;
      ai.struct_size = sizeof ai;
      if (poise_scene_get_animation(scene, i, &ai) == POISE_OK && anim == ai.name) {
        def.animation_index = i;
        return;
      }
    }
  }
  double index;
  if (number(anim, index) && index >= 0 && index == static_cast<int32_t>(index)) def.animation_index = static_cast<int32_t>(index);
  else def.animation_name = anim.c_str();  // no such name: the library says what there is
}

poise_clip* loadFrom(poise_context* ctx, const poise_scene* scene, const Args& a, int& rc) {
  poise_import_def def;
  poise_import_def_default(&def);
  def.total_mass = a.mass;
  if (!a.map.empty()) def.bone_map_file = a.map.c_str();
  chooseAnimation(scene, a.anim, def);
  poise_clip* clip = nullptr;
  if (poise_status s = poise_scene_load_clip(scene, &def, &clip)) rc = failWith(ctx, s);
  return clip;
}

poise_clip* load(poise_context* ctx, const Args& a, int& rc) {
  poise_scene* scene = nullptr;
  if (poise_status s = poise_scene_load(ctx, a.input.c_str(), &scene)) {
    rc = failWith(ctx, s);
    return nullptr;
  }
  poise_clip* clip = loadFrom(ctx, scene, a, rc);
  poise_scene_destroy(scene);
  return clip;
}

int exportTo(poise_context* ctx, const poise_clip* clip, const std::string& out, const poise_result* result,
             bool rig_skeleton) {
  poise_export_def def;
  poise_export_def_default(&def);
  def.result = result;
  def.rig_skeleton = rig_skeleton ? 1 : 0;
  if (poise_status s = poise_clip_export_gltf(clip, out.c_str(), &def)) return failWith(ctx, s);
  std::printf("glTF: %s\n", out.c_str());
  return 0;
}

std::string jsonString(const char* s) {
  std::string out = "\"";
  for (const unsigned char* p = reinterpret_cast<const unsigned char*>(s); *p; ++p) {
    if (*p == '"' || *p == '\\') out += '\\', out += static_cast<char>(*p);
    else if (*p < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", *p);
      out += buf;
    } else out += static_cast<char>(*p);
  }
  return out + "\"";
}

void printSummary(const poise_clip* clip) {
  poise_clip_info info;
  info.struct_size = sizeof info;
  poise_rig_info rig;
  rig.struct_size = sizeof rig;
  if (poise_clip_get_info(clip, &info) || poise_clip_get_rig(clip, &rig)) return;
  std::printf("clip: %d frames at %.0f Hz (%.2f s), animation '%s'\n", info.frame_count, info.frame_rate,
              info.duration, info.animation_name);
  std::printf("skeleton: %d bones, bone map %s, unit %s (%.5f m), %d bones merged or unused\n",
              info.source_bone_count, info.bone_map, info.unit_name, info.unit_scale, info.unmapped_bone_count);
  std::printf("rig: %d links, %d DOF, %.2f m, %.1f kg; retarget joint distance max %.1f mm, RMS %.1f mm\n",
              rig.link_count, rig.dof, rig.height, rig.total_mass, info.retarget_max_mm, info.retarget_rms_mm);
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

int runInfo(poise_context* ctx, const Args& a) {
  poise_scene* scene = nullptr;
  if (poise_status s = poise_scene_load(ctx, a.input.c_str(), &scene)) return failWith(ctx, s);
  poise_scene_info si;
  si.struct_size = sizeof si;
  poise_scene_get_info(scene, &si);
  int rc = 0;
  poise_clip* clip = nullptr;
  std::string clip_error;
  if (si.humanoid || !a.map.empty()) {
    poise_import_def def;
    poise_import_def_default(&def);
    def.total_mass = a.mass;
    if (!a.map.empty()) def.bone_map_file = a.map.c_str();
    chooseAnimation(scene, a.anim, def);
    if (poise_status s = poise_scene_load_clip(scene, &def, &clip)) {
      clip_error = std::string(poise_last_error(ctx)) + " (" + poise_status_name(s) + ")";
      rc = 1;
    }
  } else {
    clip_error = std::string(si.not_humanoid) + " (POISE_ERROR_NOT_HUMANOID)";
    rc = 1;
  }
  poise_clip_info ci;
  ci.struct_size = sizeof ci;
  if (clip) poise_clip_get_info(clip, &ci);

  if (a.json) {
    std::string j = "{\"file\":" + jsonString(a.input.c_str()) + ",\"format\":" + jsonString(si.format);
    char num[64];
    std::snprintf(num, sizeof num, "%.9g", si.declared_unit);
    j += ",\"declared_unit\":" + std::string(num) + ",\"meshes\":" + std::to_string(si.mesh_count) +
         ",\"skinned_meshes\":" + std::to_string(si.skinned_mesh_count) + ",\"bones\":[";
    for (int32_t i = 0; i < si.bone_count; ++i) {
      poise_bone_info bi;
      bi.struct_size = sizeof bi;
      if (poise_scene_get_bone(scene, i, &bi)) continue;
      j += std::string(i ? "," : "") + "{\"name\":" + jsonString(bi.name) + ",\"parent\":" + std::to_string(bi.parent) +
           ",\"joint\":" + (bi.is_joint ? "true" : "false") + "}";
    }
    j += "],\"animations\":[";
    for (int32_t i = 0; i < si.animation_count; ++i) {
      poise_animation_info ai;
      ai.struct_size = sizeof ai;
      if (poise_scene_get_animation(scene, i, &ai)) continue;
      std::snprintf(num, sizeof num, "%.6g", ai.duration);
      j += std::string(i ? "," : "") + "{\"index\":" + std::to_string(i) + ",\"name\":" + jsonString(ai.name) +
           ",\"duration\":" + num + ",\"channels\":" + std::to_string(ai.channel_count) + "}";
    }
    j += "],\"humanoid\":" + std::string(si.humanoid ? "true" : "false") + ",\"detected_bone_map\":" +
         jsonString(si.bone_map);
    if (!si.humanoid) j += ",\"not_humanoid\":" + jsonString(si.not_humanoid);
    if (clip) {
      poise_rig_info rig;
      rig.struct_size = sizeof rig;
      poise_clip_get_rig(clip, &rig);
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    ",\"clip\":{\"animation\":%s,\"animation_index\":%d,\"frames\":%d,\"rate\":%g,"
                    "\"bone_map\":%s,\"unit\":%s,\"unit_scale\":%.9g,\"rig_height_m\":%.6g,"
                    "\"retarget_rms_mm\":%.6g,\"retarget_max_mm\":%.6g,\"mapping\":{",
                    jsonString(ci.animation_name).c_str(), ci.animation_index, ci.frame_count, ci.frame_rate,
                    jsonString(ci.bone_map).c_str(), jsonString(ci.unit_name).c_str(), ci.unit_scale, rig.height,
                    ci.retarget_rms_mm, ci.retarget_max_mm);
      j += buf;
      for (int32_t l = 0; l < 20; ++l) {
        poise_link_bones lb;
        lb.struct_size = sizeof lb;
        if (poise_clip_get_link_bones(clip, l, &lb)) continue;
        j += std::string(l ? "," : "") + jsonString(lb.link_name) + ":{\"joint\":" + jsonString(lb.joint) +
             ",\"driver\":" + jsonString(lb.driver) + ",\"end\":" + jsonString(lb.end) +
             ",\"toward\":" + jsonString(lb.toward) + "}";
      }
      j += "},\"unused_bones\":[";
      for (int32_t i = 0; i < ci.unmapped_bone_count; ++i) {
        const char* name = nullptr;
        if (!poise_clip_get_unmapped_bone(clip, i, &name)) j += std::string(i ? "," : "") + jsonString(name);
      }
      j += "]}";
    }
    if (!clip_error.empty()) j += ",\"error\":" + jsonString(clip_error.c_str());
    j += "}";
    std::printf("%s\n", j.c_str());
  } else {
    std::printf("file: %s (%s), %d bones, %d meshes (%d skinned)", a.input.c_str(), si.format, si.bone_count,
                si.mesh_count, si.skinned_mesh_count);
    if (si.declared_unit > 0) std::printf(", declares %.6g m per unit", si.declared_unit);
    std::printf("\nanimations: %d\n", si.animation_count);
    for (int32_t i = 0; i < si.animation_count; ++i) {
      poise_animation_info ai;
      ai.struct_size = sizeof ai;
      if (!poise_scene_get_animation(scene, i, &ai))
        std::printf("  %2d  %-32s %8.3f s  %d channels\n", i, ai.name[0] ? ai.name : "(unnamed)", ai.duration,
                    ai.channel_count);
    }
    std::printf("skeleton (* = skin joint or animated):\n");
    std::vector<int> depth(static_cast<size_t>(si.bone_count), 0);
    for (int32_t i = 0; i < si.bone_count; ++i) {
      poise_bone_info bi;
      bi.struct_size = sizeof bi;
      if (poise_scene_get_bone(scene, i, &bi)) continue;
      depth[i] = bi.parent >= 0 && bi.parent < i ? depth[bi.parent] + 1 : 0;
      std::printf("  %*s%s%s\n", 2 * depth[i], "", bi.name, bi.is_joint ? " *" : "");
    }
    if (si.humanoid) std::printf("detected bone map: %s\n", si.bone_map);
    else std::printf("not a humanoid: %s\n", si.not_humanoid);
    if (clip) {
      std::printf("\n");
      printSummary(clip);
      printMapping(clip);
      if (ci.unmapped_bone_count > 0) {
        std::printf("\nbones merged into a link or left over:");
        for (int32_t i = 0; i < ci.unmapped_bone_count; ++i) {
          const char* name = nullptr;
          if (!poise_clip_get_unmapped_bone(clip, i, &name)) std::printf(" %s", name);
        }
        std::printf("\n");
      }
      printRig(clip);
    }
    if (!clip_error.empty()) std::fprintf(stderr, "poise: %s\n", clip_error.c_str());
  }
  poise_clip_destroy(clip);
  poise_scene_destroy(scene);
  return rc;
}

int runRetarget(poise_context* ctx, Args a) {
  if (a.report.empty() && a.output.empty()) a.report = stem(a.input) + ".report.json";
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  printSummary(clip);
  if (!a.output.empty()) rc = exportTo(ctx, clip, a.output, nullptr, a.rig_skeleton);
  if (!a.report.empty()) {
    if (poise_status s = poise_clip_write_report(clip, a.report.c_str())) rc = failWith(ctx, s);
    else std::printf("report: %s\n", a.report.c_str());
  }
  poise_clip_destroy(clip);
  return rc;
}

int32_t printProgress(void* user, const poise_progress* p) {
  const Args* a = static_cast<const Args*>(user);
  if (!a->quiet && p->iteration % 10 == 0)
    std::fprintf(stderr, "\rstep %d/%d  iteration %4d  objective %-12.6g infeasibility %-9.2g", p->step + 1,
                 p->step_count, p->iteration, p->objective, p->infeasibility);
  return 0;
}

int runClean(poise_context* ctx, Args a) {
  if (a.input.empty()) a.input = POISE_DEFAULT_CLIP;
  if (a.report.empty()) a.report = stem(a.input) + ".report.json";
  if (!a.html.empty() && (a.html == a.report || a.html == a.output)) {
    std::fprintf(stderr, "poise: --html must name a file of its own, not the report or the glTF output\n");
    return 2;
  }
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  printSummary(clip);
  poise_cleanup_def def;
  poise_cleanup_def_default(&def);
  def.method = a.method;
  def.cyclic = a.cyclic ? 1 : 0;
  def.keep_ground = a.keep_ground ? 1 : 0;
  if (a.given_offset) {
    def.offset_from_reference = 0;
    def.cyclic_yaw = a.yaw_deg * 3.14159265358979323846 / 180.0;
    def.cyclic_translation[0] = a.dx;
    def.cyclic_translation[2] = a.dz;
  }
  def.scaling = a.scaling ? 1 : 0;
  def.range_start = a.range_start;
  def.range_end = a.range_end;
  if (a.friction > 0.0) def.friction = a.friction;
  if (a.max_iterations > 0) def.max_iterations = a.max_iterations;
  if (!a.schedule.empty()) {
    def.schedule_count = static_cast<int32_t>(a.schedule.size());
    for (size_t i = 0; i < a.schedule.size(); ++i) def.schedule[i] = a.schedule[i];
  }
  def.max_seconds = a.max_seconds;
  def.progress = printProgress;
  def.progress_user_data = &a;
  poise_result* result = nullptr;
  const poise_status s = poise_clip_clean(clip, &def, &result);
  if (!a.quiet) std::fprintf(stderr, "\n");
  if (!result) {
    rc = failWith(ctx, s);
  } else {
    poise_result_info info;
    info.struct_size = sizeof info;
    poise_result_get_info(result, &info);
    std::printf("%s in %.1f s, %d iterations, %d steps: %s\n", info.status, info.total_seconds,
                info.total_iterations, info.step_count, info.message);
    for (int32_t i = 0; i < info.step_count; ++i) {
      poise_solver_step st;
      st.struct_size = sizeof st;
      if (poise_result_get_step(result, i, &st) == POISE_OK)
        std::printf("  step %d: param %-8g %4d iterations %7.2f s  objective %-10.5g complementarity %.2g\n", i + 1,
                    st.param, st.iterations, st.seconds, st.objective, st.complementarity_max);
    }
    std::printf("residuals: force %.2g bw, torque %.2g bw m, joint gap %.3g mm, penetration %.3g mm\n",
                info.force_max_bw, info.torque_max_bwm, info.joint_gap_max_mm, info.penetration_max_mm);
    std::printf("hand of god: input max %.3f bw (mean %.3f), output max %.3g bw\n", info.input_hand_of_god_max_bw,
                info.input_hand_of_god_mean_bw, info.output_hand_of_god_max_bw);
    std::printf("deviation: link position %.1f mm, COM %.1f mm, orientation %.2f deg (RMS)\n",
                info.link_position_rms_mm, info.com_rms_mm, info.orientation_rms_deg);
    if (a.validate && poise_cli::validateResult(ctx, result, a.ragdoll)) rc = 1;
    if (poise_status w = poise_result_write_report(result, a.report.c_str())) rc = failWith(ctx, w);
    else std::printf("report: %s\n", a.report.c_str());
    if (!a.output.empty() && exportTo(ctx, clip, a.output, result, a.rig_skeleton)) rc = 1;
    if (!a.html.empty()) {
      if (poise_status h = poise_result_write_html(result, a.html.c_str(), nullptr)) rc = failWith(ctx, h);
      else std::printf("html: %s\n", a.html.c_str());
    }
    if (s != POISE_OK) rc = failWith(ctx, s);
    poise_result_destroy(result);
  }
  poise_clip_destroy(clip);
  return rc;
}

// `poise validate`: a cleanup report (JSON) is read back and played with its torques; any
// other file is imported and its raw retargeted input played, PD only.
int runValidate(poise_context* ctx, const Args& a) {
  const std::string ext = a.input.size() >= 5 ? a.input.substr(a.input.size() - 5) : std::string();
  if (ext == ".json" || ext == ".JSON") return poise_cli::validateReport(ctx, a.input, a.report, a.ragdoll);
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  printSummary(clip);
  const poise_validate_def def = a.ragdoll.def();
  poise_validation_info info;
  info.struct_size = sizeof info;
  if (poise_status s = poise_clip_validate(clip, &def, &info)) {
    rc = failWith(ctx, s);
  } else {
    poise_cli::printValidation(info);
    if (!a.report.empty()) {
      if (poise_status w = poise_clip_write_report(clip, a.report.c_str())) rc = failWith(ctx, w);
      else std::printf("report: %s\n", a.report.c_str());
    }
  }
  poise_clip_destroy(clip);
  return rc;
}

// The clean options batch passes to every clip: valid for `poise clean`, and without what
// batch sets per clip.
bool validBatchCleanOptions(const std::vector<std::string>& options) {
  std::vector<std::string> words = {"poise", "clean"};
  words.insert(words.end(), options.begin(), options.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  Args a;
  return parse(static_cast<int>(argv.size()), argv.data(), a) && a.input.empty() && a.report.empty() &&
         a.output.empty() && a.html.empty();
}

}  // namespace

int main(int argc, char** argv) {
  poise_tools::useFastOpenBlasKernel(argv);
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) {
    std::fprintf(stderr, "poise: library %s does not match this program's header\n", poise_version_string());
    return 1;
  }
  if (argc == 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help"))) {
    printUsage(stdout);
    return 0;
  }
  if (argc >= 2 && std::strcmp(argv[1], "batch") == 0) return poise_cli::runBatch(argc, argv, validBatchCleanOptions);
  Args a;
  if (!parse(argc, argv, a) || (a.command != "clean" && a.command != "info" && a.command != "retarget" &&
                                 a.command != "validate" && a.command != "version")) {
    printUsage();
    return 2;
  }
  if (a.command == "version") {
    std::printf("poise %s\n", poise_version_string());
    return 0;
  }
  if ((a.command == "info" || a.command == "retarget" || a.command == "validate") && a.input.empty()) {
    printUsage();
    return 2;
  }
  poise_context_def def;
  poise_context_def_default(&def);
  def.log_callback = logToStderr;
  def.log_level = POISE_LOG_WARNING;
  poise_context* ctx = nullptr;
  if (poise_status s = poise_context_create(&def, &ctx)) return failWith(nullptr, s);
  const int rc = a.command == "info"       ? runInfo(ctx, a)
                 : a.command == "retarget" ? runRetarget(ctx, a)
                 : a.command == "validate" ? runValidate(ctx, a)
                                           : runClean(ctx, a);
  poise_context_destroy(ctx);
  return rc;
}
