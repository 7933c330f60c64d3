#include "outputs.hpp"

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
     {"--rig-skeleton", nullptr, nullptr, "the glTF holds the rig itself, a box per link (for debugging)"}}};

const OptionGroup kHtmlOption = {
    "HTML",
    {{"--html", nullptr, "OUT.html",
      "a self-contained HTML report: input beside result, contacts, hand of god, torques, solver"}}};

bool readOutputFiles(const Invocation& inv, OutputFiles& out) {
  out.rig_skeleton = inv.has("--rig-skeleton");
  if (!readString(inv, "--report", out.report) || !readString(inv, "--output", out.gltf) ||
      !readString(inv, "--html", out.html))
    return false;
  const std::string ext = motionExtension(out.gltf);
  if (out.rig_skeleton && (ext == ".fbx" || ext == ".bvh")) {
    std::fprintf(stderr, "poise: -o %s: --rig-skeleton writes glTF binary only; name it .glb\n", out.gltf.c_str());
    return false;
  }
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
               bool rig_skeleton) {
  poise_export_def def;
  poise_export_def_default(&def);
  def.result = result;
  def.rig_skeleton = rig_skeleton ? 1 : 0;
  if (poise_status s = poise_clip_export(clip, path.c_str(), &def)) return failWith(ctx, s);
  const std::string ext = motionExtension(path);
  std::printf("%s: %s\n", ext == ".fbx" ? "FBX" : ext == ".bvh" ? "BVH" : "glTF", path.c_str());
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
  if (!files.gltf.empty() && exportGltf(ctx, clip, files.gltf, result, files.rig_skeleton)) rc = 1;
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
