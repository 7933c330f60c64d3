// What the commands print on stdout about a clip and a result.
#pragma once
#include "poise.h"

namespace poise_cli {

// The clip's frames, skeleton, bone map and rig, three lines.
void printClipSummary(const poise_clip* clip);

// The solve: status, steps, residuals, hand of god, deviation, and an edit's increments and feet.
void printResult(const poise_result* result);

}  // namespace poise_cli
