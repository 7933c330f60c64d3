// `poise validate` and `poise clean --validate`: the Bullet ragdoll check through the C API.
#pragma once
#include <string>

#include "poise.h"

namespace poise_cli {

struct RagdollFlags {
  int cycles = 0, substeps = 0;  // 0: the library's defaults
  double pd_hz = -1.0;           // < 0: default
  bool no_self_collision = false;
  poise_validate_def def() const;
};

// Validates a result and prints the three runs; returns 0, or 1 when the cleaned motion with
// feedforward fell or the call failed.
int validateResult(poise_context* ctx, poise_result* result, const RagdollFlags& flags);

// Prints one validation's runs as a table.
void printValidation(const poise_validation_info& info);

// `poise validate REPORT.json`: a cleanup report read back and validated; the report is
// rewritten with its "bullet" section at `out_report` (default: REPORT itself is left alone and
// <stem>.validated.json is written beside it).
// `html`, when not empty, also gets the HTML page of the validated result (rig boxes: a
// report does not carry the source character).
int validateReport(poise_context* ctx, const std::string& path, const std::string& out_report,
                   const RagdollFlags& flags, const std::string& html);

extern const char* const kValidateUsage;

}  // namespace poise_cli
