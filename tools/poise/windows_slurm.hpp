// `poise clean TAKE --scheduler slurm`: a take planned in windows (windows_command.cpp) solved
// on a Slurm cluster, one array task per window (`poise window-solve WORK_DIR K`), and joined
// by a job that waits for the whole array (`poise window-join WORK_DIR`, afterany).
#pragma once
#include <string>

#include "command_line.hpp"

namespace poise_cli {

extern const OptionGroup kCleanSchedulerOptions;  // --scheduler, --partition, --time-limit, --no-wait

struct CleanScheduler {
  bool slurm = false, no_wait = false;
  std::string partition, time_limit;
};

bool readCleanScheduler(const Invocation& inv, CleanScheduler& out);

// Submits the windows of the plan in work_dir not solved yet and the join; unless no_wait,
// waits for the join (which solves first a window whose task died; a join that died is
// submitted again once), prints its output and returns its exit code.
int cleanWindowsOnSlurm(const std::string& work_dir, int window_count, const CleanScheduler& s);

}  // namespace poise_cli
