#include "windows_slurm.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "poise.h"
#include "slurm_client.hpp"

namespace poise_cli {

const OptionGroup kCleanSchedulerOptions = {
    "scheduler",
    {{"--scheduler", nullptr, "local|slurm",
      "windows: solved here (default) or as one Slurm job array, joined by a job that waits for it"},
     {"--partition", nullptr, "P", "slurm: the partition the tasks run in (default: the cluster's default)"},
     {"--time-limit", nullptr, "T", "slurm: each task's time limit, as sbatch --time takes it (30, 2:00:00)"},
     {"--no-wait", nullptr, nullptr, "slurm: return once submitted (prints the join's job id); the join writes the outputs"}}};

bool readCleanScheduler(const Invocation& inv, CleanScheduler& out) {
  if (const std::string* scheduler = inv.last("--scheduler")) {
    if (*scheduler != "local" && *scheduler != "slurm")
      return badValue(inv, "--scheduler takes local or slurm, not '" + *scheduler + "'");
    out.slurm = *scheduler == "slurm";
  }
  out.no_wait = inv.has("--no-wait");
  if (!readString(inv, "--partition", out.partition) || !readString(inv, "--time-limit", out.time_limit)) return false;
  if (!out.slurm && (out.no_wait || inv.has("--partition") || inv.has("--time-limit")))
    return badValue(inv, "--no-wait, --partition and --time-limit go with --scheduler slurm");
  return true;
}

namespace {

constexpr int kMaxSubmissions = 2;  // a join (with its missing windows) that died is resubmitted once

std::string ownPath() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  buf[n] = '\0';
  return buf;
}

int pollSeconds() {
  const char* env = std::getenv("POISE_SLURM_POLL_SECONDS");
  const int s = env ? std::atoi(env) : 0;
  return s > 0 ? s : 2;
}

bool writeText(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string header(const std::string& name, const std::string& output, const CleanScheduler& s) {
  std::string h = "#!/bin/sh\n#SBATCH --job-name=" + name + "\n#SBATCH --output=" + output +
                  "\n#SBATCH --cpus-per-task=1\n";
  if (!s.partition.empty()) h += "#SBATCH --partition=" + s.partition + "\n";
  if (!s.time_limit.empty()) h += "#SBATCH --time=" + s.time_limit + "\n";
  return h + "export OPENBLAS_NUM_THREADS=\"${OPENBLAS_NUM_THREADS:-1}\"\n";
}

poise_window_info windowInfo(const std::string& work_dir, int k) {
  poise_window_info w{};
  w.struct_size = sizeof w;
  if (poise_windows_get_window(work_dir.c_str(), k, &w) != POISE_OK) w.done = 0;
  return w;
}

}  // namespace

int cleanWindowsOnSlurm(const std::string& work_dir, int window_count, const CleanScheduler& s) {
  const std::string self = ownPath();
  const std::string dir = work_dir + "/slurm";
  if (mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST) {
    std::fprintf(stderr, "poise: cannot create %s\n", dir.c_str());
    return 1;
  }
  // What ran, readable: the windows' array and the join.
  const std::string solve_script = dir + "/windows.sbatch", join_script = dir + "/join.sbatch";
  const std::string solve_text = header("poise-window", dir + "/window_%A_%a.out", s) +
                                 "# Written by `poise clean --scheduler slurm`: array task K solves window K.\n"
                                 "exec " + shellQuote(self) + " window-solve " + shellQuote(work_dir) +
                                 " \"$SLURM_ARRAY_TASK_ID\"\n";
  const std::string join_text = header("poise-join", dir + "/join_%j.out", s) +
                                "# Written by `poise clean --scheduler slurm`: joins the windows and writes the outputs;\n"
                                "# its exit code goes to join_<job>.rc for the waiting `poise clean`.\n" +
                                shellQuote(self) + " window-join " + shellQuote(work_dir) + "\nrc=$?\necho $rc > " +
                                shellQuote(dir + "/join_") + "\"$SLURM_JOB_ID.rc\"\nexit $rc\n";
  if (!writeText(solve_script, solve_text) || !writeText(join_script, join_text)) {
    std::fprintf(stderr, "poise: cannot write the sbatch scripts in %s\n", dir.c_str());
    return 1;
  }
  std::map<int, int> submissions;  // window -> how many tasks ran it
  for (int round = 0;; ++round) {
    std::vector<int> todo;
    for (int k = 0; k < window_count; ++k)
      if (!windowInfo(work_dir, k).done) todo.push_back(k);
    std::string error, array;
    if (!todo.empty()) {
      array = submitJob(solve_script, arraySpec(todo), "", error);
      if (array.empty()) {
        std::fprintf(stderr, "poise: %s\n", error.c_str());
        return 1;
      }
      for (int k : todo) ++submissions[k];
    }
    const std::string join = submitJob(join_script, "", array.empty() ? "" : "afterany:" + array, error);
    if (join.empty()) {
      std::fprintf(stderr, "poise: %s\n", error.c_str());
      return 1;
    }
    std::printf("submitted Slurm job %s (%zu windows of %d) and its join, job %s%s; scripts in %s\n",
                array.empty() ? "-" : array.c_str(), todo.size(), window_count, join.c_str(),
                array.empty() ? "" : " (after the array)", dir.c_str());
    std::fflush(stdout);
    if (s.no_wait) {
      std::printf("%s\n", join.c_str());
      return 0;
    }
    // Wait for the join, printing each window as it ends.
    std::vector<bool> reported(static_cast<size_t>(window_count), false);
    for (int k = 0; k < window_count; ++k)
      if (std::find(todo.begin(), todo.end(), k) == todo.end()) reported[static_cast<size_t>(k)] = true;
    std::vector<std::string> jobs = {join};
    if (!array.empty()) jobs.push_back(array);
    std::string last_error;
    for (;;) {
      std::map<std::string, QueuedTask> queue;
      if (!queuedTasks(jobs, queue, error)) {
        if (error != last_error) std::fprintf(stderr, "poise: %s; trying again\n", error.c_str());
        last_error = error;
        sleep(static_cast<unsigned>(pollSeconds()));
        continue;
      }
      for (int k = 0; k < window_count; ++k) {
        if (reported[static_cast<size_t>(k)]) continue;
        const poise_window_info w = windowInfo(work_dir, k);
        const bool queued = queue.count(array + "_" + std::to_string(k)) > 0;
        if (!w.done && queued) continue;
        reported[static_cast<size_t>(k)] = true;
        if (w.done)
          std::printf("window %d of 0..%d (frames %d+%d): %s, %d iterations, %.1f s on %s (Slurm task %s_%d)\n", k,
                      window_count - 1, w.first_frame, w.frames, w.status, w.iterations, w.seconds, w.host, array.c_str(),
                      k);
        else
          std::printf("window %d of 0..%d: Slurm task %s_%d ended without its result (%s); see %s/window_%s_%d.out\n",
                      k, window_count - 1, array.c_str(), k, taskEndReason(array, k).c_str(), dir.c_str(),
                      array.c_str(), k);
        std::fflush(stdout);
      }
      bool join_queued = false;
      for (const auto& q : queue) join_queued = join_queued || q.first.rfind(join + "_", 0) == 0;
      if (!join_queued) break;
      sleep(static_cast<unsigned>(pollSeconds()));
    }
    // The join solves first any window whose task died; a join that died itself (no exit
    // code) is submitted again once, with the windows it left unsolved.
    const std::string rc_text = readText(dir + "/join_" + join + ".rc");
    bool again = false;
    for (int k = 0; k < window_count; ++k)
      again = again || (!windowInfo(work_dir, k).done && submissions[k] < kMaxSubmissions);
    if (rc_text.empty() && round + 1 < kMaxSubmissions) again = true;
    if (again) {
      std::printf("the join, Slurm job %s, ended without its exit code (%s): submitting again\n", join.c_str(),
                  taskEndReason(join, -1).c_str());
      continue;
    }
    std::fputs(readText(dir + "/join_" + join + ".out").c_str(), stdout);
    if (rc_text.empty()) {
      std::fprintf(stderr, "poise: the join, Slurm job %s, ended without its exit code (%s); see %s/join_%s.out\n",
                   join.c_str(), taskEndReason(join, -1).c_str(), dir.c_str(), join.c_str());
      return 1;
    }
    return std::atoi(rc_text.c_str());
  }
}

}  // namespace poise_cli
