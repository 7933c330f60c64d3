// Reads back a cleanup report written by cleanupReportJson (docs/report.md): the rig, the
// cleaned motion with its forces, the reference it was optimized against and the physics, so a
// report can be validated again (`poise validate REPORT.json`) without its source file.
#pragma once
#include <string>

#include "poise/cleanup.hpp"
#include "poise/report.hpp"
#include "poise/rig.hpp"

namespace poise {

struct LoadedCleanup {
  ReportHeader header;
  double retarget_rms_mm = 0.0;
  Rig rig;
  CleanupResult result;  // status, message, steps, solution, physics, reference, ground shift
};

// Throws poise::Error: FileNotFound, or ImportFailed naming what is missing or malformed (a
// report of an older version without "reference" or the rig's shapes, a retarget-only report).
LoadedCleanup readCleanupReport(const std::string& path);

}  // namespace poise
