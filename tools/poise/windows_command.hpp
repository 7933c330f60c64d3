// A long take cleaned in overlapping windows (docs/windows.md): `poise clean`'s --window
// options, its local run (-j N `poise window-solve` children, then the join), and the two stage
// commands a farm runs, `poise window-solve WORK_DIR K` and `poise window-join WORK_DIR`.
#pragma once
#include <string>

#include "command_line.hpp"
#include "handles.hpp"
#include "outputs.hpp"
#include "solve_options.hpp"

namespace poise_cli {

extern const OptionGroup kWindowOptions;  // --window, --overlap, -j/--jobs, --work-dir

struct WindowSettings {
  double window_s = 2.0;  // 0: off
  bool window_given = false;  // --window given: a range it cannot cut is refused, not cleaned whole
  double overlap_s = 0.25;
  int jobs = 1;
  std::string work_dir;  // empty: beside the output, <output without extension>.windows
};

bool readWindowSettings(const Invocation& inv, WindowSettings& out);

// `poise clean` of a range longer than the window: plans it, solves the windows not solved yet
// in child processes, joins them and writes the outputs. Returns -1 when the range fits one
// window (the caller cleans it as one problem), else the exit code.
int cleanInWindows(const Invocation& inv, poise_context* ctx, poise_clip* clip, const std::string& input,
                   const SolveOptions& solve, const WindowSettings& windows, const OutputFiles& out,
                   const RagdollSettings& ragdoll);

}  // namespace poise_cli
