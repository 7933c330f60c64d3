// The Slurm client commands poise drives (sbatch, squeue, scontrol), run as child processes:
// a job array submitted from a script, the states of its tasks, why a task ended. Poise talks
// to Slurm only through these, so any cluster whose client commands work here works.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace poise_cli {

// A word quoted for sh: 'it'\''s'.
std::string shellQuote(const std::string& word);

struct CommandOutput {
  int exit_code = -1;  // 127: could not be run
  std::string out, err;
};
// Runs argv[0] (looked up in PATH) with no input; its stdout and stderr captured.
CommandOutput runCommand(const std::vector<std::string>& argv);

// "0-3,5,7-8": a job array's task ids (ascending) as sbatch --array takes them.
std::string arraySpec(const std::vector<int>& ids);

// sbatch --parsable [--array=ARRAY] [--dependency=DEP] SCRIPT: the job id, or "" with the
// reason in `error`.
std::string submitJob(const std::string& script, const std::string& array, const std::string& dependency,
                      std::string& error);

// The tasks of these job arrays still in the queue: "JOB_TASK" -> {state, node}. False (with
// `error`) when squeue did not answer; a job the controller no longer knows has no tasks.
struct QueuedTask {
  std::string state, node;  // "PENDING", "RUNNING", ...; the node once running
};
bool queuedTasks(const std::vector<std::string>& jobs, std::map<std::string, QueuedTask>& out, std::string& error);

// Why a task that left the queue ended, from `scontrol show job` ("JobState=TIMEOUT
// Reason=None ExitCode=0:15"); "" when the controller has forgotten it. task < 0: a job that
// is not an array.
std::string taskEndReason(const std::string& job, int task);

}  // namespace poise_cli
