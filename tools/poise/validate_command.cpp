#include "validate_command.hpp"

#include <cstdio>

namespace poise_cli {

const char* const kValidateUsage =
    "  validate FILE_OR_REPORT [--anim NAME|INDEX] [--map MAP.json] [--mass KG] [--report R.json]\n"
    "        [--html OUT.html]\n"
    "        [--cycles N] [--substeps N] [--pd-hz F] [--no-self-collision]\n"
    "        play a motion on a Bullet ragdoll (floating pelvis, joint motors, nothing on the\n"
    "        root) and print its tracking error, root drift and whether it fell. A cleanup report\n"
    "        (R.json from `poise clean`): the cleaned motion with and without its joint torques\n"
    "        as feedforward and the raw input, written with a \"bullet\" section to --report\n"
    "        (default <name>.validated.json; --html: its page, with the tracking); a motion\n"
    "        file: its raw retargeted input, PD only.\n"
    "        Exit 1 when the cleaned motion with feedforward fell. `clean --validate` (same\n"
    "        options) adds the section to the clean's report.\n";

poise_validate_def RagdollFlags::def() const {
  poise_validate_def d;
  poise_validate_def_default(&d);
  if (cycles > 0) d.cycles = cycles;
  if (substeps > 0) d.substeps = substeps;
  if (pd_hz >= 0.0) d.pd_frequency_hz = pd_hz;
  if (no_self_collision) d.self_collision = 0;
  return d;
}

void printValidation(const poise_validation_info& info) {
  static const char* names[3] = {"cleaned_ff", "cleaned_pd", "input_pd"};
  std::printf("ragdoll (Bullet)   tracking RMS   max       root drift  fell\n");
  for (int i = 0; i < 3; ++i) {
    const poise_ragdoll_run& r = info.runs[i];
    if (!r.played) continue;
    std::printf("  %-12s %10.1f mm %8.1f mm %8.3f m   ", names[i], r.tracking_rms_mm, r.tracking_max_mm,
                r.root_drift_m);
    if (r.fell) std::printf("yes, at %.2f s\n", r.fell_at_s);
    else std::printf("no\n");
  }
}

int validateResult(poise_context* ctx, poise_result* result, const RagdollFlags& flags) {
  const poise_validate_def def = flags.def();
  poise_validation_info info;
  info.struct_size = sizeof info;
  if (poise_status s = poise_result_validate(result, &def, &info)) {
    std::fprintf(stderr, "poise: %s (%s)\n", poise_last_error(ctx), poise_status_name(s));
    return 1;
  }
  printValidation(info);
  return info.runs[POISE_RAGDOLL_CLEANED_FF].fell ? 1 : 0;
}

int validateReport(poise_context* ctx, const std::string& path, const std::string& out_report,
                   const RagdollFlags& flags, const std::string& html) {
  poise_result* result = nullptr;
  if (poise_status s = poise_result_load_report(ctx, path.c_str(), &result)) {
    std::fprintf(stderr, "poise: %s (%s)\n", poise_last_error(ctx), poise_status_name(s));
    return 1;
  }
  int rc = validateResult(ctx, result, flags);
  std::string out = out_report;
  if (out.empty()) {
    const size_t dot = path.rfind(".json");
    out = (dot == std::string::npos ? path : path.substr(0, dot)) + ".validated.json";
  }
  if (out == path) {
    std::fprintf(stderr, "poise: refusing to overwrite the report read (%s); give another --report\n", path.c_str());
    rc = 1;
  } else if (poise_status s = poise_result_write_report(result, out.c_str())) {
    std::fprintf(stderr, "poise: %s (%s)\n", poise_last_error(ctx), poise_status_name(s));
    rc = 1;
  } else {
    std::printf("report: %s\n", out.c_str());
  }
  if (!html.empty()) {
    if (html == path || html == out) {
      std::fprintf(stderr, "poise: --html must name a file of its own\n");
      rc = 1;
    } else if (poise_status s = poise_result_write_html(result, html.c_str(), nullptr)) {
      std::fprintf(stderr, "poise: %s (%s)\n", poise_last_error(ctx), poise_status_name(s));
      rc = 1;
    } else {
      std::printf("html: %s\n", html.c_str());
    }
  }
  poise_result_destroy(result);
  return rc;
}

}  // namespace poise_cli
