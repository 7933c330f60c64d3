// `poise validate`: play a motion on the Bullet ragdoll. A cleanup report (JSON) is read back
// and played with its torques; any other file is imported and its raw retargeted input
// played, PD only.
#include <cstdio>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "outputs.hpp"
#include "ragdoll_check.hpp"
#include "result_printing.hpp"
#include "solve_options.hpp"

namespace poise_cli {
namespace {

// The report read back and validated, rewritten with its "bullet" section at `report` (default
// <stem>.validated.json beside it: the report read is never replaced); `html`, when not empty,
// also gets the validated result's page (rig boxes: a report does not carry the source character).
int validateReport(poise_context* ctx, const std::string& path, const OutputFiles& files,
                   const RagdollSettings& ragdoll) {
  ResultHandle result;
  if (poise_status s = poise_result_load_report(ctx, path.c_str(), receive(result))) return failWith(ctx, s);
  int rc = validateResult(ctx, result.get(), ragdoll);
  std::string out = files.report;
  if (out.empty()) {
    const size_t dot = path.rfind(".json");
    out = (dot == std::string::npos ? path : path.substr(0, dot)) + ".validated.json";
  }
  if (out == path) {
    std::fprintf(stderr, "poise: refusing to overwrite the report read (%s); give another --report\n", path.c_str());
    rc = 1;
  } else if (poise_status s = poise_result_write_report(result.get(), out.c_str())) {
    rc = failWith(ctx, s);
  } else {
    std::printf("report: %s\n", out.c_str());
  }
  if (!files.html.empty()) {
    if (files.html == path || files.html == out) {
      std::fprintf(stderr, "poise: --html must name a file of its own\n");
      rc = 1;
    } else if (poise_status s = poise_result_write_html(result.get(), files.html.c_str(), nullptr)) {
      rc = failWith(ctx, s);
    } else {
      std::printf("html: %s\n", files.html.c_str());
    }
  }
  return rc;
}

int validateMotionFile(poise_context* ctx, const std::string& path, const InputSettings& in,
                       const OutputFiles& files, const RagdollSettings& ragdoll) {
  ClipHandle clip = loadClip(ctx, path, in);
  if (!clip) return 1;
  if (!outputsAllowed(ctx, {clip.get()}, {files.report})) return 1;
  printClipSummary(clip.get());
  const poise_validate_def def = validateDef(ragdoll);
  poise_validation_info info;
  info.struct_size = sizeof info;
  if (poise_status s = poise_clip_validate(clip.get(), &def, &info)) return failWith(ctx, s);
  printValidation(info);
  if (files.report.empty()) return 0;
  if (poise_status w = poise_clip_write_report(clip.get(), files.report.c_str())) return failWith(ctx, w);
  std::printf("report: %s\n", files.report.c_str());
  return 0;
}

int runValidate(const Invocation& inv) {
  if (inv.positionals.size() != 1) return usageError(inv, "one input, a motion file or a cleanup report");
  const std::string& input = inv.positionals[0];
  InputSettings in;
  RagdollSettings ragdoll;
  OutputFiles files;
  if (!readInputSettings(inv, in) || !readRagdollSettings(inv, ragdoll) || !readOutputFiles(inv, files)) return 2;
  if (in.all_animations()) return usageError(inv, "--anim all is for retarget, clean, batch and info; validate takes one animation");
  const std::string ext = input.size() >= 5 ? input.substr(input.size() - 5) : std::string();
  const bool report = ext == ".json" || ext == ".JSON";
  if (!report && !files.html.empty())
    return usageError(inv, "--html is for a cleanup report (a motion file has no result to show)");
  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  if (report) return validateReport(ctx.get(), input, files, ragdoll);
  return validateMotionFile(ctx.get(), input, in, files, ragdoll);
}

}  // namespace

const Command kValidateCommand = {
    "validate",
    "play a motion or a cleanup report on a Bullet ragdoll",
    "validate FILE_OR_REPORT [options]",
    "Play a motion on a Bullet ragdoll (floating pelvis, joint motors, nothing on the root) and\n"
    "print its tracking error, root drift and whether it fell. A cleanup report (R.json from\n"
    "`poise clean`): the cleaned motion with and without its joint torques as feedforward and the\n"
    "raw input, written with a \"bullet\" section to --report (default <name>.validated.json;\n"
    "--html: its page, with the tracking); a motion file: its raw retargeted input, PD only (its\n"
    "report only with --report). Exit 1 when the cleaned motion with feedforward fell.\n"
    "--controller tracking adds the runs cleaned_tracking and input_tracking: PD and feedforward\n"
    "plus a balance layer through the feet touching the ground (docs/ragdoll.md).\n"
    "`clean --validate` (same ragdoll options) adds the section to the clean's report.\n",
    {&kInputOptions, &kRagdollOptions, &kReportOption, &kHtmlOption},
    runValidate};

}  // namespace poise_cli
