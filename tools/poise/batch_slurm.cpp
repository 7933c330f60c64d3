// `poise batch --scheduler slurm`: the clips not done go to one Slurm job array, a task per
// clip, each running the clip exactly as the local batch does (the hidden --task-* mode of
// `poise batch`); then it waits, resubmits once what ended without its report, and writes the
// same summary.json, index.html and table as the local run. OUT_DIR/slurm/ keeps the sbatch
// script (what ran), the state `--collect` resumes from, and each task's outcome and output.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "batch_progress.hpp"
#include "batch_rows.hpp"
#include "slurm_client.hpp"

namespace poise_cli {

namespace {

void onSignal(int) { g_interrupted = 1; }

// A task ends without its report (its process failed, crashed or was killed by Slurm: time
// limit, scancel, a node lost) at most this many times before its clip is reported failed.
// A clip whose solve ran and wrote its report is not run again: it would end the same.
constexpr size_t kMaxAttempts = 2;

// Seconds between two looks at the queue.
int pollSeconds() {
  const char* env = std::getenv("POISE_SLURM_POLL_SECONDS");
  const int s = env ? std::atoi(env) : 0;
  return s > 0 ? s : 2;
}

std::string absolutePath(const std::string& path) {
  char buf[PATH_MAX];
  return realpath(path.c_str(), buf) ? std::string(buf) : path;
}

std::string hostName() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string();
}

std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\t', ' ');
  return text;
}

std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \r\t") != std::string::npos) last = line;
  return last;
}

std::vector<int> taskIds(const std::vector<size_t>& rows) { return std::vector<int>(rows.begin(), rows.end()); }

std::string inputName(const BatchArgs& a, const Row& r) { return r.input.substr(a.in_dir.size() + 1); }

// What the waiting batch and --collect know of a submitted batch (OUT_DIR/slurm/batch.state,
// tab-separated lines): the inputs, each row, and each job with the rows it ran.
struct SlurmState {
  std::string script, path;
  std::vector<std::string> jobs;            // every job submitted, in order
  std::vector<std::vector<std::string>> row_jobs;  // per row, the jobs that ran it
};

std::string stateText(const BatchArgs& a, const std::vector<Row>& rows, const SlurmState& s) {
  std::ostringstream o;
  o << "poise-batch-slurm\t1\nin_dir\t" << a.in_dir << "\nformat\t" << a.format << "\nhtml\t" << (a.html ? 1 : 0)
    << "\nscript\t" << s.script << "\n";
  for (const Row& r : rows) o << "row\t" << r.clip << "\t" << inputName(a, r) << "\t" << r.anim << "\n";
  for (const std::string& job : s.jobs) {
    o << "job\t" << job << "\t";
    bool first = true;
    for (size_t i = 0; i < rows.size(); ++i)
      if (std::find(s.row_jobs[i].begin(), s.row_jobs[i].end(), job) != s.row_jobs[i].end()) {
        o << (first ? "" : ",") << i;
        first = false;
      }
    o << "\n";
  }
  return o.str();
}

void setPaths(const BatchArgs& a, Row& r) {
  r.report = a.out_dir + "/" + r.clip + ".report.json";
  r.log = a.out_dir + "/" + r.clip + ".log";
  r.html = a.out_dir + "/" + r.clip + ".report.html";
  r.motion = a.out_dir + "/" + r.clip + ".clean." + a.format;
}

bool readState(const std::string& out_dir, BatchArgs& a, std::vector<Row>& rows, SlurmState& s, std::string& error) {
  s.path = out_dir + "/slurm/batch.state";
  std::ifstream in(s.path);
  if (!in) {
    error = "no submitted Slurm batch in " + out_dir + " (" + s.path + " cannot be read)";
    return false;
  }
  a.out_dir = out_dir;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, '\t')) f.push_back(field);
    if (line.size() && line.back() == '\t') f.push_back("");
    if (f.empty()) continue;
    if (f[0] == "poise-batch-slurm") header = true;
    else if (f[0] == "in_dir" && f.size() == 2) a.in_dir = f[1];
    else if (f[0] == "format" && f.size() == 2) a.format = f[1];
    else if (f[0] == "html" && f.size() == 2) a.html = f[1] == "1";
    else if (f[0] == "script" && f.size() == 2) s.script = f[1];
    else if (f[0] == "row" && f.size() >= 3) {
      Row r;
      r.clip = f[1];
      r.input = a.in_dir + "/" + f[2];
      r.anim = f.size() > 3 ? f[3] : "";
      setPaths(a, r);
      rows.push_back(r);
      s.row_jobs.emplace_back();
    } else if (f[0] == "job" && f.size() >= 2) {
      s.jobs.push_back(f[1]);
      std::stringstream ids(f.size() > 2 ? f[2] : "");
      std::string id;
      while (std::getline(ids, id, ','))
        if (!id.empty() && static_cast<size_t>(std::atoi(id.c_str())) < rows.size())
          s.row_jobs[static_cast<size_t>(std::atoi(id.c_str()))].push_back(f[1]);
    }
  }
  if (!header) {
    error = s.path + " is not a poise batch state";
    return false;
  }
  return true;
}

// The outcome a task writes for the waiting batch: "key<TAB>value" lines.
bool readTaskStatus(poise_context* ctx, const std::string& path, Row& r) {
  std::ifstream in(path);
  if (!in) return false;
  std::map<std::string, std::string> kv;
  std::string line;
  while (std::getline(in, line)) {
    const size_t tab = line.find('\t');
    if (tab != std::string::npos) kv[line.substr(0, tab)] = line.substr(tab + 1);
  }
  if (!kv.count("status")) return false;
  r.status = kv["status"];
  r.ok = kv["ok"] == "1";
  r.skipped = kv["skipped"] == "1";
  r.have_report = kv["have_report"] == "1";
  r.exit_code = kv.count("exit_code") ? std::atoi(kv["exit_code"].c_str()) : -1;
  r.signal = std::atoi(kv["signal"].c_str());
  r.wall_seconds = kv.count("wall_seconds") ? std::atof(kv["wall_seconds"].c_str()) : NAN;
  r.host = kv["host"];
  r.error = kv["error"];
  if (r.have_report && !readReport(ctx, r)) {
    r.have_report = false;
    r.ok = false;
    r.status = "failed";
    r.error = "its report " + r.report + " cannot be read here";
  }
  if (r.have_report && !r.skipped && !r.error.empty() && r.ok) r.error.clear();
  return true;
}

void progressLine(ProgressMode mode, const char* event, const Row& r, const std::string& detail) {
  if (mode == ProgressMode::Json)
    std::fprintf(stderr, "{\"event\": \"%s\", \"clip\": %s, \"detail\": %s}\n", event, jsonString(r.clip).c_str(),
                 jsonString(detail).c_str());
  else if (mode != ProgressMode::None)
    std::fprintf(stderr, "poise batch: %s: %s\n", r.clip.c_str(), detail.c_str());
  std::fflush(stderr);
}

// Waits for every row's last task; resubmits once those that ended without their report.
int waitAndSummarize(poise_context* ctx, const BatchArgs& a, std::vector<Row>& rows, SlurmState& s) {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  Progress progress(a.progress, rows.size());
  const ProgressMode lines = a.progress;  // the start and resubmit lines, besides the progress
  const std::string slurm_dir = a.out_dir + "/slurm";

  std::vector<bool> final(rows.size(), false), announced(rows.size(), false);
  size_t done = 0, failed = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!s.row_jobs[i].empty()) continue;
    // Not submitted: done before (its outputs are its row), or gone since.
    Row& r = rows[i];
    if (!complete(ctx, r, a)) {
      r.status = "failed";
      r.error = "not submitted, and its outputs are not all in " + a.out_dir;
    }
    r.skipped = true;
    final[i] = true;
    ++done;
    failed += r.ok ? 0 : 1;
    progress.finished(r, done, failed, 0);
  }
  std::string last_error;
  while (done < rows.size()) {
    if (g_interrupted) {
      std::fprintf(stderr, "poise batch: interrupted; the Slurm jobs keep running (scancel");
      for (const std::string& job : s.jobs) std::fprintf(stderr, " %s", job.c_str());
      std::fprintf(stderr, " stops them); poise batch --collect %s waits for them and writes the summary\n",
                   a.out_dir.c_str());
      return 130;
    }
    std::set<std::string> active;
    for (size_t i = 0; i < rows.size(); ++i)
      if (!final[i]) active.insert(s.row_jobs[i].back());
    std::map<std::string, QueuedTask> queue;
    std::string error;
    if (!queuedTasks({active.begin(), active.end()}, queue, error)) {
      if (error != last_error) std::fprintf(stderr, "poise batch: %s; trying again\n", error.c_str());
      last_error = error;
      sleep(static_cast<unsigned>(pollSeconds()));
      continue;
    }
    last_error.clear();
    std::vector<size_t> again;
    size_t running = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (final[i]) continue;
      Row& r = rows[i];
      const std::string task = s.row_jobs[i].back() + "_" + std::to_string(i);
      r.slurm_task = task;
      r.attempts = static_cast<int>(s.row_jobs[i].size());
      // The queue is read before the outcome files: a task gone from it has written its own.
      if (!readTaskStatus(ctx, slurm_dir + "/" + task + ".status", r)) {
        const auto q = queue.find(task);
        if (q != queue.end()) {
          if (q->second.state == "RUNNING") {
            ++running;
            if (!announced[i]) {
              announced[i] = true;
              r.host = q->second.node;
              progress.started(r);
              if (lines != ProgressMode::Json) progressLine(lines, "start", r, "running on " + r.host + " (task " + task + ")");
            }
          }
          continue;
        }
        const std::string reason = taskEndReason(s.row_jobs[i].back(), static_cast<int>(i));
        const std::string out = lastLine(slurm_dir + "/" + task + ".out");
        r.status = "killed";
        r.ok = false;
        r.have_report = false;
        r.error = "Slurm task " + task + " ended without its outcome" + (reason.empty() ? "" : " (" + reason + ")") +
                  (out.empty() ? "" : ": " + out);
      }
      announced[i] = false;
      if (!r.ok && !r.have_report && !r.skipped && s.row_jobs[i].size() < kMaxAttempts) {
        again.push_back(i);
        progressLine(lines, "resubmit", r, r.status + ", resubmitted: " + r.error);
        continue;
      }
      final[i] = true;
      ++done;
      failed += r.ok ? 0 : 1;
      progress.finished(r, done, failed, running);
    }
    if (!again.empty()) {
      std::string submit_error;
      const std::string job = submitJob(s.script, arraySpec(taskIds(again)), "", submit_error);
      for (size_t i : again) {
        if (job.empty()) {
          rows[i].error += "; its resubmission failed: " + submit_error;
          final[i] = true;
          ++done;
          ++failed;
          progress.finished(rows[i], done, failed, running);
        } else {
          s.row_jobs[i].push_back(job);
          announced[i] = false;
        }
      }
      if (!job.empty()) {
        s.jobs.push_back(job);
        if (!writeAtomically(s.path, stateText(a, rows, s)))
          std::fprintf(stderr, "poise batch: cannot write %s\n", s.path.c_str());
      }
      continue;
    }
    progress.tick(done, failed, running);
    if (done < rows.size()) sleep(static_cast<unsigned>(pollSeconds()));
  }
  progress.end(done, failed);
  std::string extra = ",\n  \"scheduler\": \"slurm\",\n  \"slurm_jobs\": [";
  for (size_t k = 0; k < s.jobs.size(); ++k) extra += (k ? ", " : "") + jsonString(s.jobs[k]);
  extra += "],\n  \"sbatch_script\": " + jsonString(s.script);
  return writeSummary(a, rows, extra);
}

}  // namespace

int runSlurmBatch(poise_context* ctx, const BatchArgs& given, std::vector<Row>& rows) {
  BatchArgs a = given;
  const std::string self = selfPath();
  for (const Row& r : rows)
    if (r.clip.find_first_of("\t\n") != std::string::npos) {
      std::fprintf(stderr, "poise batch: --scheduler slurm cannot take a file name with a tab or a newline: '%s'\n",
                   r.clip.c_str());
      return 2;
    }
  const std::string slurm_dir = a.out_dir + "/slurm";
  if (!makeDirs(slurm_dir)) {
    std::fprintf(stderr, "poise batch: cannot create the folder '%s': %s\n", slurm_dir.c_str(), std::strerror(errno));
    return 2;
  }
  SlurmState s;
  s.path = slurm_dir + "/batch.state";
  s.script = absolutePath(slurm_dir) + "/batch.sbatch";
  s.row_jobs.resize(rows.size());
  if (exists(s.path)) {
    // A batch submitted before and maybe still running: its tasks would write what a new one
    // writes. Collect it first (or remove OUT_DIR/slurm when it is over).
    BatchArgs old;
    std::vector<Row> old_rows;
    SlurmState old_state;
    std::string error;
    std::map<std::string, QueuedTask> queue;
    if (readState(a.out_dir, old, old_rows, old_state, error) && queuedTasks(old_state.jobs, queue, error) &&
        !queue.empty()) {
      std::fprintf(stderr, "poise batch: %s already has Slurm tasks in the queue (job %s): poise batch --collect %s\n",
                   a.out_dir.c_str(), old_state.jobs.back().c_str(), a.out_dir.c_str());
      return 2;
    }
  }

  std::vector<size_t> todo;
  for (size_t i = 0; i < rows.size(); ++i)
    if (a.force || !complete(ctx, rows[i], a)) todo.push_back(i);
  // The tasks run on other machines: every path they are given is absolute.
  const std::string in_abs = absolutePath(a.in_dir), out_abs = absolutePath(a.out_dir);
  std::ostringstream script;
  script << "#!/bin/sh\n"
         << "# Written by `poise batch --scheduler slurm`: array task K cleans row K of the case below\n"
         << "# exactly as the local `poise batch` does (its log: OUT_DIR/<clip>.log), and leaves its outcome\n"
         << "# in OUT_DIR/slurm/<job>_K.status for the waiting `poise batch` (or `poise batch --collect`).\n"
         << "#SBATCH --job-name=poise-batch\n"
         << "#SBATCH --output=" << out_abs << "/slurm/%A_%a.out\n"
         << "#SBATCH --cpus-per-task=1\n";
  if (!a.partition.empty()) script << "#SBATCH --partition=" << a.partition << "\n";
  if (!a.time_limit.empty()) script << "#SBATCH --time=" << a.time_limit << "\n";
  script << "export OPENBLAS_NUM_THREADS=\"${OPENBLAS_NUM_THREADS:-1}\"\n"
         << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (size_t i = 0; i < rows.size(); ++i)
    script << "  " << i << ") clip=" << shellQuote(rows[i].clip) << " input=" << shellQuote(inputName(a, rows[i]))
           << " anim=" << shellQuote(rows[i].anim) << " ;;\n";
  script << "  *) echo \"poise batch: no clip for array task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n"
         << "exec " << shellQuote(self) << " batch " << shellQuote(in_abs) << " -o " << shellQuote(out_abs)
         << " --format " << a.format << (a.html ? "" : " --no-html") << (a.force ? " --force" : "");
  for (const std::string& option : a.clean_options) script << " " << shellQuote(option);
  script << " \\\n  --task-clip \"$clip\" --task-input \"$input\" ${anim:+--task-anim \"$anim\"} \\\n  --task-status "
         << shellQuote(out_abs + "/slurm/") << "\"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}.status\"\n";
  if (!writeAtomically(s.script, script.str())) {
    std::fprintf(stderr, "poise batch: cannot write %s\n", s.script.c_str());
    return 1;
  }
  if (!todo.empty()) {
    std::string error;
    std::string array = arraySpec(taskIds(todo));
    if (a.jobs_given) array += "%" + std::to_string(a.jobs);
    const std::string job = submitJob(s.script, array, "", error);
    if (job.empty()) {
      std::fprintf(stderr, "poise batch: %s\n", error.c_str());
      return 1;
    }
    s.jobs.push_back(job);
    for (size_t i : todo) s.row_jobs[i].push_back(job);
    if (a.progress != ProgressMode::Json && a.progress != ProgressMode::None)
      std::fprintf(stderr, "poise batch: submitted Slurm job %s, %zu tasks (%s); %zu clips already done\n", job.c_str(),
                   todo.size(), s.script.c_str(), rows.size() - todo.size());
  }
  if (!writeAtomically(s.path, stateText(a, rows, s))) {
    std::fprintf(stderr, "poise batch: cannot write %s\n", s.path.c_str());
    return 1;
  }
  if (a.no_wait && !s.jobs.empty()) {  // (nothing submitted: every clip is done, the summary is written now)
    std::printf("%s\n", s.jobs.back().c_str());
    std::fprintf(stderr, "poise batch: poise batch --collect %s waits for it and writes the summary\n",
                 a.out_dir.c_str());
    return 0;
  }
  return waitAndSummarize(ctx, a, rows, s);
}

int collectSlurmBatch(poise_context* ctx, const std::string& out_dir, ProgressMode progress) {
  BatchArgs a;
  a.progress = progress;
  std::vector<Row> rows;
  SlurmState s;
  std::string error;
  if (!readState(out_dir, a, rows, s, error)) {
    std::fprintf(stderr, "poise batch: %s\n", error.c_str());
    return 2;
  }
  return waitAndSummarize(ctx, a, rows, s);
}

int runSlurmTask(poise_context* ctx, const BatchArgs& a, Row& r, const std::string& status_path) {
  if (!a.force && complete(ctx, r, a)) {
    r.skipped = true;
  } else if (!launch(selfPath(), a, r)) {
    r.status = "failed";
    r.error = std::string("fork failed: ") + std::strerror(errno);
  } else {
    int wstatus = 0;
    while (waitpid(r.pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    collect(ctx, r, wstatus);
  }
  std::ostringstream o;
  o << "status\t" << oneLine(r.status) << "\nok\t" << (r.ok ? 1 : 0) << "\nskipped\t" << (r.skipped ? 1 : 0)
    << "\nhave_report\t" << (r.have_report ? 1 : 0) << "\nexit_code\t" << r.exit_code << "\nsignal\t" << r.signal
    << "\nwall_seconds\t" << r.wall_seconds << "\nhost\t" << oneLine(hostName()) << "\nerror\t" << oneLine(r.error)
    << "\n";
  if (!status_path.empty() && !writeAtomically(status_path, o.str())) {
    std::fprintf(stderr, "poise batch: cannot write %s\n", status_path.c_str());
    return 1;
  }
  std::printf("%s: %s%s%s\n", r.clip.c_str(), r.status.c_str(), r.error.empty() ? "" : ": ", r.error.c_str());
  return r.ok ? 0 : 1;
}

}  // namespace poise_cli
