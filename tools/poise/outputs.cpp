#include "outputs.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "context.hpp"
#include "ragdoll_check.hpp"
#include "result_printing.hpp"

namespace poise_cli {

const OptionGroup kReportOption = {
    "report", {{"--report", nullptr, "R.json", "the JSON report's path (default: <name>.report.json)"}}};

const OptionGroup kGltfOptions = {
    "glTF",
    {{"--output", "-o", "OUT.glb|.fbx|.bvh", "write the motion on the source skeleton, in the format of its extension"},
     {"--rig-skeleton", nullptr, nullptr, "the glTF holds the rig itself, a box per link (for debugging)"},
     {"--fps", nullptr, "source|N", "the written motion's frame rate: the source's own (default) or N frames per second"},
     {"--split-anims", nullptr, nullptr, "with --anim all: one file per animation, OUT_<animation>.glb (.fbx, .bvh), not one file"}}};

const OptionGroup kExportOptions = {
    "export",
    {{"--root-motion", nullptr, "hips|root-bone|in-place",
      "where the exported motion's travel goes: on the hips (default), a new floor-level root bone, or removed"},
     {"--keep-units", nullptr, nullptr,
      "joints in the source's units under a scaled root node \"poise_units\" (default: metres in the joints)"}}};

const OptionGroup kRangeOnlyOption = {
    "range export",
    {{"--range-only", nullptr, nullptr,
      "the cleaned motion's file holds the range alone, from time 0 (default: the whole clip, the "
      "cleaned range in place and its seams blended over 6 frames)"}}};

const OptionGroup kHtmlOption = {
    "HTML",
    {{"--html", nullptr, "OUT.html",
      "a self-contained HTML report: input beside result, contacts, hand of god, torques, solver"}}};

bool readOutputFiles(const Invocation& inv, OutputFiles& out) {
  out.rig_skeleton = inv.has("--rig-skeleton");
  out.range_only = inv.has("--range-only");
  out.keep_units = inv.has("--keep-units");
  if (const std::string* mode = inv.last("--root-motion")) {
    if (*mode == "hips") out.root_motion = POISE_ROOT_MOTION_HIPS;
    else if (*mode == "root-bone") out.root_motion = POISE_ROOT_MOTION_ROOT_BONE;
    else if (*mode == "in-place") out.root_motion = POISE_ROOT_MOTION_IN_PLACE;
    else return badValue(inv, "--root-motion takes hips, root-bone or in-place, not '" + *mode + "'");
  }
  out.split_anims = inv.has("--split-anims");
  std::string fps;
  if (!(readString(inv, "--report", out.report) && readString(inv, "--output", out.gltf) &&
        readString(inv, "--html", out.html) && readString(inv, "--fps", fps)))
    return false;
  if (!fps.empty() && fps != "source" && !(parseNumber(fps, out.fps) && out.fps > 0.0 && out.fps <= 1000.0))
    return badValue(inv, "--fps takes 'source' or a rate in (0, 1000]");
  const std::string* anim = inv.last("--anim");
  if (out.split_anims && !(anim && *anim == "all")) return badValue(inv, "--split-anims is for --anim all");
  if (out.split_anims && out.gltf.empty()) return badValue(inv, "--split-anims needs -o OUT.glb|.fbx|.bvh");
  if (out.rig_skeleton && inv.has("--fps")) return badValue(inv, "--rig-skeleton writes the rig at the solve's rate; drop --fps");
  const std::string ext = motionExtension(out.gltf);
  if (out.rig_skeleton && (ext == ".fbx" || ext == ".bvh")) {
    std::fprintf(stderr, "poise: -o %s: --rig-skeleton writes glTF binary only; name it .glb\n", out.gltf.c_str());
    return false;
  }
  // An FBX or BVH file holds one animation.
  if ((ext == ".fbx" || ext == ".bvh") && anim && *anim == "all" && !out.split_anims && !out.rig_skeleton)
    return badValue(inv, "-o " + out.gltf + ": an " + (ext == ".fbx" ? std::string("FBX") : std::string("BVH")) +
                             " file holds one animation; --anim all needs --split-anims (OUT_<animation>" + ext +
                             " each) or -o OUT.glb (all in one file)");
  return true;
}

bool outputsAllowed(const poise_context* ctx, const std::vector<const poise_clip*>& clips,
                    const std::vector<std::string>& outputs) {
  for (const poise_clip* clip : clips)
    for (const std::string& out : outputs)
      if (!out.empty() && poise_clip_check_output(clip, out.c_str()) != POISE_OK) {
        std::fprintf(stderr, "poise: %s\n", poise_last_error(ctx));
        return false;
      }
  return true;
}

std::string motionExtension(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".glb" || ext == ".fbx" || ext == ".bvh" ? ext : "";
}

bool motionOutputAllowed(const std::string& path) {
  if (path.empty() || !motionExtension(path).empty()) return true;
  std::fprintf(stderr, "poise: -o %s: the motion is written as .glb (glTF binary), .fbx or .bvh; name it so\n",
               path.c_str());
  return false;
}

int exportGltf(poise_context* ctx, const poise_clip* clip, const std::string& path, const poise_result* result,
               const OutputFiles& files) {
  poise_export_def def;
  poise_export_def_default(&def);
  def.result = result;
  def.rig_skeleton = files.rig_skeleton ? 1 : 0;
  def.keep_units = files.keep_units ? 1 : 0;
  def.root_motion = files.root_motion;
  def.frame_rate = files.fps;
  def.range_only = files.range_only ? 1 : 0;
  if (poise_status s = poise_clip_export(clip, path.c_str(), &def)) return failWith(ctx, s);
  const std::string ext = motionExtension(path);
  std::printf("%s: %s\n", ext == ".fbx" ? "FBX" : ext == ".bvh" ? "BVH" : "glTF", path.c_str());
  return 0;
}

std::string perAnimationPath(const std::string& path, const std::string& animation) {
  std::string safe;
  for (char c : animation) safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  static const std::string kReport = ".report.json";
  const size_t slash = path.find_last_of('/');
  size_t cut = path.size() >= kReport.size() && path.compare(path.size() - kReport.size(), kReport.size(), kReport) == 0
                   ? path.size() - kReport.size()
                   : path.rfind('.');
  if (cut == std::string::npos || (slash != std::string::npos && cut < slash)) cut = path.size();
  return path.substr(0, cut) + "_" + safe + path.substr(cut);
}

int exportAnimations(poise_context* ctx, const std::vector<const poise_clip*>& clips,
                     const std::vector<const poise_result*>& results, const OutputFiles& files) {
  if (files.gltf.empty() || clips.empty()) return 0;
  // Names as in the file; a repeated one gets its index so every animation keeps a name of its own.
  std::vector<std::string> names;
  for (size_t i = 0; i < clips.size(); ++i) {
    poise_clip_info info;
    info.struct_size = sizeof info;
    std::string name = poise_clip_get_info(clips[i], &info) == POISE_OK ? info.animation_name : "";
    if (name.empty() || std::find(names.begin(), names.end(), name) != names.end()) name += "_" + std::to_string(i);
    names.push_back(name);
  }
  auto result_of = [&](size_t i) { return i < results.size() ? results[i] : nullptr; };
  if (files.split_anims || files.rig_skeleton) {
    int rc = 0;
    for (size_t i = 0; i < clips.size(); ++i)
      if (exportGltf(ctx, clips[i], perAnimationPath(files.gltf, names[i]), result_of(i), files))
        rc = 1;
    return rc;
  }
  std::vector<poise_export_item> items(clips.size());
  for (size_t i = 0; i < clips.size(); ++i) {
    poise_export_item_default(&items[i]);
    items[i].clip = clips[i];
    items[i].result = result_of(i);
    items[i].animation_name = names[i].c_str();
  }
  poise_export_def def;
  poise_export_def_default(&def);
  def.frame_rate = files.fps;
  def.keep_units = files.keep_units ? 1 : 0;
  def.root_motion = files.root_motion;
  if (poise_status s = poise_export_gltf_multi(items.data(), static_cast<int32_t>(items.size()), files.gltf.c_str(), &def))
    return failWith(ctx, s);
  std::printf("glTF: %s (%zu animations)\n", files.gltf.c_str(), items.size());
  return 0;
}

int finishSolve(poise_context* ctx, const poise_clip* clip, poise_status status, poise_result* result,
                const OutputFiles& files, const RagdollSettings& ragdoll, bool quiet) {
  const CallError solve_error(ctx, status);
  if (!quiet) std::fprintf(stderr, "\n");
  if (!result) return solve_error.print();
  printResult(result);
  int rc = writeOutputs(ctx, clip, result, files, ragdoll);
  if (status != POISE_OK) rc = solve_error.print();
  return rc;
}

int writeOutputs(poise_context* ctx, const poise_clip* clip, poise_result* result, const OutputFiles& files,
                 const RagdollSettings& ragdoll) {
  int rc = 0;
  if (ragdoll.validate && validateResult(ctx, result, ragdoll)) rc = 1;
  if (!files.gltf.empty() && exportGltf(ctx, clip, files.gltf, result, files)) rc = 1;
  if (!files.html.empty()) {
    if (poise_status h = poise_result_write_html(result, files.html.c_str(), nullptr)) rc = failWith(ctx, h);
    else std::printf("html: %s\n", files.html.c_str());
  }
  if (!files.report.empty()) {
    if (poise_status w = poise_result_write_report(result, files.report.c_str())) rc = failWith(ctx, w);
    else std::printf("report: %s\n", files.report.c_str());
  }
  return rc;
}

}  // namespace poise_cli
