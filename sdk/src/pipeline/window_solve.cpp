// One window of a take's plan solved on its own (a process of its own, a farm's task): its
// result and then its record written atomically into the work folder, a failed first attempt
// retried once from its neighbours' solutions (docs/windows.md).
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "pipeline/run_checks.hpp"
#include "pipeline/windows_files.hpp"
#include "poise/error.hpp"
#include "poise/json_value.hpp"
#include "poise/json_writer.hpp"
#include "poise/output_file.hpp"
#include "poise/report_reader.hpp"
#include "poise/windows.hpp"
#include "solver/cleanup_from.hpp"

namespace poise {

namespace {

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

bool usable(SolveStatus s) { return s == SolveStatus::Solved || s == SolveStatus::Acceptable; }

std::string recordJson(const WindowRecord& r) {
  JsonWriter w;
  w.beginObject().field("index", r.index).field("first_frame", r.first_frame).field("frames", r.frames)
      .field("status", r.status).field("ok", r.ok).field("message", r.message).field("host", r.host)
      .field("iterations", r.iterations).field("attempts", r.attempts).field("seconds", r.seconds)
      .field("first_failure", r.first_failure).field("peak_rss_mb", r.peak_rss_mb).endObject();
  return w.str() + "\n";
}

// Window k's frames of a solved neighbour, or an empty solution.
Solution neighbourSolution(const std::string& dir, const WindowPlan& plan, int k) {
  if (k < 0 || k >= static_cast<int>(plan.windows.size())) return {};
  if (!readWindowRecord(dir, plan, k).ok) return {};
  return readCleanupReport(windows::resultPath(dir, k)).result.solution;
}

// The start of a retry: the first attempt's best point, with every frame a solved neighbour
// also covers (the overlaps) taken from the neighbour.
Solution retryStart(const std::string& dir, const WindowPlan& plan, int k, const Solution& own, int contacts) {
  Solution start = own;
  const WindowSpec& me = plan.windows[k];
  for (int j : {k - 1, k + 1}) {
    const Solution n = neighbourSolution(dir, plan, j);
    if (n.trajectory.frames() == 0) continue;
    const WindowSpec& other = plan.windows[j];
    for (int t = 0; t < me.frames; ++t) {
      const int u = me.first_frame + t - other.first_frame;
      if (u < 0 || u >= other.frames) continue;
      start.trajectory.setFrame(t, n.trajectory.frame(u));
      for (int i = 0; i < kJointCount; ++i) {
        start.joint_force[t * kJointCount + i] = n.joint_force[u * kJointCount + i];
        start.joint_torque[t * kJointCount + i] = n.joint_torque[u * kJointCount + i];
      }
      for (int i = 0; i < contacts; ++i) start.contact_force[t * contacts + i] = n.contact_force[u * contacts + i];
    }
  }
  return start;
}

}  // namespace

WindowRecord readWindowRecord(const std::string& dir, const WindowPlan& plan, int k) {
  if (k < 0 || k >= static_cast<int>(plan.windows.size()))
    throw Error(ErrorCode::InvalidArgument, "windows: no window " + std::to_string(k) + " (the plan has " +
                                                std::to_string(plan.windows.size()) + ", from 0)");
  WindowRecord r;
  r.index = k;
  r.first_frame = plan.windows[k].first_frame;
  r.frames = plan.windows[k].frames;
  std::ifstream in(windows::recordPath(dir, k), std::ios::binary);
  if (!in) return r;
  std::ostringstream s;
  s << in.rdbuf();
  const JsonValue j = JsonValue::parse(s.str());
  r.done = true;
  r.status = j["status"].string();
  r.ok = j["ok"].boolean();
  r.message = j["message"].string();
  r.host = j["host"].string();
  r.iterations = static_cast<int>(j["iterations"].number());
  r.attempts = static_cast<int>(j["attempts"].number());
  r.seconds = j["seconds"].number();
  r.first_failure = j["first_failure"].string();
  r.peak_rss_mb = j["peak_rss_mb"].number();
  // A record without its result is not done (a result file lost or removed).
  if (r.ok && !std::ifstream(windows::resultPath(dir, k))) r.ok = r.done = false;
  return r;
}

WindowRecord solveWindow(const WindowJob& job, int k, const CleanupProgressFn& progress) {
  const WindowPlan plan = windows::checkedPlan(job);
  WindowRecord rec = readWindowRecord(job.work_dir, plan, k);
  if (rec.ok) {
    rec.reused = true;
    return rec;
  }
  const WindowSpec& spec = plan.windows[k];
  const LinkTrajectory take = windows::takeReference(job, plan);
  const LinkTrajectory reference = windows::slice(take, spec.first_frame - plan.first_frame, spec.frames);
  const SolveSettings settings = windows::windowSettings(job, plan);
  const int contacts = static_cast<int>(job.rig->contacts.size());

  Run run;
  run.kind = RunKind::Cleanup;
  run.source = job.source;
  run.rig = *job.rig;
  run.settings = settings;
  run.first_frame = spec.first_frame;
  run.solve = cleanup(*job.rig, reference, settings, pipeline::recording(progress, run.progress));
  rec = WindowRecord{};
  rec.index = k;
  rec.first_frame = spec.first_frame;
  rec.frames = spec.frames;
  rec.attempts = 1;
  double seconds = run.solve.total_seconds;
  int iterations = run.solve.total_iterations;
  if (!usable(run.solve.status) && run.solve.status != SolveStatus::Cancelled) {
    rec.first_failure = std::string(solveStatusName(run.solve.status)) + ": " + run.solve.message;
    const Solution start = retryStart(job.work_dir, plan, k, run.solve.solution, contacts);
    run.progress.clear();
    run.solve = cleanupFrom(*job.rig, reference, settings, start, {}, pipeline::recording(progress, run.progress));
    rec.attempts = 2;
    seconds += run.solve.total_seconds;
    iterations += run.solve.total_iterations;
  }
  run.solve.ground_shift_m = plan.ground_shift_m;
  run.ground_offset_m = job.source.ground_offset_m + plan.ground_shift_m;
  run.checks = pipeline::checkRun(*job.rig, run.solve);
  rec.done = true;
  rec.ok = usable(run.solve.status);
  rec.status = solveStatusName(run.solve.status);
  rec.message = run.solve.message;
  rec.iterations = iterations;
  rec.seconds = seconds;
  rec.host = hostName();
  rusage usage {};
  if (getrusage(RUSAGE_SELF, &usage) == 0) rec.peak_rss_mb = usage.ru_maxrss / 1024.0;  // Linux: kB
  InputFiles inputs(job.source.path);
  inputs.add(windows::planPath(job.work_dir));
  // The result first, the record last: a record names a result that is whole.
  writeOutputFile(windows::resultPath(job.work_dir, k), reportJson(run), inputs, "the window's result");
  writeOutputFile(windows::recordPath(job.work_dir, k), recordJson(rec), inputs, "the window's record");
  return rec;
}

}  // namespace poise
