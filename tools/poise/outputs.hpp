// The files a command writes: the options that name them, the check that none of them is an
// input (before any solve), and the writing of a result's report, glTF and HTML page.
#pragma once
#include <string>
#include <vector>

#include "command_line.hpp"
#include "poise.h"
#include "solve_options.hpp"

namespace poise_cli {

extern const OptionGroup kReportOption;  // --report
extern const OptionGroup kGltfOptions;   // -o/--output, --rig-skeleton
extern const OptionGroup kHtmlOption;    // --html

struct OutputFiles {
  std::string report, gltf, html;  // empty: not written
  bool rig_skeleton = false;       // the glTF holds the rig, a box per link
};

bool readOutputFiles(const Invocation& inv, OutputFiles& out);

// The motion's output path (-o) names its format: .glb, .fbx or .bvh (any case); anything else
// is refused before any solve (the library refuses it too), never written as another format.
bool motionOutputAllowed(const std::string& path);
// ".glb", ".fbx" or ".bvh" (lower case) when `path` ends in one, else "".
std::string motionExtension(const std::string& path);

// Every output checked against the clips' inputs before any solve, so that a refusal costs
// no solving time (the writers refuse too, whatever the command checked).
bool outputsAllowed(const poise_context* ctx, const std::vector<const poise_clip*>& clips,
                    const std::vector<std::string>& outputs);

// The clip in the format of the path's extension (poise_clip_export), with the result's motion
// (or, without one, its retargeted reference).
int exportGltf(poise_context* ctx, const poise_clip* clip, const std::string& path, const poise_result* result,
               bool rig_skeleton);

// Plays the result on the ragdoll when asked (its report then has "bullet"), writes the glTF,
// the HTML page and the report; 1 if any of them failed or the ragdoll fell. The report comes
// last: `poise batch` takes a clip whose report exists as done, so it must mark the rest.
int writeOutputs(poise_context* ctx, const poise_clip* clip, poise_result* result, const OutputFiles& files,
                 const RagdollSettings& ragdoll);

// After a solve call returned `status` and (maybe) `result`: prints the result and writes its
// outputs (a failed solve still has its best point written), then the solve's error, if any.
// Call it straight after the solve, before any other C call clears the error message.
int finishSolve(poise_context* ctx, const poise_clip* clip, poise_status status, poise_result* result,
                const OutputFiles& files, const RagdollSettings& ragdoll, bool quiet);

}  // namespace poise_cli
