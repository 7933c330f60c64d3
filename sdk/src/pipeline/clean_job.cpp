#include "pipeline/run_checks.hpp"
#include "poise/pipeline.hpp"

namespace poise {

Run runCleanup(const Rig& rig, const LinkTrajectory& clip, const TimeRange& range, const RunSource& source,
               const SolveSettings& settings, const CleanupProgressFn& progress) {
  const LinkTrajectory reference = framesInRange(clip, range, "cleanup");
  Run run;
  run.kind = RunKind::Cleanup;
  run.source = source;
  run.rig = rig;
  run.settings = settings;
  run.first_frame = firstFrameOf(clip, range);
  run.solve = cleanup(rig, reference, settings, pipeline::recording(progress, run.progress));
  if (run.solve.physics.cyclic) {
    auto base = std::make_shared<EditBase>();
    base->targets = run.solve.reference;
    base->offset = run.solve.physics.offset;
    base->gravity = run.solve.physics.gravity;
    run.edit_base = base;
    run.edit_base_params = baseParameters(*base);
  }
  run.ground_offset_m = source.ground_offset_m + run.solve.ground_shift_m;
  run.checks = pipeline::checkRun(rig, run.solve);
  return run;
}

}  // namespace poise
