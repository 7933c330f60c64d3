#include "ragdoll_check.hpp"

#include <cstdio>

#include "context.hpp"

namespace poise_cli {

void printValidation(const poise_validation_info& info) {
  static const char* names[5] = {"cleaned_ff", "cleaned_pd", "input_pd", "cleaned_tracking", "input_tracking"};
  std::printf("ragdoll (Bullet)       tracking RMS   max       root drift  fell\n");
  for (int i = 0; i < 5; ++i) {
    const poise_ragdoll_run& r = i < 3 ? info.runs[i] : info.tracking_runs[i - 3];
    if (!r.played) continue;
    std::printf("  %-16s %10.1f mm %8.1f mm %8.3f m   ", names[i], r.tracking_rms_mm, r.tracking_max_mm,
                r.root_drift_m);
    if (r.fell) std::printf("yes, at %.2f s\n", r.fell_at_s);
    else std::printf("no\n");
  }
}

int validateResult(poise_context* ctx, poise_result* result, const RagdollSettings& settings) {
  const poise_validate_def def = validateDef(settings);
  poise_validation_info info;
  info.struct_size = sizeof info;
  if (poise_status s = poise_result_validate(result, &def, &info)) return failWith(ctx, s);
  printValidation(info);
  return info.runs[POISE_RAGDOLL_CLEANED_FF].fell ? 1 : 0;
}

}  // namespace poise_cli
