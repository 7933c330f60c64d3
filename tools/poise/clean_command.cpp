// `poise clean`: import a clip, optimize it into a physically valid motion, write its report.
#include <cstdio>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "file_names.hpp"
#include "outputs.hpp"
#include "result_printing.hpp"
#include "solve_options.hpp"

namespace poise_cli {
namespace {

int runClean(const Invocation& inv) {
  if (inv.positionals.size() > 1) return usageError(inv, "one input file at most");
  const std::string input = inv.positionals.empty() ? POISE_DEFAULT_CLIP : inv.positionals[0];
  InputSettings in;
  SolveOptions solve;
  RagdollSettings ragdoll;
  OutputFiles out;
  if (!readInputSettings(inv, in) || !readSolveOptions(inv, solve) || !readRagdollSettings(inv, ragdoll) ||
      !readOutputFiles(inv, out))
    return 2;
  if (out.report.empty()) out.report = stem(input) + ".report.json";
  if (!out.html.empty() && (out.html == out.report || out.html == out.gltf))
    return usageError(inv, "--html must name a file of its own, not the report or the motion output");

  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  ClipHandle clip = loadClip(ctx.get(), input, in);
  if (!clip) return 1;
  if (!outputsAllowed(ctx.get(), {clip.get()}, {out.report, out.gltf, out.html})) return 1;
  if (!motionOutputAllowed(out.gltf)) return 2;
  printClipSummary(clip.get());
  poise_cleanup_def def;
  fillCleanupDef(solve, def);
  ResultHandle result;
  const poise_status s = poise_clip_clean(clip.get(), &def, receive(result));
  return finishSolve(ctx.get(), clip.get(), s, result.get(), out, ragdoll, solve.quiet);
}

}  // namespace

const Command kCleanCommand = {
    "clean",
    "optimize a motion into a physically valid one and write its report",
    "clean [IN] [options]",
    "Import IN (default: the bundled CMU 01_01 jump), retarget it, optimize it into a physically\n"
    "valid motion and write the JSON report (default: <name>.report.json); -o also writes the\n"
    "cleaned motion on the source skeleton (.glb, .fbx or .bvh), --html a self-contained HTML report\n"
    "that plays the input beside the cleaned motion (opens offline).\n"
    "With --cyclic the range's last frame is the first frame of the next cycle, unless\n"
    "--cyclic-offset gives the offset between cycles; then every frame of the range is optimized.\n"
    "The range is moved so its lowest foot corner touches the ground, unless --keep-ground.\n"
    "--load-spread W: a sole on one corner is valid but a ragdoll's box foot rolls off it\n"
    "(docs/ragdoll.md). --validate plays the result on the Bullet ragdoll (see poise validate).\n",
    {&kInputOptions, &kRangeOption, &kCleanupOptions, &kSolveOptions, &kValidateOption, &kRagdollOptions,
     &kReportOption, &kGltfOptions, &kHtmlOption},
    runClean,
    {{"--increment-schedule", "it is for edit and transition --b-heading; clean uses --schedule"}}};

}  // namespace poise_cli
