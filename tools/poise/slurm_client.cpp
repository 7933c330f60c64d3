#include "slurm_client.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <sstream>

namespace poise_cli {

std::string shellQuote(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

CommandOutput runCommand(const std::vector<std::string>& argv) {
  CommandOutput result;
  std::vector<std::string> args = argv;
  std::vector<char*> cargs;
  for (std::string& s : args) cargs.push_back(&s[0]);
  cargs.push_back(nullptr);
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0) return result;
  if (pipe(err_pipe) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    return result;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) close(fd);
    result.err = "fork failed";
    return result;
  }
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, STDIN_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(err_pipe[1], STDERR_FILENO);
    close(out_pipe[0]);
    close(err_pipe[0]);
    execvp(cargs[0], cargs.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  struct pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_fds = 2;
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[4096];
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (const pollfd& f : fds)
    if (f.fd >= 0) close(f.fd);
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  if (result.exit_code == 127 && result.err.empty()) result.err = "cannot run " + argv[0];
  return result;
}

namespace {

std::string trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::string submitJob(const std::string& script, const std::string& array, const std::string& dependency,
                      std::string& error) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  if (!array.empty()) argv.push_back("--array=" + array);
  if (!dependency.empty()) argv.push_back("--dependency=" + dependency);
  argv.push_back(script);
  const CommandOutput run = runCommand(argv);
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  const std::string id = trimmed(run.out.substr(0, run.out.find(';')));
  if (run.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    error = "sbatch failed (exit " + std::to_string(run.exit_code) + "): " + trimmed(run.err + " " + run.out);
    return "";
  }
  return id;
}

bool queuedTasks(const std::vector<std::string>& jobs, std::map<std::string, QueuedTask>& out, std::string& error) {
  out.clear();
  if (jobs.empty()) return true;
  std::string list;
  for (const std::string& job : jobs) list += (list.empty() ? "" : ",") + job;
  // -r: one line per array task, pending ones too. %F the array's job id, %K the task's index.
  const CommandOutput run = runCommand({"squeue", "-h", "-r", "-j", list, "-o", "%F %K %T %N"});
  if (run.exit_code != 0) {
    // A job id the controller has forgotten (all its tasks long finished) is not an error.
    if (run.err.find("Invalid job id") != std::string::npos) return true;
    error = "squeue failed (exit " + std::to_string(run.exit_code) + "): " + trimmed(run.err);
    return false;
  }
  std::istringstream lines(run.out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string job, task;
    QueuedTask q;
    if (!(words >> job >> task >> q.state)) continue;
    words >> q.node;
    out[job + "_" + task] = q;
  }
  return true;
}

std::string taskEndReason(const std::string& job, int task) {
  const CommandOutput run =
      runCommand({"scontrol", "-o", "show", "job", task < 0 ? job : job + "_" + std::to_string(task)});
  if (run.exit_code != 0) return "";
  std::string reason;
  std::istringstream words(run.out);
  std::string word;
  while (words >> word)
    if (word.rfind("JobState=", 0) == 0 || word.rfind("Reason=", 0) == 0 || word.rfind("ExitCode=", 0) == 0)
      reason += (reason.empty() ? "" : " ") + word;
  return reason;
}

std::string arraySpec(const std::vector<int>& ids) {
  std::string spec;
  for (size_t i = 0; i < ids.size();) {
    size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    spec += (spec.empty() ? "" : ",") + std::to_string(ids[i]) + (j > i ? "-" + std::to_string(ids[j]) : "");
    i = j + 1;
  }
  return spec;
}

}  // namespace poise_cli
