// `poise batch`: cleans every motion file of a folder, one child `poise clean` process per
// clip, so that a crash in one clip never takes the others down.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <sstream>

#include "batch_index.hpp"
#include "batch_progress.hpp"
#include "batch_rows.hpp"
#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "json_text.hpp"
#include "outputs.hpp"
#include "poise.h"
#include "solve_options.hpp"

namespace poise_cli {

volatile sig_atomic_t g_interrupted = 0;

namespace {

void onSignal(int) { g_interrupted = 1; }

const OptionGroup kBatchOptions = {
    "batch",
    {{"--output", "-o", "OUT_DIR",
      "where the cleaned motions, reports, pages, logs, summary.json and index.html go (required)"},
     {"--format", nullptr, "glb|fbx|bvh", "the cleaned motion's format: <file>.clean.glb, .fbx or .bvh (default glb)"},
     {"--jobs", "-j", "N", "clips cleaned at once (default 1)"},
     {"--force", nullptr, nullptr, "clean again the clips whose reports are already in OUT_DIR"},
     {"--no-html", nullptr, nullptr, "no HTML report per clip"},
     {"--progress", nullptr, "bar|json|none", "progress on stderr (default: a bar on a terminal, else a line per clip)"},
     {"--scheduler", nullptr, "local|slurm",
      "local: child processes on this machine (default); slurm: one Slurm job array, a task per clip"},
     {"--partition", nullptr, "P", "slurm: the partition the tasks run in (default: the cluster's default)"},
     {"--time-limit", nullptr, "T", "slurm: each task's time limit, as sbatch --time takes it (30, 2:00:00)"},
     {"--no-wait", nullptr, nullptr, "slurm: return once submitted (prints the job id); --collect writes the summary"},
     {"--collect", nullptr, nullptr,
      "poise batch --collect OUT_DIR: wait for a submitted Slurm batch, resubmit what died, write its summary"}}};

// What a Slurm task of `poise batch --scheduler slurm` is given (its sbatch script): not shown
// in the help (a group without a title).
const OptionGroup kSlurmTaskOptions = {nullptr,
                                       {{"--task-clip", nullptr, "CLIP", "the row's clip"},
                                        {"--task-input", nullptr, "FILE", "its motion file in IN_DIR"},
                                        {"--task-anim", nullptr, "K", "--anim all: its animation"},
                                        {"--task-status", nullptr, "FILE", "where the task's outcome goes"}}};

// The clean option groups batch passes on to every clip (not the outputs: batch names them).
const std::vector<const OptionGroup*> kCleanGroups = {&kInputOptions,   &kRangeOption,    &kCleanupOptions,
                                                      &kSolveOptions,   &kValidateOption, &kRagdollOptions,
                                                      &kExportOptions, &kRangeOnlyOption};

std::vector<const OptionGroup*> batchOptionGroups() {
  std::vector<const OptionGroup*> groups = {&kBatchOptions};
  groups.insert(groups.end(), kCleanGroups.begin(), kCleanGroups.end());
  groups.push_back(&kSlurmTaskOptions);
  return groups;
}

bool isCleanOption(const OptionSpec* spec) {
  for (const OptionGroup* group : kCleanGroups)
    for (const OptionSpec& option : group->options)
      if (&option == spec) return true;
  return false;
}

bool readBatchArgs(const Invocation& inv, BatchArgs& a) {
  if (inv.positionals.size() != 1) return badValue(inv, "one input folder, IN_DIR");
  a.in_dir = inv.positionals[0];
  if (!readString(inv, "--output", a.out_dir) || !readInteger(inv, "--jobs", 1, 64, a.jobs)) return false;
  if (a.out_dir.empty()) return badValue(inv, "-o OUT_DIR is required");
  a.jobs_given = inv.has("--jobs");
  a.force = inv.has("--force");
  if (const std::string* scheduler = inv.last("--scheduler")) {
    if (*scheduler != "local" && *scheduler != "slurm")
      return badValue(inv, "--scheduler takes local or slurm, not '" + *scheduler + "'");
    a.slurm = *scheduler == "slurm";
  }
  a.no_wait = inv.has("--no-wait");
  if (!readString(inv, "--partition", a.partition) || !readString(inv, "--time-limit", a.time_limit)) return false;
  if (!a.slurm && (a.no_wait || inv.has("--partition") || inv.has("--time-limit")))
    return badValue(inv, "--no-wait, --partition and --time-limit go with --scheduler slurm");
  a.html = !inv.has("--no-html");
  if (const std::string* format = inv.last("--format")) {
    // The child `poise clean -o <file>.clean.<format>` picks the writer by that extension.
    if (*format != "glb" && *format != "fbx" && *format != "bvh") return badValue(inv, "--format takes glb, fbx or bvh, not '" + *format + "'");
    a.format = *format;
  }
  if (const std::string* progress = inv.last("--progress")) {
    if (*progress == "json") a.progress = ProgressMode::Json;
    else if (*progress == "bar") a.progress = ProgressMode::Bar;
    else if (*progress == "none") a.progress = ProgressMode::None;
    else return badValue(inv, "--progress takes bar, json or none, not '" + *progress + "'");
  }
  // The clean options' values are checked here, once, rather than failing in every clip.
  InputSettings input;
  SolveOptions solve;
  RagdollSettings ragdoll;
  OutputFiles export_settings;  // --root-motion's value, checked once
  if (!readInputSettings(inv, input) || !readSolveOptions(inv, solve) || !readRagdollSettings(inv, ragdoll) ||
      !readOutputFiles(inv, export_settings))
    return false;
  a.all_animations = input.all_animations();
  for (const GivenOption& given : inv.options) {
    if (!isCleanOption(given.spec)) continue;
    if (a.all_animations && std::string(given.spec->name) == "--anim") continue;  // each row names its own
    a.clean_options.push_back(given.spec->name);
    if (given.spec->value_name) a.clean_options.push_back(given.value);
  }
  if (inv.import_in_process) a.clean_options.push_back(kImportInProcess);
  return true;
}

// The names of a file's animations (a repeated or empty one gets its index), read in the
// import worker; empty when the file cannot be read.
std::vector<std::string> animationNames(poise_context* ctx, const std::string& path) {
  SceneHandle scene;
  if (poise_scene_load(ctx, path.c_str(), receive(scene)) != POISE_OK) return {};
  poise_scene_info info;
  info.struct_size = sizeof info;
  if (poise_scene_get_info(scene.get(), &info) != POISE_OK) return {};
  std::vector<std::string> names;
  for (int32_t i = 0; i < info.animation_count; ++i) {
    poise_animation_info ai;
    ai.struct_size = sizeof ai;
    std::string name = poise_scene_get_animation(scene.get(), i, &ai) == POISE_OK ? ai.name : "";
    if (name.empty() || std::find(names.begin(), names.end(), name) != names.end()) name += "_" + std::to_string(i);
    names.push_back(name);
  }
  return names;
}

bool isMotionFile(const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0) return false;
  std::string ext = name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == "bvh" || ext == "fbx" || ext == "gltf" || ext == "glb";
}

bool listClips(const std::string& dir, std::vector<std::string>& names) {
  DIR* d = opendir(dir.c_str());
  if (!d) return false;
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    struct stat st {};
    if (isMotionFile(name) && stat((dir + "/" + name).c_str(), &st) == 0 && S_ISREG(st.st_mode))
      names.push_back(name);
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  return true;
}

}  // namespace

bool makeDirs(const std::string& path) {
  std::string partial;
  std::stringstream ss(path);
  std::string piece;
  if (!path.empty() && path[0] == '/') partial = "/";
  while (std::getline(ss, piece, '/')) {
    if (piece.empty()) continue;
    partial += piece + "/";
    if (mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) return false;
  }
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

namespace {

// Whether `path` was modified at or after `since` (the child's start): a report left by an
// earlier run must not be taken for this run's.
bool modifiedSince(const std::string& path, const struct timespec& since) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return false;
  return st.st_mtim.tv_sec > since.tv_sec ||
         (st.st_mtim.tv_sec == since.tv_sec && st.st_mtim.tv_nsec >= since.tv_nsec);
}

}  // namespace

// Fills the row's numbers from its report, read back through the C API; false when there is
// no readable report.
bool readReport(poise_context* ctx, Row& r) {
  ResultHandle result;
  if (poise_result_load_report(ctx, r.report.c_str(), receive(result)) != POISE_OK) return false;
  poise_result_info info;
  info.struct_size = sizeof info;
  if (poise_result_get_info(result.get(), &info) != POISE_OK) return false;
  r.have_report = true;
  r.status = info.status;
  r.ok = info.solved == 1;
  r.solve_seconds = info.total_seconds;
  r.iterations = info.total_iterations;
  r.input_hog_max = info.input_hand_of_god_max_bw;
  r.input_hog_mean = info.input_hand_of_god_mean_bw;
  r.force_max_bw = info.force_max_bw;
  r.torque_max_bwm = info.torque_max_bwm;
  r.output_hog_max = info.output_hand_of_god_max_bw;
  r.link_position_rms_mm = info.link_position_rms_mm;
  r.com_rms_mm = info.com_rms_mm;
  r.orientation_rms_deg = info.orientation_rms_deg;
  if (!r.ok) r.error = info.message;
  return true;
}

// A clip is done when every output it gets is there: an interrupted clip (its report written,
// its page not) is run again. The child writes its report last, so the report marks the rest.
bool complete(poise_context* ctx, Row& r, const BatchArgs& a) {
  if (a.html && !exists(r.html)) return false;
  if (!exists(r.motion)) return false;
  return exists(r.report) && readReport(ctx, r);
}

namespace {

// The child's error: `poise clean` prints it as a "poise: ..." line (stderr, unbuffered, so
// it may come before the buffered stdout in the log). Else the last non-empty line.
std::string errorLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last, last_poise;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \r\t") == std::string::npos) continue;
    last = line;
    if (line.rfind("poise:", 0) == 0) last_poise = line;
  }
  return last_poise.empty() ? last : last_poise;
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string rowJson(const Row& r) {
  std::ostringstream o;
  o << "{\"clip\": " << jsonString(r.clip) << ", \"status\": " << jsonString(r.status)
    << ", \"ok\": " << (r.ok ? "true" : "false") << ", \"skipped\": " << (r.skipped ? "true" : "false")
    << ", \"exit_code\": " << (r.exit_code >= 0 ? std::to_string(r.exit_code) : "null")
    << ", \"signal\": " << (r.signal ? std::to_string(r.signal) : "null")
    << ", \"wall_seconds\": " << jsonNumber(r.wall_seconds) << ", \"solve_seconds\": " << jsonNumber(r.solve_seconds)
    << ", \"iterations\": " << jsonNumber(r.iterations)
    << ", \"input_hand_of_god_max_bw\": " << jsonNumber(r.input_hog_max)
    << ", \"input_hand_of_god_mean_bw\": " << jsonNumber(r.input_hog_mean)
    << ", \"output_force_residual_max_bw\": " << jsonNumber(r.force_max_bw)
    << ", \"output_torque_residual_max_bwm\": " << jsonNumber(r.torque_max_bwm)
    << ", \"output_hand_of_god_max_bw\": " << jsonNumber(r.output_hog_max)
    << ", \"deviation_link_position_rms_mm\": " << jsonNumber(r.link_position_rms_mm)
    << ", \"deviation_com_rms_mm\": " << jsonNumber(r.com_rms_mm)
    << ", \"deviation_orientation_rms_deg\": " << jsonNumber(r.orientation_rms_deg)
    << ", \"motion\": " << (exists(r.motion) ? jsonString(r.motion) : "null")
    << ", \"report\": " << (r.have_report ? jsonString(r.report) : "null")
    << ", \"html\": " << (exists(r.html) ? jsonString(r.html) : "null") << ", \"log\": "
    << (exists(r.log) ? jsonString(r.log) : "null") << ", \"error\": " << jsonString(r.error);
  if (r.attempts > 0)
    o << ", \"host\": " << (r.host.empty() ? "null" : jsonString(r.host)) << ", \"attempts\": " << r.attempts
      << ", \"slurm_task\": " << jsonString(r.slurm_task);
  return o.str() + "}";
  return o.str();
}

}  // namespace

// Temporary file + rename, so a reader never sees half a summary and a failure keeps the old.
bool writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

std::string selfPath() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  buf[n] = '\0';
  return buf;
}

namespace {

std::string fmt(const char* spec, double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

void printTable(const std::vector<Row>& rows) {
  size_t w = 4;
  for (const Row& r : rows) w = std::max(w, r.clip.size());
  std::printf("%-*s  %-14s %8s %6s %17s %10s %20s\n", static_cast<int>(w), "clip", "status", "seconds", "iter",
              "in hog max/mean", "resid bw", "dev mm / com / deg");
  for (const Row& r : rows) {
    const std::string secs = r.skipped ? "skipped" : fmt("%.1f", r.wall_seconds);
    const std::string hog = fmt("%.3f", r.input_hog_max) + "/" + fmt("%.3f", r.input_hog_mean);
    const std::string dev = fmt("%.1f", r.link_position_rms_mm) + " / " + fmt("%.1f", r.com_rms_mm) + " / " +
                            fmt("%.2f", r.orientation_rms_deg);
    std::printf("%-*s  %-14s %8s %6s %17s %10s %20s\n", static_cast<int>(w), r.clip.c_str(), r.status.c_str(),
                secs.c_str(), fmt("%.0f", r.iterations).c_str(), hog.c_str(), fmt("%.2g", r.force_max_bw).c_str(),
                dev.c_str());
    if (!r.ok && !r.error.empty()) std::printf("%-*s    %s\n", static_cast<int>(w), "", r.error.c_str());
  }
}

}  // namespace

// Starts `poise clean` on one clip; its stdout and stderr go to the clip's log (renamed into
// place when it ends).
bool launch(const std::string& self, const BatchArgs& a, Row& r) {
  std::vector<std::string> args = {self, "clean", r.input, "-o", r.motion, "--report", r.report, "--quiet"};
  if (!r.anim.empty()) args.insert(args.end(), {"--anim", r.anim});
  if (a.html) args.insert(args.end(), {"--html", r.html});
  args.insert(args.end(), a.clean_options.begin(), a.clean_options.end());
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(&s[0]);
  argv.push_back(nullptr);
  const std::string part = r.log + ".part";
  clock_gettime(CLOCK_REALTIME, &r.started_wall);
  r.started = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec: the parent has BLAS threads.
    const int log = open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = open("/dev/null", O_RDONLY);
    if (log >= 0) {
      dup2(log, STDOUT_FILENO);
      dup2(log, STDERR_FILENO);
    }
    if (null >= 0) dup2(null, STDIN_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  r.pid = pid;
  return true;
}

void collect(poise_context* ctx, Row& r, int wstatus) {
  r.pid = -1;
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - r.started).count();
  std::rename((r.log + ".part").c_str(), r.log.c_str());
  const bool fresh_report = modifiedSince(r.report, r.started_wall) && readReport(ctx, r);
  if (WIFSIGNALED(wstatus)) {
    r.signal = WTERMSIG(wstatus);
    r.ok = false;
    r.status = g_interrupted ? "interrupted" : "crashed";
    r.error = std::string("killed by signal ") + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
    return;
  }
  r.exit_code = WEXITSTATUS(wstatus);
  if (r.exit_code == 0 && fresh_report) return;  // status and numbers from the report
  r.ok = false;
  if (!fresh_report) {
    r.status = "failed";
    r.have_report = false;
    r.error = errorLine(r.log);
  }
  if (r.exit_code == 127 && r.error.empty()) r.error = "could not run " + selfPath();
}

namespace {

// The index's rows, linking each clip's page (or its JSON report) by file name: the index
// sits beside them in OUT_DIR.
std::vector<IndexRow> indexRows(const std::vector<Row>& rows) {
  auto base = [](const std::string& path) { return path.substr(path.find_last_of('/') + 1); };
  std::vector<IndexRow> out;
  for (const Row& r : rows) {
    IndexRow i;
    i.clip = r.clip;
    i.status = r.status;
    i.error = r.error;
    i.ok = r.ok;
    i.wall_seconds = r.wall_seconds;
    i.solve_seconds = r.solve_seconds;
    i.iterations = r.iterations;
    i.input_hand_of_god_max_bw = r.input_hog_max;
    i.output_hand_of_god_max_bw = r.output_hog_max;
    i.output_force_residual_max_bw = r.force_max_bw;
    i.deviation_link_position_rms_mm = r.link_position_rms_mm;
    i.link = exists(r.html) ? base(r.html) : r.have_report ? base(r.report) : "";
    i.motion = exists(r.motion) ? base(r.motion) : "";
    out.push_back(i);
  }
  return out;
}

}  // namespace

int writeSummary(const BatchArgs& a, std::vector<Row>& rows, const std::string& summary_extra) {
  size_t failed = 0;
  for (Row& r : rows) {
    if (r.status == "pending") {
      r.status = "interrupted";
      r.error = "not run: the batch was interrupted";
    }
    failed += r.ok ? 0 : 1;
  }
  std::ostringstream summary;
  summary << "{\n  \"in_dir\": " << jsonString(a.in_dir) << ",\n  \"out_dir\": " << jsonString(a.out_dir)
          << summary_extra << ",\n  \"total\": " << rows.size() << ",\n  \"ok\": " << rows.size() - failed
          << ",\n  \"failed\": " << failed << ",\n  \"clips\": [";
  for (size_t i = 0; i < rows.size(); ++i) summary << (i ? ",\n    " : "\n    ") << rowJson(rows[i]);
  summary << "\n  ]\n}\n";
  const std::string summary_path = a.out_dir + "/summary.json";
  const bool wrote = writeAtomically(summary_path, summary.str());

  const std::string index_path = a.out_dir + "/index.html";
  const bool wrote_index = writeAtomically(index_path, batchIndexHtml(a.in_dir, indexRows(rows)));

  printTable(rows);
  std::printf("%zu clips: %zu ok, %zu failed; summary: %s, index: %s\n", rows.size(), rows.size() - failed, failed,
              wrote ? summary_path.c_str() : "(could not be written)",
              wrote_index ? index_path.c_str() : "(could not be written)");
  if (!wrote) std::fprintf(stderr, "poise batch: cannot write %s\n", summary_path.c_str());
  if (!wrote_index) std::fprintf(stderr, "poise batch: cannot write %s\n", index_path.c_str());
  if (g_interrupted) return 130;
  return failed == 0 && wrote && wrote_index ? 0 : 1;
}

int runBatch(const Invocation& inv) {
  if (inv.has("--collect")) {
    ProgressMode progress = ProgressMode::Auto;
    for (const GivenOption& given : inv.options) {
      const std::string name = given.spec->name;
      if (name == "--progress") {
        if (given.value == "json") progress = ProgressMode::Json;
        else if (given.value == "bar") progress = ProgressMode::Bar;
        else if (given.value == "none") progress = ProgressMode::None;
        else return usageError(inv, "--progress takes bar, json or none, not '" + given.value + "'");
      } else if (name != "--collect") {
        return usageError(inv, "--collect takes OUT_DIR and --progress only, not " + name);
      }
    }
    if (inv.positionals.size() != 1) return usageError(inv, "--collect takes one folder, OUT_DIR");
    ContextHandle ctx = openContext(inv, false);
    if (!ctx) return 1;
    return collectSlurmBatch(ctx.get(), inv.positionals[0], progress);
  }
  BatchArgs a;
  if (!readBatchArgs(inv, a)) return 2;
  std::string task_clip, task_input, task_anim, task_status;
  if (!readString(inv, "--task-clip", task_clip) || !readString(inv, "--task-input", task_input) ||
      !readString(inv, "--task-anim", task_anim) || !readString(inv, "--task-status", task_status))
    return 2;
  if (!task_clip.empty()) {  // a Slurm task: one row, as the local batch runs it
    ContextHandle ctx = openContext(inv, false);
    if (!ctx) return 1;
    if (a.html && !poise_html_report_available()) a.html = false;
    Row r;
    r.clip = task_clip;
    r.input = a.in_dir + "/" + task_input;
    r.anim = task_anim;
    r.report = a.out_dir + "/" + r.clip + ".report.json";
    r.log = a.out_dir + "/" + r.clip + ".log";
    r.html = a.out_dir + "/" + r.clip + ".report.html";
    r.motion = a.out_dir + "/" + r.clip + ".clean." + a.format;
    return runSlurmTask(ctx.get(), a, r, task_status);
  }
  std::vector<std::string> names;
  if (!listClips(a.in_dir, names)) {
    std::fprintf(stderr, "poise batch: cannot read the folder '%s': %s\n", a.in_dir.c_str(), std::strerror(errno));
    return 2;
  }
  if (!makeDirs(a.out_dir)) {
    std::fprintf(stderr, "poise batch: cannot create the folder '%s': %s\n", a.out_dir.c_str(),
                 std::strerror(errno));
    return 2;
  }
  // The cleaned motions are motion files: in IN_DIR the next run would take them for clips.
  struct stat in_st {}, out_st {};
  if (stat(a.in_dir.c_str(), &in_st) == 0 && stat(a.out_dir.c_str(), &out_st) == 0 && in_st.st_dev == out_st.st_dev &&
      in_st.st_ino == out_st.st_ino) {
    std::fprintf(stderr, "poise batch: OUT_DIR must be another folder than IN_DIR: the cleaned motions written "
                         "there would be taken for clips by the next run\n");
    return 2;
  }
  const std::string self = selfPath();
  if (self.empty()) {
    std::fprintf(stderr, "poise batch: cannot find its own executable (/proc/self/exe)\n");
    return 2;
  }
  if (a.html && !poise_html_report_available()) {
    if (a.progress != ProgressMode::Json)  // stderr carries only JSON lines then
      std::fprintf(stderr, "poise batch: this build cannot write HTML reports (no three.js at build time: "
                           "tools/setup.sh); index.html links the JSON reports\n");
    a.html = false;
  }
  // The reports are read back in this process; its log stays quiet (stderr may carry JSON only).
  ContextHandle ctx = openContext(inv, false);
  if (!ctx) return 1;
  // Several clips at once on few cores: one BLAS thread per child unless the user chose.
  if (a.jobs > 1) setenv("OPENBLAS_NUM_THREADS", "1", 0);

  std::vector<Row> rows;
  for (const std::string& name : names) {
    Row r;
    r.clip = name;
    r.input = a.in_dir + "/" + name;
    if (!a.all_animations) {
      rows.push_back(r);
      continue;
    }
    // --anim all: a row per animation, "<file>_<animation>"; a file that cannot be read (or
    // has no animation) keeps one row, whose clean says why.
    const std::vector<std::string> anims = animationNames(ctx.get(), r.input);
    if (anims.empty()) rows.push_back(r);
    for (size_t k = 0; k < anims.size(); ++k) {
      Row ra = r;
      ra.clip = perAnimationPath(name, anims[k]);
      ra.anim = std::to_string(k);
      rows.push_back(ra);
    }
  }
  for (Row& r : rows) {
    r.report = a.out_dir + "/" + r.clip + ".report.json";
    r.log = a.out_dir + "/" + r.clip + ".log";
    r.html = a.out_dir + "/" + r.clip + ".report.html";
    r.motion = a.out_dir + "/" + r.clip + ".clean." + a.format;
  }
  if (a.slurm) return runSlurmBatch(ctx.get(), a, rows);

  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  Progress progress(a.progress, rows.size());
  size_t done = 0, failed = 0, running = 0, next = 0;
  bool killed = false;
  while (done < rows.size()) {
    // Launch up to -j children; skipped clips cost nothing.
    while (!g_interrupted && next < rows.size() && running < static_cast<size_t>(a.jobs)) {
      Row& r = rows[next++];
      if (!a.force && complete(ctx.get(), r, a)) {
        r.skipped = true;
        ++done;
        failed += r.ok ? 0 : 1;
        progress.finished(r, done, failed, running);
        continue;
      }
      if (!launch(self, a, r)) {
        r.status = "failed";
        r.error = std::string("fork failed: ") + std::strerror(errno);
        ++done;
        ++failed;
        progress.finished(r, done, failed, running);
        continue;
      }
      ++running;
      progress.started(r);
    }
    if (g_interrupted && !killed) {
      for (Row& r : rows)
        if (r.pid > 0) kill(r.pid, SIGTERM);
      killed = true;
    }
    if (running == 0) {
      if (g_interrupted) break;  // nothing left to wait for; the rest stays pending
      continue;
    }
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      usleep(200 * 1000);
      progress.tick(done, failed, running);
      continue;
    }
    if (pid < 0) break;  // no children left: cannot happen while running > 0
    for (Row& r : rows) {
      if (r.pid != pid) continue;
      collect(ctx.get(), r, wstatus);
      --running;
      ++done;
      failed += r.ok ? 0 : 1;
      progress.finished(r, done, failed, running);
    }
  }
  progress.end(done, failed);
  return writeSummary(a, rows, "");
}

const Command kBatchCommand = {
    "batch",
    "clean every motion file of a folder, one child process per clip",
    "batch IN_DIR -o OUT_DIR [options] | batch --collect OUT_DIR",
    "Clean every .bvh/.fbx/.gltf/.glb file of IN_DIR (not recursive), one child `poise clean`\n"
    "process per clip, N at a time (default 1), so a crash in one clip never stops the others.\n"
    "Per clip OUT_DIR gets the cleaned motion <file>.clean.glb (.fbx, .bvh with --format; with --range the whole\n"
    "clip, the range in place, unless --range-only), <file>.report.json, the HTML report\n"
    "<file>.report.html (unless --no-html) and <file>.log; at the end a table on stdout,\n"
    "OUT_DIR/summary.json and OUT_DIR/index.html (a sortable table linking every report and\n"
    "motion). A clip whose outputs are all in OUT_DIR is skipped (its row comes from its report,\n"
    "nothing of it is rewritten) unless --force. Progress goes to\n"
    "stderr: a bar on a terminal, one line per clip otherwise, JSON lines with --progress json.\n"
    "The clean options apply to every clip (an input, --report, -o and --html are set by batch).\n"
    "--anim all: every animation of every file is a clip of its own, <file>_<animation>, solved\n"
    "in its own child process.\n"
    "--scheduler slurm: the clips go to one Slurm job array through sbatch, a task per clip (the\n"
    "script in OUT_DIR/slurm/batch.sbatch), each cleaned as here; batch waits, resubmits once a\n"
    "task that ended without its report, and writes the same outputs. --no-wait returns once\n"
    "submitted (the job id on stdout); `poise batch --collect OUT_DIR` waits and writes them later.\n"
    "IN_DIR, OUT_DIR and poise itself must be at the same paths on every node.\n"
    "Inputs are only read; every output is written atomically.\n",
    batchOptionGroups(),
    runBatch};

}  // namespace poise_cli
