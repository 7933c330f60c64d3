#include "pipeline/run_checks.hpp"
#include "poise/error.hpp"
#include "poise/pipeline.hpp"

namespace poise {

Run runEdit(const Run& start, const EditOptions& options, const CleanupProgressFn& progress) {
  // The parameters are checked first, then the start.
  validateEditParameters(options.target);
  if (!start.edit_base || !start.solve.physics.cyclic)
    throw Error(ErrorCode::InvalidArgument, "edit: the start result is not cyclic (clean the clip with cyclic = 1 first)");
  if (!start.solve.solved())
    throw Error(ErrorCode::InvalidArgument,
                std::string("edit: the start result is not solved (") + solveStatusName(start.solve.status) + ")");
  Run run;
  run.kind = RunKind::Edit;
  run.source = start.source;
  run.rig = start.rig;
  run.settings = options.solve;
  run.first_frame = start.first_frame;
  run.ground_offset_m = start.ground_offset_m;
  run.edit_base = start.edit_base;
  EditResult e = editCycle(start.rig, *start.edit_base, start.solve, start.edit_params, options,
                           pipeline::recording(progress, run.progress));
  run.solve = std::move(e.result);
  run.edit_params = e.params;
  run.edit_base_params = e.base;
  run.increments = start.increments;
  run.increments.insert(run.increments.end(), e.increments.begin(), e.increments.end());
  EditSection section;
  section.kind = "edit";
  section.params = e.params;
  if (section.params.stride_m <= 0.0) section.params.stride_m = e.base.stride_m;
  if (section.params.frames <= 0) section.params.frames = e.base.frames;
  section.base = e.base;
  section.increments = run.increments;
  run.edit = section;
  run.checks = pipeline::checkRun(run.rig, run.solve);
  return run;
}

}  // namespace poise
