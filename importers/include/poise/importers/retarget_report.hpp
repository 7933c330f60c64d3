// The report of a clip that was imported and retargeted but not cleaned: its rig, its
// reference and, when played, the input's ragdoll run (docs/report.md).
#pragma once
#include <string>

#include "poise/importers/retarget.hpp"
#include "poise/ragdoll.hpp"
#include "poise/source_clip.hpp"

namespace poise {

std::string retargetReportJson(const SourceClip& source, const RetargetResult& retarget,
                               const RagdollValidation* ragdoll = nullptr);

}  // namespace poise
