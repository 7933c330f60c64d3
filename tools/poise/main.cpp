// The `poise` command: the asset-pipeline face of Poise. It uses only the public C API, so
// everything it can do an engine plugin can do too.
#include <algorithm>
#include <cmath>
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
    "        [--load-spread W]\n"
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
    "        and adds its \"bullet\" section to the report; edit and transition take it too.\n"
    "        --load-spread W weighs how unevenly each foot's load falls on its four corners\n"
    "        (1/N^2, default 0; 1e-5 spreads it): a sole on one corner is valid but a ragdoll's\n"
    "        box foot rolls off it (docs/ragdoll.md); edit and transition take it too.\n"
    "  edit IN [clean options] [--slope DEG] [--heading DEG] [--stride M] [--frames N]\n"
    "        [--sweep PARAM=FROM:TO:STEP] [--foot-velocity W] [--knee W] [--min-foot-separation M]\n"
    "        [--min-hand-hip-separation M] [--increment-schedule P1,...] [--load-spread W]\n"
    "        [-o OUT.glb] [--report R.json]\n"
    "        clean IN's range as one cycle (--cyclic implied), then edit it by continuation in\n"
    "        small warm-started increments (5 deg slope, 10 deg heading, 5 cm stride, 3 frames):\n"
    "        --slope: ground slope along the travel (gravity rotated), uphill > 0; --heading: turn\n"
    "        per cycle (the cyclic rotation); --stride: travel per cycle (the cyclic translation);\n"
    "        --frames: frames per cycle (time warping). --sweep (PARAM slope, heading, stride or\n"
    "        frames) solves every value from FROM to TO, each continued from its neighbour nearer\n"
    "        the clip's own, and writes OUT.<param><value>.glb and .report.json per value and\n"
    "        OUT.sweep.md, a summary table (OUT from -o, default the input's name).\n"
    "        --increment-schedule: rho per warm increment (default 1e7; --schedule is the\n"
    "        start's cleanup)\n"
    "  transition A [--anim X] [--range S:E] B [--anim Y] [--range S:E] [--gap N] [-o OUT.glb]\n"
    "        [--report R.json] [--knee W] [--foot-velocity W] [--blend K] [--max-iterations N]\n"
    "        [--b-heading DEG] [--load-spread W] [--gap-angular-velocity W]\n"
    "        synthesize a transition: targets from A's range, then N frames without targets\n"
    "        (default 30), then B's range, started from a sigmoid blend; A and B may be one file.\n"
    "        --gap-angular-velocity W holds the gap's joint angular velocities to the blend's\n"
    "        (default 0.1; 0 leaves the gap free to swing light links a radian a frame).\n"
    "        --b-heading DEG first cleans B's range as a cycle and edits its heading (a turning\n"
    "        copy of B) and transitions into that\n"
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
    "--import-in-process (any command, before or after it) reads input files inside this\n"
    "process; by default each is read in a child process, poise-import-worker, so that a\n"
    "file reader that crashes or hangs on a broken file fails that file only (reading it\n"
    "costs a process start more; docs/ARCHITECTURE.md, \"Import in a child process\").\n"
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
  bool import_in_process = false;  // global: files are read in a child process otherwise
  poise_cli::RagdollFlags ragdoll;
  int method = POISE_METHOD_PENALTY;
  double friction = 0.0;  // 0: library default
  int max_iterations = 0;
  std::vector<double> schedule;  // empty: the method's default
  std::vector<double> increment_schedule;  // edit: per warm increment; empty: the library's (1e7)
  double max_seconds = 0.0;
  bool given_offset = false;
  double yaw_deg = 0.0, dx = 0.0, dz = 0.0;
  // edit and transition
  double slope = 0.0, heading = 0.0, stride = 0.0;
  int frames = 0;
  std::string sweep_param;
  double sweep_from = 0.0, sweep_to = 0.0, sweep_step = 0.0;
  double knee = -1.0, foot_velocity = -1.0, min_foot_sep = -1.0, min_hand_hip = -1.0, blend = 0.0;
  double load_spread = -1.0;  // < 0: the command's default
  double gap_angular_velocity = -1.0;  // < 0: the default
  int gap = 0;
  bool given_b_heading = false;
  double b_heading = 0.0;
  // transition: per input (A, B) its --anim and --range
  struct Input {
    std::string path, anim;
    double start = 0.0, end = 0.0;
  };
  std::vector<Input> inputs;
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
      if (!a.inputs.empty()) a.inputs.back().anim = a.anim;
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
      if (!a.inputs.empty()) a.inputs.back().start = a.range_start, a.inputs.back().end = a.range_end;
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
    } else if (s == "--import-in-process") {
      a.import_in_process = true;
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
    } else if (s == "--schedule" || s == "--increment-schedule") {  // rho or alpha per step, comma-separated
      if (!next(v)) return false;
      std::vector<double>& list = s == "--schedule" ? a.schedule : a.increment_schedule;
      list.clear();
      size_t pos = 0;
      while (pos <= v.size()) {
        const size_t comma = std::min(v.find(',', pos), v.size());
        double x;
        if (!number(v.substr(pos, comma - pos), x) || !(x > 0.0) || list.size() >= POISE_MAX_SCHEDULE) return false;
        list.push_back(x);
        pos = comma + 1;
      }
    } else if (s == "--slope" || s == "--heading" || s == "--stride" || s == "--knee" || s == "--foot-velocity" ||
               s == "--load-spread" || s == "--min-foot-separation" || s == "--min-hand-hip-separation" ||
               s == "--blend" || s == "--b-heading" || s == "--gap-angular-velocity") {
      double x;
      if (!next(v) || !number(v, x) || !std::isfinite(x)) return false;  // NaN/inf: bad usage, before any solve
      // Weights and separations: a negative value would otherwise read as "the default".
      if (x < 0.0 && s != "--slope" && s != "--heading" && s != "--stride" && s != "--b-heading") {
        std::fprintf(stderr, "poise: %s must be >= 0\n", s.c_str());
        return false;
      }
      if (s == "--slope") a.slope = x;
      else if (s == "--heading") a.heading = x;
      else if (s == "--stride") a.stride = x;
      else if (s == "--knee") a.knee = x;
      else if (s == "--foot-velocity") a.foot_velocity = x;
      else if (s == "--load-spread") a.load_spread = x;
      else if (s == "--gap-angular-velocity") a.gap_angular_velocity = x;
      else if (s == "--min-foot-separation") a.min_foot_sep = x;
      else if (s == "--min-hand-hip-separation") a.min_hand_hip = x;
      else if (s == "--blend") a.blend = x;
      else a.b_heading = x, a.given_b_heading = true;
    } else if (s == "--frames" || s == "--gap") {
      double n;
      if (!next(v) || !number(v, n) || n < 1 || n != static_cast<int>(n)) return false;
      (s == "--frames" ? a.frames : a.gap) = static_cast<int>(n);
    } else if (s == "--sweep") {  // PARAM=FROM:TO:STEP
      if (!next(v)) return false;
      const size_t eq = v.find('=');
      if (eq == std::string::npos) return false;
      a.sweep_param = v.substr(0, eq);
      if (a.sweep_param != "slope" && a.sweep_param != "heading" && a.sweep_param != "stride" &&
          a.sweep_param != "frames")
        return false;
      char tail;
      if (std::sscanf(v.c_str() + eq + 1, "%lf:%lf:%lf%c", &a.sweep_from, &a.sweep_to, &a.sweep_step, &tail) != 3 ||
          !(a.sweep_step > 0.0) || !(a.sweep_to >= a.sweep_from) || (a.sweep_to - a.sweep_from) / a.sweep_step > 200)
        return false;
    } else if (!s.empty() && s[0] == '-') {
      std::fprintf(stderr, "poise: unknown option '%s'\n", s.c_str());
      return false;
    } else if (a.command == "transition" && a.inputs.size() < 2) {
      a.inputs.push_back({s, "", 0.0, 0.0});
      if (a.input.empty()) a.input = s;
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

// Every output checked against the clips' inputs before any solve, so that a refusal costs
// no solving time (the writers refuse too, whatever the command checked).
bool outputsAllowed(poise_context* ctx, const std::vector<const poise_clip*>& clips,
                    const std::vector<std::string>& outputs) {
  for (const poise_clip* clip : clips)
    for (const std::string& out : outputs)
      if (!out.empty() && poise_clip_check_output(clip, out.c_str()) != POISE_OK) {
        std::fprintf(stderr, "poise: %s\n", poise_last_error(ctx));
        return false;
      }
  return true;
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
  if (!outputsAllowed(ctx, {clip}, {a.output, a.report})) {
    poise_clip_destroy(clip);
    return 1;
  }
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

// A parsed --schedule list into a def's fixed array (parse() caps it at POISE_MAX_SCHEDULE);
// an empty list leaves the library's default.
template <class Def>
void setSchedule(const std::vector<double>& list, Def& def) {
  if (list.empty()) return;
  def.schedule_count = static_cast<int32_t>(list.size());
  for (size_t i = 0; i < list.size(); ++i) def.schedule[i] = list[i];
}

void fillCleanDef(const Args& a, poise_cleanup_def& def) {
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
  if (a.load_spread >= 0.0) def.foot_load_spread = a.load_spread;
  setSchedule(a.schedule, def);
  def.max_seconds = a.max_seconds;
  def.progress = printProgress;
  def.progress_user_data = const_cast<Args*>(&a);
}

void printResult(const poise_result* result) {
  poise_result_info info;
  info.struct_size = sizeof info;
  poise_result_get_info(result, &info);
  std::printf("%s in %.1f s, %d iterations, %d steps: %s\n", info.status, info.total_seconds, info.total_iterations,
              info.step_count, info.message);
  for (int32_t i = 0; i < info.step_count; ++i) {
    poise_solver_step st;
    st.struct_size = sizeof st;
    if (poise_result_get_step(result, i, &st) == POISE_OK)
      std::printf("  step %d: param %-8g %4d iterations %7.2f s  objective %-10.5g complementarity %.2g\n", i + 1,
                  st.param, st.iterations, st.seconds, st.objective, st.complementarity_max);
  }
  std::printf("residuals: force %.2g bw, torque %.2g bw m, joint gap %.3g mm, penetration %.3g mm, "
              "complementarity %.2g\n",
              info.force_max_bw, info.torque_max_bwm, info.joint_gap_max_mm, info.penetration_max_mm,
              info.complementarity_max);
  std::printf("hand of god: input max %.3f bw (mean %.3f), output max %.3g bw\n", info.input_hand_of_god_max_bw,
              info.input_hand_of_god_mean_bw, info.output_hand_of_god_max_bw);
  std::printf("deviation: link position %.1f mm, COM %.1f mm, orientation %.2f deg (RMS)\n",
              info.link_position_rms_mm, info.com_rms_mm, info.orientation_rms_deg);
  poise_edit_info e;
  e.struct_size = sizeof e;
  if (poise_result_get_edit(result, &e) == POISE_OK) {
    for (int32_t i = 0; i < e.increment_count; ++i) {
      poise_edit_increment inc;
      inc.struct_size = sizeof inc;
      if (poise_result_get_increment(result, i, &inc) == POISE_OK)
        std::printf("  increment %d: slope %.1f deg, heading %.1f deg, stride %.3f m, %d frames: %d iterations "
                    "%.1f s, %s%s\n",
                    i + 1, inc.slope_deg, inc.heading_deg, inc.stride_m, inc.frames, inc.iterations, inc.seconds,
                    inc.status, inc.retried ? " (retried halfway, then again)" : "");
    }
    std::printf("feet: sliding %.2f mm per contact frame (max %.1f mm, %d corner-frames), clearance %.1f mm\n",
                e.foot_sliding_mm, e.foot_sliding_max_mm, e.contact_frames, e.foot_clearance_mm);
  }
}

// Plays the result on the ragdoll when asked (its report then has "bullet"), writes the
// glTF, the HTML page and the report; 1 if any of them failed or the ragdoll fell. The report
// comes last: `poise batch` takes a clip whose report exists as done, so it must mark the rest.
int writeOutputs(poise_context* ctx, const poise_clip* clip, poise_result* result, const std::string& report,
                 const std::string& output, bool rig_skeleton, const Args& a, const std::string& html) {
  int rc = 0;
  if (a.validate && poise_cli::validateResult(ctx, result, a.ragdoll)) rc = 1;
  if (!output.empty() && exportTo(ctx, clip, output, result, rig_skeleton)) rc = 1;
  if (!html.empty()) {
    if (poise_status h = poise_result_write_html(result, html.c_str(), nullptr)) rc = failWith(ctx, h);
    else std::printf("html: %s\n", html.c_str());
  }
  if (!report.empty()) {
    if (poise_status w = poise_result_write_report(result, report.c_str())) rc = failWith(ctx, w);
    else std::printf("report: %s\n", report.c_str());
  }
  return rc;
}

int runClean(poise_context* ctx, Args a) {
  if (a.input.empty()) a.input = POISE_DEFAULT_CLIP;
  if (a.report.empty()) a.report = stem(a.input) + ".report.json";
  if (!a.html.empty() && (a.html == a.report || a.html == a.output)) {
    std::fprintf(stderr, "poise: --html must name a file of its own, not the report or the glTF output\n");
    return 2;
  }
  if (!a.increment_schedule.empty()) {  // a cleanup has no increments: say so, do not ignore it
    std::fprintf(stderr, "poise: --increment-schedule is for edit and transition --b-heading; clean uses --schedule\n");
    return 2;
  }
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  if (!outputsAllowed(ctx, {clip}, {a.report, a.output, a.html})) {
    poise_clip_destroy(clip);
    return 1;
  }
  printSummary(clip);
  poise_cleanup_def def;
  fillCleanDef(a, def);
  poise_result* result = nullptr;
  const poise_status s = poise_clip_clean(clip, &def, &result);
  if (!a.quiet) std::fprintf(stderr, "\n");
  if (!result) {
    rc = failWith(ctx, s);
  } else {
    printResult(result);
    rc = writeOutputs(ctx, clip, result, a.report, a.output, a.rig_skeleton, a, a.html);
    if (s != POISE_OK) rc = failWith(ctx, s);
    poise_result_destroy(result);
  }
  poise_clip_destroy(clip);
  return rc;
}

// The options poise_edit_def and poise_transition_def share.
template <class Def>
void applyEditArgs(const Args& a, Def& def) {
  if (a.knee >= 0.0) def.edit_weights[POISE_EDIT_WEIGHT_KNEE_DIRECTION] = a.knee;
  if (a.foot_velocity >= 0.0) def.edit_weights[POISE_EDIT_WEIGHT_FOOT_GROUND_VELOCITY] = a.foot_velocity;
  if (a.load_spread >= 0.0) def.foot_load_spread = a.load_spread;
  if (a.min_foot_sep >= 0.0) def.min_foot_separation_m = a.min_foot_sep;
  if (a.min_hand_hip >= 0.0) def.min_hand_hip_separation_m = a.min_hand_hip;
  if (a.max_iterations > 0) def.max_iterations = a.max_iterations;
  def.max_seconds = a.max_seconds;
  def.progress = printProgress;
  def.progress_user_data = const_cast<Args*>(&a);
}

void fillEditDef(const Args& a, poise_edit_def& def) {
  poise_edit_def_default(&def);
  def.slope_deg = a.slope;
  def.heading_deg = a.heading;
  def.stride_m = a.stride;
  def.frames = a.frames;
  setSchedule(a.increment_schedule, def);
  applyEditArgs(a, def);
}

// The name of one sweep value's files: OUT.slope-5, OUT.stride1.25, OUT.frames40.
std::string sweepName(const std::string& base, const std::string& param, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, ".%s%g", param.c_str(), v);
  return base + buf;
}

int runEdit(poise_context* ctx, Args a) {
  if (a.input.empty()) {
    printUsage();
    return 2;
  }
  a.cyclic = true;
  // The library refuses these too, but only after the cleanup the edit starts from.
  if (std::abs(a.slope) >= 60.0 || std::abs(a.heading) > 360.0 || a.stride < 0.0 || a.stride > 5.0 ||
      (a.frames != 0 && (a.frames < 4 || a.frames > 1000))) {
    std::fprintf(stderr, "poise: edit parameters out of range (|slope| < 60 deg, |heading| <= 360 deg, stride 0..5 m, "
                         "frames 4..1000)\n");
    return 2;
  }
  const std::string out_stem = a.output.empty() ? stem(a.input) + ".edit" : a.output.substr(0, a.output.rfind(".glb") == std::string::npos ? a.output.size() : a.output.rfind(".glb"));
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  const std::vector<std::string> outputs =
      a.sweep_param.empty() ? std::vector<std::string>{a.report.empty() ? out_stem + ".report.json" : a.report,
                                                      out_stem + ".glb", a.html}
                            : std::vector<std::string>{out_stem + ".sweep.md"};
  if (!outputsAllowed(ctx, {clip}, outputs)) {
    poise_clip_destroy(clip);
    return 1;
  }
  printSummary(clip);
  poise_cleanup_def cdef;
  fillCleanDef(a, cdef);
  poise_result* base = nullptr;
  std::printf("cleaning the cycle (the start of every edit)\n");
  poise_status s = poise_clip_clean(clip, &cdef, &base);
  if (!a.quiet) std::fprintf(stderr, "\n");
  if (!base) {
    poise_clip_destroy(clip);
    return failWith(ctx, s);
  }
  printResult(base);
  if (s != POISE_OK) {
    rc = failWith(ctx, s);
    poise_result_destroy(base);
    poise_clip_destroy(clip);
    return rc;
  }
  if (a.sweep_param.empty()) {
    poise_edit_def def;
    fillEditDef(a, def);
    poise_result* edited = nullptr;
    s = poise_result_edit(base, &def, &edited);
    if (!a.quiet) std::fprintf(stderr, "\n");
    if (!edited) {
      rc = failWith(ctx, s);
    } else {
      printResult(edited);
      rc = writeOutputs(ctx, clip, edited, a.report.empty() ? out_stem + ".report.json" : a.report,
                        out_stem + ".glb", a.rig_skeleton, a, a.html);
      if (s != POISE_OK) rc = failWith(ctx, s);
      poise_result_destroy(edited);
    }
    poise_result_destroy(base);
    poise_clip_destroy(clip);
    return rc;
  }

  // Sweep: the clip's own value, then outwards on each side, each from its neighbour.
  poise_result_info binfo;
  binfo.struct_size = sizeof binfo;
  poise_result_get_info(base, &binfo);
  double own = 0.0;
  if (a.sweep_param == "stride") own = std::hypot(binfo.cyclic_translation[0], binfo.cyclic_translation[2]);
  if (a.sweep_param == "frames") own = binfo.frame_count;
  std::vector<double> values;
  for (int i = 0; a.sweep_from + i * a.sweep_step <= a.sweep_to + 1e-9; ++i) values.push_back(a.sweep_from + i * a.sweep_step);
  std::vector<double> up, down;
  for (double v : values) (v >= own ? up : down).push_back(v);
  std::reverse(down.begin(), down.end());
  struct Row {
    double value;
    std::string status;
    int increments = 0;
    double seconds = 0.0, force = 0.0, torque = 0.0, gap = 0.0, pen = 0.0, compl_ = 0.0, sliding = 0.0,
           clearance = 0.0, dev = 0.0;
  };
  std::vector<Row> rows;
  for (const std::vector<double>* side : {&up, &down}) {
    const poise_result* from = base;
    poise_result* previous = nullptr;
    for (double v : *side) {
      Args b = a;
      if (a.sweep_param == "slope") b.slope = v;
      else if (a.sweep_param == "heading") b.heading = v;
      else if (a.sweep_param == "stride") b.stride = v;
      else b.frames = static_cast<int>(std::lround(v));
      poise_edit_def def;
      fillEditDef(b, def);
      poise_result* edited = nullptr;
      std::printf("\n%s = %g\n", a.sweep_param.c_str(), v);
      const poise_status es = poise_result_edit(from, &def, &edited);
      if (!a.quiet) std::fprintf(stderr, "\n");
      Row row{v, "error"};
      if (!edited) {
        failWith(ctx, es);
        rows.push_back(row);
        rc = 1;
        break;
      }
      printResult(edited);
      const std::string name = sweepName(out_stem, a.sweep_param, v);
      if (writeOutputs(ctx, clip, edited, name + ".report.json", name + ".glb", a.rig_skeleton, a, "")) rc = 1;
      poise_result_info info;
      info.struct_size = sizeof info;
      poise_result_get_info(edited, &info);
      poise_edit_info e;
      e.struct_size = sizeof e;
      poise_result_get_edit(edited, &e);
      row.status = info.status;
      row.increments = info.step_count;
      row.seconds = info.total_seconds;
      row.force = info.force_max_bw;
      row.torque = info.torque_max_bwm;
      row.gap = info.joint_gap_max_mm;
      row.pen = info.penetration_max_mm;
      row.compl_ = info.complementarity_max;
      row.sliding = e.foot_sliding_mm;
      row.clearance = e.foot_clearance_mm;
      row.dev = info.link_position_rms_mm;
      rows.push_back(row);
      poise_result_destroy(previous);
      previous = edited;
      from = edited;
      if (es != POISE_OK) {
        failWith(ctx, es);
        rc = 1;
        break;  // the next values would start from a failed point
      }
    }
    poise_result_destroy(previous);
  }
  std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.value < y.value; });
  std::string table = "| " + a.sweep_param + " | status | solves | seconds | force max bw | torque max bw m | joint gap mm | "
                      "penetration mm | complementarity | sliding mm/contact frame | clearance mm | link dev RMS mm |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    char line[512];
    std::snprintf(line, sizeof line, "| %g | %s | %d | %.1f | %.2g | %.2g | %.2g | %.2g | %.2g | %.2f | %.1f | %.1f |\n",
                  r.value, r.status.c_str(), r.increments, r.seconds, r.force, r.torque, r.gap, r.pen, r.compl_,
                  r.sliding, r.clearance, r.dev);
    table += line;
  }
  std::printf("\n%s", table.c_str());
  const std::string md = out_stem + ".sweep.md";
  if (!outputsAllowed(ctx, {clip}, {md})) {
    rc = 1;
  } else if (std::FILE* f = std::fopen(md.c_str(), "w")) {
    std::fprintf(f, "# poise edit --sweep %s=%g:%g:%g %s\n\n%s", a.sweep_param.c_str(), a.sweep_from, a.sweep_to,
                 a.sweep_step, a.input.c_str(), table.c_str());
    std::fclose(f);
    std::printf("summary: %s\n", md.c_str());
  } else {
    std::fprintf(stderr, "poise: cannot write %s\n", md.c_str());
    rc = 1;
  }
  poise_result_destroy(base);
  poise_clip_destroy(clip);
  return rc;
}

int runTransition(poise_context* ctx, Args a) {
  if (a.inputs.size() != 2) {
    printUsage();
    return 2;
  }
  int rc = 0;
  Args aa = a, ab = a;
  aa.input = a.inputs[0].path;
  aa.anim = a.inputs[0].anim;
  ab.input = a.inputs[1].path;
  ab.anim = a.inputs[1].anim;
  poise_clip* ca = load(ctx, aa, rc);
  if (!ca) return rc;
  poise_clip* cb = load(ctx, ab, rc);
  if (!cb) {
    poise_clip_destroy(ca);
    return rc;
  }
  const std::string out = a.output.empty() ? stem(aa.input) + ".transition.glb" : a.output;
  if (!outputsAllowed(ctx, {ca, cb}, {a.report.empty() ? stem(out) + ".report.json" : a.report, out, a.html})) {
    poise_clip_destroy(ca);
    poise_clip_destroy(cb);
    return 1;
  }
  printSummary(ca);
  printSummary(cb);
  poise_transition_def def;
  poise_transition_def_default(&def);
  def.a_start = a.inputs[0].start;
  def.a_end = a.inputs[0].end;
  def.b_start = a.inputs[1].start;
  def.b_end = a.inputs[1].end;
  if (a.gap > 0) def.gap_frames = a.gap;
  if (a.blend > 0.0) def.blend_steepness = a.blend;
  if (a.gap_angular_velocity >= 0.0) def.gap_angular_velocity = a.gap_angular_velocity;
  applyEditArgs(a, def);
  setSchedule(a.schedule, def);
  poise_result* b_cycle = nullptr;
  poise_result* b_turn = nullptr;
  if (a.given_b_heading) {  // a turning copy of B: B's range cleaned as a cycle, heading edited
    Args bc = ab;
    bc.cyclic = true;
    bc.range_start = a.inputs[1].start;
    bc.range_end = a.inputs[1].end;
    poise_cleanup_def cdef;
    fillCleanDef(bc, cdef);
    std::printf("cleaning B as a cycle, then editing its heading by %g deg per cycle\n", a.b_heading);
    poise_status s = poise_clip_clean(cb, &cdef, &b_cycle);
    if (s == POISE_OK) {
      Args be = bc;
      be.heading = a.b_heading;
      poise_edit_def edef;
      fillEditDef(be, edef);
      s = poise_result_edit(b_cycle, &edef, &b_turn);
    }
    if (!a.quiet) std::fprintf(stderr, "\n");
    if (s != POISE_OK) {
      rc = failWith(ctx, s);
      poise_result_destroy(b_turn);
      poise_result_destroy(b_cycle);
      poise_clip_destroy(cb);
      poise_clip_destroy(ca);
      return rc;
    }
    printResult(b_turn);
    def.b_result = b_turn;
  }
  poise_result* result = nullptr;
  const poise_status s = poise_clip_transition(ca, cb, &def, &result);
  if (!a.quiet) std::fprintf(stderr, "\n");
  if (!result) {
    rc = failWith(ctx, s);
  } else {
    printResult(result);
    rc = writeOutputs(ctx, ca, result, a.report.empty() ? stem(out) + ".report.json" : a.report, out, a.rig_skeleton, a,
                      a.html);
    if (s != POISE_OK) rc = failWith(ctx, s);
    poise_result_destroy(result);
  }
  poise_result_destroy(b_turn);
  poise_result_destroy(b_cycle);
  poise_clip_destroy(cb);
  poise_clip_destroy(ca);
  return rc;
}

// `poise validate`: a cleanup report (JSON) is read back and played with its torques; any
// other file is imported and its raw retargeted input played, PD only.
int runValidate(poise_context* ctx, const Args& a) {
  const std::string ext = a.input.size() >= 5 ? a.input.substr(a.input.size() - 5) : std::string();
  if (ext == ".json" || ext == ".JSON") return poise_cli::validateReport(ctx, a.input, a.report, a.ragdoll, a.html);
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  if (!outputsAllowed(ctx, {clip}, {a.report})) {
    poise_clip_destroy(clip);
    return 1;
  }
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
  // --import-in-process is global: given before the command, it is moved among the command's
  // options (batch passes it on to every clip's `poise clean` as a clean option).
  std::vector<char*> args(argv, argv + argc);
  if (args.size() > 2 && std::strcmp(args[1], "--import-in-process") == 0)
    std::rotate(args.begin() + 1, args.begin() + 2, args.end());
  args.push_back(nullptr);
  argv = args.data();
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
                                 a.command != "edit" && a.command != "transition" && a.command != "validate" &&
                                 a.command != "version")) {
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
  def.import_isolation = a.import_in_process ? POISE_IMPORT_IN_PROCESS : POISE_IMPORT_CHILD_PROCESS;
  poise_context* ctx = nullptr;
  if (poise_status s = poise_context_create(&def, &ctx)) return failWith(nullptr, s);
  const int rc = a.command == "info"         ? runInfo(ctx, a)
                 : a.command == "retarget"   ? runRetarget(ctx, a)
                 : a.command == "edit"       ? runEdit(ctx, a)
                 : a.command == "transition" ? runTransition(ctx, a)
                 : a.command == "validate"   ? runValidate(ctx, a)
                                             : runClean(ctx, a);
  poise_context_destroy(ctx);
  return rc;
}
