// `poise clean --window`: a long take in overlapping windows, each solved by a child
// `poise window-solve` (N at once), then joined; and the two stage commands a farm runs.
// Every stage rebuilds its clip and settings from the command line kept in the plan.
#include "windows_command.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "file_names.hpp"
#include "result_printing.hpp"
#include "windows_slurm.hpp"

namespace poise_cli {

const OptionGroup kWindowOptions = {
    "windows",
    {{"--window", nullptr, "SECONDS|off",
      "a range longer than this is cleaned in overlapping windows, then joined (default 2; off or 0: one problem)"},
     {"--overlap", nullptr, "SECONDS", "frames two neighbouring windows share (default 0.25)"},
     {"--jobs", "-j", "N", "windows solved at once, each in its own process (default 1)"},
     {"--work-dir", nullptr, "DIR",
      "the windows' plan and results (default: beside the output, <output without extension>.windows)"}}};

bool readWindowSettings(const Invocation& inv, WindowSettings& out) {
  if (const std::string* w = inv.last("--window")) {
    out.window_given = true;
    if (*w == "off") {
      out.window_s = 0.0;
    } else if (!parseNumber(*w, out.window_s) || out.window_s < 0.0) {
      return badValue(inv, "--window takes seconds >= 0 or off, not '" + *w + "'");
    }
  }
  if (!readNumber(inv, "--overlap", out.overlap_s)) return false;
  if (!(out.overlap_s > 0.0)) return badValue(inv, "--overlap must be positive");
  return readInteger(inv, "--jobs", 1, 64, out.jobs) && readString(inv, "--work-dir", out.work_dir);
}

namespace {

std::string absolutePath(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  char buf[PATH_MAX];
  if (!getcwd(buf, sizeof buf)) return path;
  return std::string(buf) + "/" + path;
}

std::string selfPath() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  buf[n] = '\0';
  return buf;
}

// The command line kept in the plan: the working folder, then clean's arguments, one a line.
std::string optionsText(const Invocation& inv, const std::string& input) {
  char cwd[PATH_MAX];
  std::string text = getcwd(cwd, sizeof cwd) ? cwd : ".";
  text += "\n" + absolutePath(input);
  if (inv.import_in_process) text += std::string("\n") + kImportInProcess;
  for (const GivenOption& o : inv.options) {
    text += std::string("\n") + o.spec->name;
    if (o.spec->value_name) text += "\n" + o.value;
  }
  return text;
}

// A stage's clean invocation, rebuilt from the plan's command line (in its working folder).
bool stageInvocation(const Command& stage, const std::string& work_dir, Invocation& inv) {
  size_t need = 0;
  if (poise_windows_get_options(work_dir.c_str(), nullptr, 0, &need) != POISE_OK) {
    std::fprintf(stderr, "poise %s: %s\n", stage.name, poise_last_error(nullptr));
    return false;
  }
  std::string text(need, '\0');
  poise_windows_get_options(work_dir.c_str(), &text[0], need, &need);
  text.resize(need ? need - 1 : 0);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.size() < 2) {
    std::fprintf(stderr, "poise %s: the plan in %s holds no poise command line (planned through the C API?)\n",
                 stage.name, work_dir.c_str());
    return false;
  }
  if (chdir(lines[0].c_str()) != 0) {
    std::fprintf(stderr, "poise %s: cannot enter the plan's working folder %s: %s\n", stage.name, lines[0].c_str(),
                 std::strerror(errno));
    return false;
  }
  std::vector<std::string> args(lines.begin() + 1, lines.end());
  for (std::string& a : args)
    if (a == kImportInProcess) inv.import_in_process = true;
  return parseInvocation(kCleanCommand, args, inv);
}

// POISE_WINDOW_MAX_ITERATIONS="K=N": window K's solve gets --max-iterations N (a test's way
// to make one window fail).
void applyWindowOverride(int index, poise_cleanup_def& def) {
  const char* env = std::getenv("POISE_WINDOW_MAX_ITERATIONS");
  int k = -1, n = 0;
  if (env && std::sscanf(env, "%d=%d", &k, &n) == 2 && k == index && n >= 1) def.settings.max_iterations = n;
}

void printWindow(const poise_window_info& w, int count) {
  std::printf("window %d of 0..%d (frames %d+%d): %s, %d iterations, %.1f s, %.0f MB on %s%s%s\n", w.index, count - 1,
              w.first_frame, w.frames, w.status, w.iterations, w.seconds, w.peak_rss_mb, w.host,
              w.reused ? " (reused)" : "", w.attempts > 1 ? " (retried)" : "");
  if (!w.ok && w.message[0]) std::printf("  %s\n", w.message);
  std::fflush(stdout);
}

volatile sig_atomic_t g_stop = 0;
void onStop(int) { g_stop = 1; }

// Runs `self window-solve WORK K` for every window not solved yet, `jobs` at once, each
// logging to WORK/window_K.log. Returns how many failed (-1 when interrupted: the running
// windows are stopped too; the solved ones stay solved).
int solveWindows(const std::string& work_dir, int count, int jobs) {
  const std::string self = selfPath();
  struct sigaction sa {};
  sa.sa_handler = onStop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  if (jobs > 1) setenv("OPENBLAS_NUM_THREADS", "1", 0);
  std::vector<pid_t> running(count, -1);
  int next = 0, active = 0, failed = 0;
  while (next < count || active > 0) {
    if (g_stop) {
      for (pid_t pid : running)
        if (pid > 0) kill(pid, SIGTERM);
      while (active > 0 && waitpid(-1, nullptr, 0) > 0) --active;
      std::printf("interrupted: the windows solved so far are kept in %s\n", work_dir.c_str());
      return -1;
    }
    while (!g_stop && next < count && active < jobs) {
      const int k = next++;
      poise_window_info w{};
      w.struct_size = sizeof w;
      if (poise_windows_get_window(work_dir.c_str(), k, &w) == POISE_OK && w.ok) {
        w.reused = 1;
        printWindow(w, count);
        continue;
      }
      std::vector<std::string> args = {self, "window-solve", work_dir, std::to_string(k)};
      std::vector<char*> argv;
      for (std::string& s : args) argv.push_back(&s[0]);
      argv.push_back(nullptr);
      const std::string log = work_dir + "/window_" + std::to_string(k) + ".log";
      const pid_t pid = fork();
      if (pid == 0) {
        // Only async-signal-safe calls between fork and exec: the parent has BLAS threads.
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
          dup2(fd, STDOUT_FILENO);
          dup2(fd, STDERR_FILENO);
        }
        execv(argv[0], argv.data());
        _exit(127);
      }
      if (pid < 0) {
        std::fprintf(stderr, "poise: window %d: fork failed: %s\n", k, std::strerror(errno));
        ++failed;
        continue;
      }
      running[k] = pid;
      ++active;
    }
    if (active == 0) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < count; ++k) {
      if (running[k] != pid) continue;
      running[k] = -1;
      --active;
      poise_window_info w{};
      w.struct_size = sizeof w;
      const bool known = poise_windows_get_window(work_dir.c_str(), k, &w) == POISE_OK;
      if (known && w.done) {
        printWindow(w, count);
      } else {
        std::printf("window %d of 0..%d: its process ended without a result (%s); see %s/window_%d.log\n", k, count - 1,
                    WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : ("exit " + std::to_string(WEXITSTATUS(status))).c_str(),
                    work_dir.c_str(), k);
      }
      if (!known || !w.ok) ++failed;
    }
  }
  return failed;
}

int joinAndWrite(poise_context* ctx, poise_clip* clip, const std::string& work_dir, const SolveOptions& solve,
                 const OutputFiles& out, const RagdollSettings& ragdoll) {
  poise_cleanup_def def;
  fillCleanupDef(solve, def);
  ResultHandle result;
  const poise_status s = poise_clip_join_windows(clip, &def, work_dir.c_str(), receive(result));
  return finishSolve(ctx, clip, s, result.get(), out, ragdoll, solve.quiet);
}

// The options a stage needs, read from its rebuilt invocation.
struct StageJob {
  InputSettings in;
  SolveOptions solve;
  RagdollSettings ragdoll;
  OutputFiles out;
  ContextHandle ctx;
  ClipHandle clip;
};

bool openStage(const Command& stage, const std::string& work_dir, Invocation& inv, StageJob& job) {
  if (!stageInvocation(stage, work_dir, inv)) return false;
  if (!readInputSettings(inv, job.in) || !readSolveOptions(inv, job.solve) || !readRagdollSettings(inv, job.ragdoll) ||
      !readOutputFiles(inv, job.out))
    return false;
  if (job.out.report.empty()) job.out.report = stem(inv.positionals.empty() ? "" : inv.positionals[0]) + ".report.json";
  job.ctx = openContext(inv);
  if (!job.ctx) return false;
  job.clip = loadClip(job.ctx.get(), inv.positionals.empty() ? POISE_DEFAULT_CLIP : inv.positionals[0], job.in);
  return static_cast<bool>(job.clip);
}

int runWindowSolve(const Invocation& inv) {
  if (inv.positionals.size() != 2) return usageError(inv, "give WORK_DIR and the window's index K");
  int k = 0;
  if (!parseInteger(inv.positionals[1], k) || k < 0) return usageError(inv, "K must be a window index, from 0");
  const std::string work_dir = absolutePath(inv.positionals[0]);
  Invocation clean;
  StageJob job;
  if (!openStage(kWindowSolveCommand, work_dir, clean, job)) return 1;
  poise_cleanup_def def;
  fillCleanupDef(job.solve, def);
  applyWindowOverride(k, def);
  poise_window_info w{};
  w.struct_size = sizeof w;
  const poise_status s = poise_clip_solve_window(job.clip.get(), &def, work_dir.c_str(), k, &w);
  if (s != POISE_OK && s != POISE_ERROR_SOLVER_FAILED) return failWith(job.ctx.get(), s);
  poise_windows_plan_info plan{};
  plan.struct_size = sizeof plan;
  poise_windows_get_plan(work_dir.c_str(), &plan);
  printWindow(w, plan.window_count);
  if (s != POISE_OK)
    std::fprintf(stderr, "poise window-solve: window %d failed (%s): %s%s%s\n", k, w.status, w.message,
                 w.first_failure[0] ? "; first attempt: " : "", w.first_failure);
  return s == POISE_OK ? 0 : 1;
}

int runWindowJoin(const Invocation& inv) {
  if (inv.positionals.size() != 1) return usageError(inv, "give WORK_DIR");
  const std::string work_dir = absolutePath(inv.positionals[0]);
  Invocation clean;
  StageJob job;
  if (!openStage(kWindowJoinCommand, work_dir, clean, job)) return 1;
  if (!outputsAllowed(job.ctx.get(), {job.clip.get()}, {job.out.report, job.out.gltf, job.out.html})) return 1;
  return joinAndWrite(job.ctx.get(), job.clip.get(), work_dir, job.solve, job.out, job.ragdoll);
}

}  // namespace

int cleanInWindows(const Invocation& inv, poise_context* ctx, poise_clip* clip, const std::string& input,
                   const SolveOptions& solve, const WindowSettings& windows, const OutputFiles& out,
                   const RagdollSettings& ragdoll) {
  if (windows.window_s <= 0.0) return -1;
  // A cycle is one problem: by default it stays one, whatever its length.
  if (solve.cyclic && !windows.window_given) return -1;
  std::string work_dir = windows.work_dir;
  if (work_dir.empty()) {
    std::string named = out.gltf.empty() ? out.report : out.gltf;
    const std::string report_suffix = ".report.json";
    if (out.gltf.empty() && named.size() > report_suffix.size() &&
        named.compare(named.size() - report_suffix.size(), report_suffix.size(), report_suffix) == 0)
      named.resize(named.size() - report_suffix.size() + 1);  // "take.report.json" -> "take."
    const size_t slash = named.find_last_of('/');
    work_dir = (slash == std::string::npos ? std::string() : named.substr(0, slash + 1)) + stem(named) + ".windows";
  }
  work_dir = absolutePath(work_dir);
  poise_cleanup_def def;
  fillCleanupDef(solve, def);
  poise_windows_def wdef;
  poise_windows_def_default(&wdef);
  wdef.window_seconds = windows.window_s;
  wdef.overlap_seconds = windows.overlap_s;
  const std::string options = optionsText(inv, input);
  wdef.options = options.c_str();
  poise_windows_plan_info plan{};
  plan.struct_size = sizeof plan;
  const poise_status s = poise_clip_plan_windows(clip, &def, &wdef, work_dir.c_str(), &plan);
  if (s == POISE_ERROR_INVALID_ARGUMENT && !windows.window_given) {
    // The default window does not refuse a take it cannot cut (in-place input): one problem.
    std::printf("poise: cleaned as one problem: %s\n", poise_last_error(ctx));
    return -1;
  }
  if (s != POISE_OK) return failWith(ctx, s);
  if (plan.window_count <= 1) return -1;
  std::printf("%d frames in %d windows of up to %.2f s, overlapping by %d frames; work folder %s\n", plan.frames,
              plan.window_count, plan.window_seconds, plan.overlap_frames, work_dir.c_str());
  std::fflush(stdout);
  CleanScheduler scheduler;
  if (readCleanScheduler(inv, scheduler) && scheduler.slurm) return cleanWindowsOnSlurm(work_dir, plan.window_count, scheduler);
  const int failed = solveWindows(work_dir, plan.window_count, windows.jobs);
  if (failed < 0) return 130;
  if (failed) std::printf("%d of %d windows failed; joining the rest with their best points\n", failed, plan.window_count);
  return joinAndWrite(ctx, clip, work_dir, solve, out, ragdoll);
}

const Command kWindowSolveCommand = {
    "window-solve",
    "solve one window of a take planned by `poise clean --window` (a farm's task)",
    "window-solve WORK_DIR K",
    "Solve window K (from 0) of the plan in WORK_DIR (written by `poise clean ... --window`), with\n"
    "the clip and the options the plan's command line gives, and write its result and record\n"
    "there, atomically. Nothing is solved when window K is solved already. A first attempt that\n"
    "fails is retried once, started from the neighbouring windows' solutions. Exit 0 when the\n"
    "window is solved or acceptable, 1 otherwise (the message says why), 2 on bad usage.\n",
    {},
    runWindowSolve};

const Command kWindowJoinCommand = {
    "window-join",
    "join the windows of a take planned by `poise clean --window` and write its outputs",
    "window-join WORK_DIR",
    "Join every window of the plan in WORK_DIR (solving here any not solved yet): the overlaps\n"
    "blended, each seam re-solved between its held neighbours, the whole take validated; then\n"
    "write the outputs the plan's command line names (report with windows[] and seams[], -o,\n"
    "--html). Exit codes as for poise clean.\n",
    {},
    runWindowJoin};

}  // namespace poise_cli
