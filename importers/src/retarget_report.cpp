#include "poise/importers/retarget_report.hpp"

#include "poise/report.hpp"

namespace poise {

std::string retargetReportJson(const SourceClip& source, const RetargetResult& retarget,
                               const RagdollValidation* ragdoll) {
  ReportHeader h;
  h.status = "retargeted";
  h.message = "import and retarget only; poise_clip_clean (poise clean) makes the physically valid motion";
  h.source_path = source.source_path;
  h.animation = source.animation_name;
  h.bone_map = retarget.map.name;
  h.unit_name = source.unit_name;
  h.unit_scale = source.unit_scale;
  h.ground_offset_m = retarget.ground_offset;
  h.warnings = retarget.warnings;
  h.mass_from_stature = retarget.mass_from_stature;
  return reportJson(h, retarget.rig, retarget.reference, retarget.quality, ragdoll);
}

}  // namespace poise
