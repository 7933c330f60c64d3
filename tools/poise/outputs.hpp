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
extern const OptionGroup kGltfOptions;   // -o/--output, --rig-skeleton, --fps, --split-anims
extern const OptionGroup kExportOptions; // --root-motion, --keep-units (how -o writes the skeleton)
extern const OptionGroup kHtmlOption;    // --html
extern const OptionGroup kRangeOnlyOption;  // --range-only (clean, edit, batch)

struct OutputFiles {
  std::string report, gltf, html;  // empty: not written
  bool rig_skeleton = false;       // the glTF holds the rig, a box per link
  int32_t root_motion = POISE_ROOT_MOTION_HIPS;
  bool keep_units = false;         // joints in the source's units under a scaled root node
  double fps = 0.0;                // the written frame rate; 0: the source's (--fps source)
  bool split_anims = false;        // --anim all: a file per animation, not one file
  bool range_only = false;         // a range's result alone, not in its whole clip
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
// (or, without one, its retargeted reference); a range's result in its whole clip unless
// range_only.
int exportGltf(poise_context* ctx, const poise_clip* clip, const std::string& path, const poise_result* result,
               const OutputFiles& files);

// "dir/out.glb" for animation "Walk" -> "dir/out_Walk.glb" ("x.report.json" -> "x_Walk.report.json"):
// the output of one animation under --anim all. Characters other than letters, digits, '-'
// and '.' become '_'.
std::string perAnimationPath(const std::string& path, const std::string& animation);

// --anim all: every clip's motion (its result's, or its reference where results is empty or
// holds NULL) into files.gltf, or one file per animation with --split-anims. 1 on failure.
int exportAnimations(poise_context* ctx, const std::vector<const poise_clip*>& clips,
                     const std::vector<const poise_result*>& results, const OutputFiles& files);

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
