// `poise clean`: import a clip, optimize it into a physically valid motion, write its report.
#include <cstdio>
#include <vector>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "file_names.hpp"
#include "outputs.hpp"
#include "result_printing.hpp"
#include "solve_options.hpp"
#include "windows_command.hpp"
#include "windows_slurm.hpp"

namespace poise_cli {
namespace {

// --anim all: each animation solved on its own (a clip each), its report and HTML page under
// its name, and all the cleaned motions in one glTF (or one each).
int cleanAll(poise_context* ctx, const std::string& input, const InputSettings& in, const SolveOptions& solve,
             const RagdollSettings& ragdoll, const OutputFiles& out) {
  std::vector<ClipHandle> clips = loadAllClips(ctx, input, in);
  if (clips.empty()) return 1;
  std::vector<const poise_clip*> raw;
  std::vector<OutputFiles> per;
  std::vector<std::string> outputs = {out.gltf};
  for (const ClipHandle& c : clips) {
    raw.push_back(c.get());
    OutputFiles f = out;
    f.gltf.clear();
    f.report = perAnimationPath(out.report, animationName(c.get()));
    if (!out.html.empty()) f.html = perAnimationPath(out.html, animationName(c.get()));
    if (out.split_anims) outputs.push_back(perAnimationPath(out.gltf, animationName(c.get())));
    outputs.push_back(f.report);
    outputs.push_back(f.html);
    per.push_back(f);
  }
  if (!outputsAllowed(ctx, raw, outputs)) return 1;
  if (!motionOutputAllowed(out.gltf)) return 2;
  int rc = 0;
  std::vector<ResultHandle> results;
  std::vector<const poise_clip*> cleaned;
  std::vector<const poise_result*> cleaned_results;
  for (size_t i = 0; i < raw.size(); ++i) {
    printClipSummary(raw[i]);
    poise_cleanup_def def;
    fillCleanupDef(solve, def);
    ResultHandle result;
    const poise_status s = poise_clip_clean(clips[i].get(), &def, receive(result));
    if (finishSolve(ctx, raw[i], s, result.get(), per[i], ragdoll, solve.quiet)) rc = 1;
    if (result) {
      cleaned.push_back(raw[i]);
      cleaned_results.push_back(result.get());
      results.push_back(std::move(result));
    } else {
      std::fprintf(stderr, "poise: animation '%s' has no result and is left out of the glTF\n",
                   animationName(raw[i]).c_str());
    }
  }
  if (exportAnimations(ctx, cleaned, cleaned_results, out)) rc = 1;
  return rc;
}

int runClean(const Invocation& inv) {
  if (inv.positionals.size() > 1) return usageError(inv, "one input file at most");
  const std::string input = inv.positionals.empty() ? POISE_DEFAULT_CLIP : inv.positionals[0];
  InputSettings in;
  SolveOptions solve;
  RagdollSettings ragdoll;
  OutputFiles out;
  WindowSettings windows;
  CleanScheduler scheduler;
  if (!readInputSettings(inv, in) || !readSolveOptions(inv, solve) || !readRagdollSettings(inv, ragdoll) ||
      !readOutputFiles(inv, out) || !readWindowSettings(inv, windows) || !readCleanScheduler(inv, scheduler))
    return 2;
  if (out.report.empty()) out.report = stem(input) + ".report.json";
  if (!out.html.empty() && (out.html == out.report || out.html == out.gltf))
    return usageError(inv, "--html must name a file of its own, not the report or the motion output");

  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  if (in.all_animations()) return cleanAll(ctx.get(), input, in, solve, ragdoll, out);
  ClipHandle clip = loadClip(ctx.get(), input, in);
  if (!clip) return 1;
  if (!outputsAllowed(ctx.get(), {clip.get()}, {out.report, out.gltf, out.html})) return 1;
  if (!motionOutputAllowed(out.gltf)) return 2;
  printClipSummary(clip.get());
  const int windowed = cleanInWindows(inv, ctx.get(), clip.get(), input, solve, windows, out, ragdoll);
  if (windowed >= 0) return windowed;
  if (scheduler.slurm) std::printf("poise: the range is one problem: cleaned here, not through Slurm\n");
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
    "that plays the input beside the cleaned motion (opens offline). The motion keeps the source's\n"
    "frame rate (the solve runs at --solve-fps, default 60) unless --fps N.\n"
    "--anim all cleans every animation on its own: one glTF holding all of them under their names\n"
    "(--split-anims: OUT_<animation>.glb each; FBX and BVH need it), and a report (and --html page) each, named\n"
    "<name>_<animation>.report.json.\n"
    "With --range, -o holds the whole clip: the source outside the range, the cleaned range in\n"
    "place, its offset from the source fading out over 6 frames past each end (--range-only:\n"
    "the range alone, from time 0).\n"
    "With --cyclic the range's last frame is the first frame of the next cycle, unless\n"
    "--cyclic-offset gives the offset between cycles; then every frame of the range is optimized.\n"
    "The range is moved so its lowest foot corner touches the ground, unless --keep-ground.\n"
    "--load-spread W: a sole on one corner is valid but a ragdoll's box foot rolls off it\n"
    "(docs/ragdoll.md). --validate plays the result on the Bullet ragdoll (see poise validate).\n"
    "A range longer than --window (default 2 s) is cut into overlapping windows, each solved in\n"
    "its own process (-j N at once; plan and results in the work folder, reused by a rerun), then\n"
    "joined: the seams re-solved between held neighbours, the whole take validated, the report\n"
    "with windows[] and seams[] (docs/windows.md). Cyclic and in-place ranges longer than a\n"
    "window are refused: --window off cleans them as one problem.\n"
    "--scheduler slurm: the windows as one Slurm job array (window-solve), the join as a job after\n"
    "it (window-join); waits and prints the join's output (--no-wait: returns once submitted).\n",
    {&kInputOptions, &kRangeOption, &kCleanupOptions, &kSolveOptions, &kValidateOption, &kRagdollOptions,
     &kReportOption, &kGltfOptions, &kExportOptions, &kRangeOnlyOption, &kHtmlOption, &kWindowOptions,
     &kCleanSchedulerOptions},
    runClean,
    {{"--increment-schedule", "it is for edit and transition --b-heading; clean uses --schedule"}}};

}  // namespace poise_cli
