#include "pipeline/run_checks.hpp"
#include "poise/pipeline.hpp"
#include "poise/report_reader.hpp"

namespace poise {

Run runFromReport(const std::string& path) {
  LoadedCleanup loaded = readCleanupReport(path);
  Run run;
  run.rig = std::move(loaded.rig);
  run.solve = std::move(loaded.result);
  run.source.path = loaded.header.source_path;
  run.source.animation = loaded.header.animation;
  run.source.bone_map = loaded.header.bone_map;
  run.source.unit_name = loaded.header.unit_name;
  run.source.unit_scale = loaded.header.unit_scale;
  run.ground_offset_m = loaded.header.ground_offset_m;
  run.source.retarget_rms_mm = loaded.retarget_rms_mm;
  run.source.warnings = loaded.header.warnings;
  run.source.mass_from_stature = loaded.header.mass_from_stature;
  run.settings.method =
      loaded.header.method == "relaxation" ? ComplementarityMethod::Relaxation : ComplementarityMethod::ExactPenalty;
  run.settings.physics = run.solve.physics;
  run.checks = pipeline::checkRun(run.rig, run.solve);
  return run;
}

}  // namespace poise
