// `poise batch`'s rows: one clip's run, from its child `poise clean` to its line of the
// summary, shared by the local batch (batch_command.cpp) and the Slurm one (batch_slurm.cpp).
#pragma once
#include <sys/types.h>

#include <csignal>

#include <chrono>
#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "poise.h"

namespace poise_cli {

using Clock = std::chrono::steady_clock;

enum class ProgressMode { Auto, Bar, Json, None };

struct BatchArgs {
  std::string in_dir, out_dir;
  int jobs = 1;
  bool jobs_given = false;  // -j N: with Slurm, at most N tasks of the array at once
  bool force = false;
  bool html = true;  // an HTML report per clip (when the library can write them)
  std::string format = "glb";  // the cleaned motion's: <file>.clean.<format>
  ProgressMode progress = ProgressMode::Auto;
  std::vector<std::string> clean_options;
  bool all_animations = false;  // --anim all: a row (a child `poise clean`) per animation
  // --scheduler slurm
  bool slurm = false, no_wait = false;
  std::string partition, time_limit;
};

// One clip's line of the summary.
struct Row {
  std::string clip, input, report, log, html, motion;
  std::string anim;  // --anim all: the index of the row's animation in its file
  std::string status = "pending";  // report status, or "failed" / "crashed" / "killed" / "interrupted"
  std::string error;
  bool ok = false, skipped = false, have_report = false;
  int exit_code = -1, signal = 0;
  double wall_seconds = NAN;
  double solve_seconds = NAN, iterations = NAN;
  double input_hog_max = NAN, input_hog_mean = NAN;
  double force_max_bw = NAN, torque_max_bwm = NAN, output_hog_max = NAN;
  double link_position_rms_mm = NAN, com_rms_mm = NAN, orientation_rms_deg = NAN;
  // With Slurm: the node, how many tasks ran the clip, the last one ("JOB_TASK").
  std::string host, slurm_task;
  int attempts = 0;
  // while running
  pid_t pid = -1;
  Clock::time_point started;
  struct timespec started_wall {};
};

extern volatile sig_atomic_t g_interrupted;

bool exists(const std::string& path);
bool makeDirs(const std::string& path);
std::string selfPath();
bool writeAtomically(const std::string& path, const std::string& text);
// Fills the row's numbers from its report; false when there is no readable report.
bool readReport(poise_context* ctx, Row& r);
// Whether every output of the row is there (its numbers then read from its report).
bool complete(poise_context* ctx, Row& r, const BatchArgs& a);
// Starts the row's child `poise clean`; collect() fills the row when it has ended.
bool launch(const std::string& self, const BatchArgs& a, Row& r);
void collect(poise_context* ctx, Row& r, int wstatus);
// summary.json, index.html and the table on stdout; the exit code of the batch.
// `summary_extra` is inserted among the summary's top-level fields (",\n  \"k\": v" lines).
int writeSummary(const BatchArgs& a, std::vector<Row>& rows, const std::string& summary_extra);
// --scheduler slurm: submits the rows not done to one job array and waits (batch_slurm.cpp).
int runSlurmBatch(poise_context* ctx, const BatchArgs& a, std::vector<Row>& rows);
// The hidden mode a Slurm task runs: one row, as the local batch runs it; its outcome is
// written to `status_path` for the waiting `poise batch`.
int runSlurmTask(poise_context* ctx, const BatchArgs& a, Row& r, const std::string& status_path);
// poise batch --collect OUT_DIR.
int collectSlurmBatch(poise_context* ctx, const std::string& out_dir, ProgressMode progress);

}  // namespace poise_cli
