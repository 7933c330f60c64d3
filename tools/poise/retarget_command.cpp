// `poise retarget`: import and retarget only, a preview of the mapping.
#include <cstdio>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "file_names.hpp"
#include "outputs.hpp"
#include "result_printing.hpp"

namespace poise_cli {
namespace {

int runRetarget(const Invocation& inv) {
  if (inv.positionals.size() != 1) return usageError(inv, "one input file, IN");
  const std::string& input = inv.positionals[0];
  InputSettings in;
  OutputFiles out;
  if (!readInputSettings(inv, in) || !readOutputFiles(inv, out)) return 2;
  if (out.report.empty() && out.gltf.empty()) out.report = stem(input) + ".report.json";

  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  ClipHandle clip = loadClip(ctx.get(), input, in);
  if (!clip) return 1;
  if (!outputsAllowed(ctx.get(), {clip.get()}, {out.gltf, out.report})) return 1;
  if (!motionOutputAllowed(out.gltf)) return 2;
  printClipSummary(clip.get());
  int rc = 0;
  if (!out.gltf.empty()) rc = exportGltf(ctx.get(), clip.get(), out.gltf, nullptr, out.rig_skeleton);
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
    "default, <name>.report.json, when there is no -o).\n",
    {&kInputOptions, &kReportOption, &kGltfOptions},
    runRetarget};

}  // namespace poise_cli
