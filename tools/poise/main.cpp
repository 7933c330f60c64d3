// The `poise` command: the asset-pipeline face of Poise. It uses only the public C API, so
// everything it can do an engine plugin can do too.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "poise.h"

namespace {

const char* kUsage =
    "usage: poise <command> [options]\n"
    "\n"
    "commands:\n"
    "  clean [IN] [--report R.json] [--mass KG]\n"
    "        import IN (default: the bundled CMU 01_01 jump), retarget it onto the rig and\n"
    "        write the JSON report (default: <name>.report.json in the current folder).\n"
    "        This build stops after retargeting: the optimizer comes in a later version.\n"
    "  info IN [--mass KG]\n"
    "        print the clip, the bone map and the rig it was retargeted to\n"
    "  version\n"
    "        print the library version\n";

struct Args {
  std::string command, input, report;
  double mass = 70.0;
};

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
    } else if (s == "--mass") {
      if (!next(v)) return false;
      char* end = nullptr;
      a.mass = std::strtod(v.c_str(), &end);
      if (!end || *end) return false;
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
  static const char* names[] = {"error", "warning", "info", "debug"};
  std::fprintf(stderr, "poise %s: %s\n", names[level < 0 || level > 3 ? 0 : level], message);
}

int failWith(poise_context* ctx, poise_status s) {
  std::fprintf(stderr, "poise: %s (%s)\n", poise_last_error(ctx), poise_status_name(s));
  return 1;
}

poise_clip* load(poise_context* ctx, const Args& a, int& rc) {
  poise_import_def def;
  poise_import_def_default(&def);
  def.total_mass = a.mass;
  poise_clip* clip = nullptr;
  if (poise_status s = poise_clip_load(ctx, a.input.c_str(), &def, &clip)) rc = failWith(ctx, s);
  return clip;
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

int runInfo(poise_context* ctx, const Args& a) {
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  printSummary(clip);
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
  poise_clip_info info;
  info.struct_size = sizeof info;
  poise_clip_get_info(clip, &info);
  if (info.unmapped_bone_count > 0) {
    std::printf("\nunused source bones:");
    for (int32_t i = 0; i < info.unmapped_bone_count; ++i) {
      const char* name = nullptr;
      if (!poise_clip_get_unmapped_bone(clip, i, &name)) std::printf(" %s", name);
    }
    std::printf("\n");
  }
  poise_clip_destroy(clip);
  return 0;
}

int runClean(poise_context* ctx, Args a) {
  if (a.input.empty()) a.input = POISE_DEFAULT_CLIP;
  if (a.report.empty()) a.report = stem(a.input) + ".report.json";
  int rc = 0;
  poise_clip* clip = load(ctx, a, rc);
  if (!clip) return rc;
  printSummary(clip);
  if (poise_status s = poise_clip_write_report(clip, a.report.c_str())) {
    rc = failWith(ctx, s);
  } else {
    std::printf("stopped after retargeting: this build has no optimizer yet, so nothing was cleaned\n");
    std::printf("report: %s\n", a.report.c_str());
  }
  poise_clip_destroy(clip);
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) {
    std::fprintf(stderr, "poise: library %s does not match this program's header\n", poise_version_string());
    return 1;
  }
  Args a;
  if (!parse(argc, argv, a) || (a.command != "clean" && a.command != "info" && a.command != "version")) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (a.command == "version") {
    std::printf("poise %s\n", poise_version_string());
    return 0;
  }
  if (a.command == "info" && a.input.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  poise_context_def def;
  poise_context_def_default(&def);
  def.log_callback = logToStderr;
  def.log_level = POISE_LOG_WARNING;
  poise_context* ctx = nullptr;
  if (poise_status s = poise_context_create(&def, &ctx)) return failWith(nullptr, s);
  const int rc = a.command == "info" ? runInfo(ctx, a) : runClean(ctx, a);
  poise_context_destroy(ctx);
  return rc;
}
