#include "poise/report.hpp"
#include "poise/run.hpp"

namespace poise {

std::string reportJson(const Run& run) {
  CleanupReport report;
  report.header.source_path = run.source.path;
  report.header.animation = run.source.animation;
  report.header.bone_map = run.source.bone_map;
  report.header.unit_name = run.source.unit_name;
  report.header.unit_scale = run.source.unit_scale;
  report.header.ground_offset_m = run.ground_offset_m;
  report.header.warnings = run.source.warnings;
  report.header.mass_from_stature = run.source.mass_from_stature;
  report.header.method = run.settings.method == ComplementarityMethod::ExactPenalty ? "penalty" : "relaxation";
  report.rig = &run.rig;
  report.reference = &run.solve.reference;
  report.result = &run.solve;
  report.residuals = run.checks.residuals;
  report.input_hand_of_god = run.checks.input_hand_of_god;
  report.output_hand_of_god = run.checks.output_hand_of_god;
  report.deviation = run.checks.deviation;
  report.quality.rms_mm = run.source.retarget_rms_mm;
  report.feet = run.checks.feet;
  report.edit = run.edit ? &*run.edit : nullptr;
  report.in_place = run.in_place ? &*run.in_place : nullptr;
  report.windows = run.windows ? &*run.windows : nullptr;
  report.ragdoll = run.ragdoll ? &*run.ragdoll : nullptr;
  return cleanupReportJson(report);
}

HtmlReportInput htmlReportInput(const Run& run, const std::string& report_json) {
  HtmlReportInput in;
  in.report_json = report_json;
  in.rig = &run.rig;
  in.input = &run.solve.reference;
  in.input_hand_of_god = &run.checks.input_hand_of_god;
  in.output_hand_of_god = &run.checks.output_hand_of_god;
  in.cyclic = run.solve.physics.cyclic;
  in.progress = run.progress;
  return in;
}

}  // namespace poise
