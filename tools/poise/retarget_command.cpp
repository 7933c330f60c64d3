// `poise retarget`: import and retarget only, a preview of the mapping.
#include <cstdio>
#include <vector>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "file_names.hpp"
#include "outputs.hpp"
#include "result_printing.hpp"

namespace poise_cli {
namespace {

// --anim all: every animation retargeted, all of them in one glTF (or one each), a report each.
int retargetAll(poise_context* ctx, const std::string& input, const InputSettings& in, const OutputFiles& out) {
  std::vector<ClipHandle> clips = loadAllClips(ctx, input, in);
  if (clips.empty()) return 1;
  std::vector<const poise_clip*> raw;
  std::vector<std::string> outputs = {out.gltf}, reports;
  for (const ClipHandle& c : clips) {
    raw.push_back(c.get());
    if (!out.report.empty()) reports.push_back(perAnimationPath(out.report, animationName(c.get())));
    if (out.split_anims) outputs.push_back(perAnimationPath(out.gltf, animationName(c.get())));
  }
  outputs.insert(outputs.end(), reports.begin(), reports.end());
  if (!outputsAllowed(ctx, raw, outputs)) return 1;
  if (!motionOutputAllowed(out.gltf)) return 2;
  for (const poise_clip* c : raw) printClipSummary(c);
  int rc = exportAnimations(ctx, raw, {}, out);
  for (size_t i = 0; i < reports.size(); ++i) {
    if (poise_status s = poise_clip_write_report(raw[i], reports[i].c_str())) rc = failWith(ctx, s);
    else std::printf("report: %s\n", reports[i].c_str());
  }
  return rc;
}

int runRetarget(const Invocation& inv) {
  if (inv.positionals.size() != 1) return usageError(inv, "one input file, IN");
  const std::string& input = inv.positionals[0];
  InputSettings in;
  OutputFiles out;
  if (!readInputSettings(inv, in) || !readOutputFiles(inv, out)) return 2;
  if (out.report.empty() && out.gltf.empty()) out.report = stem(input) + ".report.json";

  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  if (in.all_animations()) return retargetAll(ctx.get(), input, in, out);
  ClipHandle clip = loadClip(ctx.get(), input, in);
  if (!clip) return 1;
  if (!outputsAllowed(ctx.get(), {clip.get()}, {out.gltf, out.report})) return 1;
  if (!motionOutputAllowed(out.gltf)) return 2;
  printClipSummary(clip.get());
  int rc = 0;
  if (!out.gltf.empty()) rc = exportGltf(ctx.get(), clip.get(), out.gltf, nullptr, out);
  if (!out.report.empty()) {
    if (poise_status s = poise_clip_write_report(clip.get(), out.report.c_str())) rc = failWith(ctx.get(), s);
    else std::printf("report: %s\n", out.report.c_str());
  }
  return rc;
}

}  // namespace

const Command kRetargetCommand = {
    "retarget",
    "import and retarget only: a preview of the bone mapping",
    "retarget IN [options]",
    "Import and retarget IN only: -o writes the retargeted reference on the source skeleton as .glb,\n"
    ".fbx or .bvh (a preview of the mapping); the report holds the rig and the reference (written by\n"
    "default, <name>.report.json, when there is no -o). The motion keeps the source's frame rate\n"
    "unless --fps N. --anim all retargets every animation: one glTF holding all of them under\n"
    "their names (--split-anims: OUT_<animation>.glb each; FBX and BVH need it) and a report each (<name>_<animation>.report.json).\n",
    {&kInputOptions, &kReportOption, &kGltfOptions, &kExportOptions},
    runRetarget};

}  // namespace poise_cli
