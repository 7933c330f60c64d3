// The plan of a take cleaned in windows: where the windows lie, the one ground shift and set of
// units they share, and its file, plan.json, in the work folder (docs/windows.md).
#include <sys/stat.h>

#include <climits>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pipeline/windows_files.hpp"
#include "poise/error.hpp"
#include "poise/json_value.hpp"
#include "poise/json_writer.hpp"
#include "poise/output_file.hpp"
#include "poise/windows.hpp"

namespace poise {

using windows::kSeamMargin;

namespace {

[[noreturn]] void bad(const std::string& m) { throw Error(ErrorCode::InvalidArgument, "windows: " + m); }

// FNV-1a: stable across builds and hosts, unlike std::hash.
std::string hashHex(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Everything that changes the solution of a window: the source, the range and the settings
// (not the iteration and time limits, which only decide whether it is reached).
std::string fingerprintOf(const WindowJob& job, const LinkTrajectory& take, int first) {
  std::ostringstream s;
  char real[PATH_MAX];
  const std::string path = realpath(job.source.path.c_str(), real) ? real : job.source.path;
  s.precision(17);
  const SolveSettings& o = job.settings;
  s << path << '|' << job.source.animation << '|' << job.source.bone_map << '|' << job.clip->frames()
    << '|' << take.dt() << '|' << first << '|' << take.frames() << '|' << static_cast<int>(o.method) << '|'
    << o.scaling << o.ground_from_frames << '|' << o.unit_mass_kg << ',' << o.unit_length_m << ',' << o.unit_time_s
    << '|' << o.physics.friction << ',' << o.physics.gravity.transpose() << '|' << o.orientation_limit_deg << ','
    << o.position_limit_m << ',' << o.tolerance << '|' << static_cast<int>(job.in_place.mode);
  for (double v : o.penalty_schedule) s << ',' << v;
  s << '|';
  for (double v : o.relaxation_schedule) s << ',' << v;
  s << '|';
  for (int i = 0; i < kWeightCount; ++i) s << weightAt(o.weights, i) << ',';
  s << '|' << job.rig->total_mass;
  for (const RigLink& l : job.rig->links) s << ',' << l.mass;
  return hashHex(s.str());
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::FileNotFound, "windows: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void makeDir(const std::string& dir) {
  if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw Error(ErrorCode::IoFailed, "windows: cannot create the work folder " + dir + ": " + std::strerror(errno));
}

std::string planJson(const WindowPlan& p) {
  JsonWriter w;
  w.beginObject().field("kind", "poise-windows-plan").field("version", 1).field("source", p.source_path)
      .field("animation", p.animation).field("options", p.options).field("fingerprint", p.fingerprint)
      .field("first_frame", p.first_frame).field("frames", p.frames).field("dt", p.dt).field("window_s", p.window_s)
      .field("overlap_s", p.overlap_s).field("overlap_frames", p.overlap_frames)
      .field("ground_shift_m", p.ground_shift_m);
  w.key("units").beginObject().field("enabled", p.units.enabled).field("mass_kg", p.units.mass_kg)
      .field("length_m", p.units.length_m).field("time_s", p.units.time_s).endObject();
  w.key("windows").beginArray();
  for (const WindowSpec& x : p.windows)
    w.beginObject().field("index", x.index).field("first_frame", x.first_frame).field("frames", x.frames).endObject();
  w.endArray().endObject();
  return w.str() + "\n";
}

}  // namespace

namespace windows {

std::string planPath(const std::string& dir) { return dir + "/plan.json"; }
std::string resultPath(const std::string& dir, int k) { return dir + "/window_" + std::to_string(k) + ".report.json"; }
std::string recordPath(const std::string& dir, int k) { return dir + "/window_" + std::to_string(k) + ".json"; }

LinkTrajectory takeReference(const WindowJob& job, const WindowPlan& plan) {
  LinkTrajectory take = framesInRange(*job.clip, job.range, "windows");
  take.raise(plan.ground_shift_m);
  return take;
}

LinkTrajectory slice(const LinkTrajectory& t, int first, int frames) {
  LinkTrajectory out(frames, t.dt());
  for (int i = 0; i < frames; ++i) out.setFrame(i, t.frame(first + i));
  return out;
}

SolveSettings windowSettings(const WindowJob& job, const WindowPlan& plan) {
  SolveSettings s = job.settings;
  s.ground_from_frames = false;  // the plan's one shift is already applied
  if (plan.units.enabled) {
    s.unit_mass_kg = plan.units.mass_kg;
    s.unit_length_m = plan.units.length_m;
    s.unit_time_s = plan.units.time_s;
  }
  return s;
}

WindowPlan checkedPlan(const WindowJob& job) {
  WindowPlan plan = readPlan(job.work_dir);
  WindowOptions o;
  o.window_s = plan.window_s;
  o.overlap_s = plan.overlap_s;
  const WindowPlan mine = planWindows(job, o);
  if (mine.fingerprint != plan.fingerprint || mine.windows.size() != plan.windows.size())
    bad("the work folder " + job.work_dir + " holds the plan of another take or other settings (" +
        plan.source_path + "); give the same clip and options, or another --work-dir");
  return plan;
}

}  // namespace windows

WindowPlan planWindows(const WindowJob& job, const WindowOptions& options) {
  if (!job.rig || !job.clip) bad("no clip");
  if (!std::isfinite(options.window_s) || options.window_s < 0.0) bad("the window must be 0 (off) or a positive number of seconds");
  if (!std::isfinite(options.overlap_s) || options.overlap_s <= 0.0) bad("the overlap must be a positive number of seconds");
  const LinkTrajectory take = framesInRange(*job.clip, job.range, "windows");
  WindowPlan p;
  p.source_path = job.source.path;
  p.animation = job.source.animation;
  p.options = options.options;
  p.first_frame = firstFrameOf(*job.clip, job.range);
  p.frames = take.frames();
  p.dt = take.dt();
  p.window_s = options.window_s;
  p.overlap_s = options.overlap_s;
  p.fingerprint = fingerprintOf(job, take, p.first_frame);
  const int T = take.frames();
  const int W = static_cast<int>(std::lround(options.window_s / take.dt())) + 1;
  const int O = std::max(1, static_cast<int>(std::lround(options.overlap_s / take.dt())));
  p.overlap_frames = O;
  if (options.window_s <= 0.0 || T <= W) {
    p.windows.push_back({0, p.first_frame, T});
    return p;
  }
  if (job.settings.physics.cyclic)
    bad("a cyclic range longer than one window is not supported (a cycle is one problem): clean it with the window off, "
        "or a longer --window");
  if (job.in_place.mode == InPlaceMode::Yes || (job.in_place.mode == InPlaceMode::Auto && detectInPlace(*job.rig, take).detected))
    bad("in-place input longer than one window is not supported: clean it with the window off, or --in-place no");
  // A window between two others keeps, between its overlaps, room for both seams' re-solves.
  if (W - 2 * O < 2 * kSeamMargin)
    bad("a window of " + std::to_string(W) + " frames is too short for an overlap of " + std::to_string(O) +
        " frames: it needs at least 2 x overlap + " + std::to_string(2 * kSeamMargin) + " frames");
  // As few windows as fit, spread evenly; fewer (a little longer) where the seams' re-solves
  // would otherwise not fit between two overlaps.
  // The first and last windows hold one seam's margin beyond their overlap, the others two.
  int n = static_cast<int>(std::ceil(double(T - O) / double(W - O)));
  while (n > 2 && double(T - O) / n - O < 2 * kSeamMargin) --n;
  if (n == 2 && double(T - O) / n < kSeamMargin) n = 1;
  if (n == 1) {
    p.windows.push_back({0, p.first_frame, T});
    return p;
  }
  const double stride = double(T - O) / n;
  for (int k = 0; k < n; ++k) {
    const int a = static_cast<int>(std::lround(k * stride));
    const int b = k + 1 == n ? T : static_cast<int>(std::lround((k + 1) * stride)) + O;
    p.windows.push_back({k, p.first_frame + a, b - a});
  }
  p.ground_shift_m = job.settings.ground_from_frames ? -take.lowestFootCorner(*job.rig) : 0.0;
  LinkTrajectory raised = take;
  raised.raise(p.ground_shift_m);
  const SolveSettings& s = job.settings;
  if (!s.scaling)
    p.units = Scaling{false, 1.0, 1.0, 1.0};
  else if (s.unit_mass_kg > 0.0 && s.unit_length_m > 0.0 && s.unit_time_s > 0.0)
    p.units = Scaling{true, s.unit_mass_kg, s.unit_length_m, s.unit_time_s};
  else
    p.units = fitScaling(*job.rig, raised, s.physics, s.weights);
  return p;
}

void writePlan(const std::string& work_dir, const WindowPlan& plan) {
  if (work_dir.empty()) bad("no work folder");
  makeDir(work_dir);
  struct stat st {};
  if (stat(windows::planPath(work_dir).c_str(), &st) == 0) {
    const WindowPlan old = readPlan(work_dir);
    if (old.fingerprint != plan.fingerprint || old.windows.size() != plan.windows.size() ||
        old.window_s != plan.window_s || old.overlap_s != plan.overlap_s)
      bad("the work folder " + work_dir + " holds the plan of another take or other options (" + old.source_path +
          ", window " + std::to_string(old.window_s) + " s, overlap " + std::to_string(old.overlap_s) +
          " s); remove it to start again, or give another --work-dir");
    return;  // the same plan: its windows' results are reused
  }
  writeOutputFile(windows::planPath(work_dir), planJson(plan), InputFiles(plan.source_path), "the window plan");
}

WindowPlan readPlan(const std::string& work_dir) {
  const std::string path = windows::planPath(work_dir);
  const JsonValue j = JsonValue::parse(readText(path));
  if (j["kind"].string() != "poise-windows-plan")
    throw Error(ErrorCode::ImportFailed, "windows: " + path + " is not a window plan");
  WindowPlan p;
  p.source_path = j["source"].string();
  p.animation = j["animation"].string();
  p.options = j["options"].string();
  p.fingerprint = j["fingerprint"].string();
  p.first_frame = static_cast<int>(j["first_frame"].number());
  p.frames = static_cast<int>(j["frames"].number());
  p.dt = j["dt"].number();
  p.window_s = j["window_s"].number();
  p.overlap_s = j["overlap_s"].number();
  p.overlap_frames = static_cast<int>(j["overlap_frames"].number());
  p.ground_shift_m = j["ground_shift_m"].number();
  const JsonValue& u = j["units"];
  p.units = Scaling{u["enabled"].boolean(true), u["mass_kg"].number(1.0), u["length_m"].number(1.0),
                    u["time_s"].number(1.0)};
  for (const JsonValue& x : j["windows"].items())
    p.windows.push_back({static_cast<int>(x["index"].number()), static_cast<int>(x["first_frame"].number()),
                         static_cast<int>(x["frames"].number())});
  if (p.windows.empty() || p.frames <= 0) throw Error(ErrorCode::ImportFailed, "windows: " + path + " has no windows");
  return p;
}

}  // namespace poise
