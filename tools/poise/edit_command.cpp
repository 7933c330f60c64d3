// `poise edit`: clean a clip's range as one cycle, then edit it by continuation (slope,
// heading, stride, cycle length), one value or a sweep over many.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "clip_input.hpp"
#include "command_table.hpp"
#include "context.hpp"
#include "file_names.hpp"
#include "outputs.hpp"
#include "result_printing.hpp"
#include "solve_options.hpp"

namespace poise_cli {
namespace {

const OptionGroup kSweepOption = {
    "sweep",
    {{"--sweep", nullptr, "PARAM=FROM:TO:STEP",
      "solve every value of slope, heading, stride or frames from FROM to TO; writes OUT.sweep.md"}}};

struct Sweep {
  std::string param;  // empty: no sweep
  double from = 0.0, to = 0.0, step = 0.0;
};

bool readSweep(const Invocation& inv, Sweep& out) {
  const std::string* value = inv.last("--sweep");
  if (!value) return true;
  const std::string bad = "--sweep takes PARAM=FROM:TO:STEP (PARAM slope, heading, stride or frames; STEP > 0, "
                          "TO >= FROM, at most 200 steps), not '" + *value + "'";
  const size_t eq = value->find('=');
  if (eq == std::string::npos) return badValue(inv, bad);
  Sweep s;
  s.param = value->substr(0, eq);
  const std::string numbers = value->substr(eq + 1);
  const size_t c1 = numbers.find(':');
  const size_t c2 = c1 == std::string::npos ? c1 : numbers.find(':', c1 + 1);
  if ((s.param != "slope" && s.param != "heading" && s.param != "stride" && s.param != "frames") ||
      c2 == std::string::npos || !parseNumber(numbers.substr(0, c1), s.from) ||
      !parseNumber(numbers.substr(c1 + 1, c2 - c1 - 1), s.to) || !parseNumber(numbers.substr(c2 + 1), s.step) ||
      !(s.step > 0.0) || !(s.to >= s.from) || (s.to - s.from) / s.step > 200)
    return badValue(inv, bad);
  out = s;
  return true;
}

// The name of one sweep value's files: OUT.slope-5, OUT.stride1.25, OUT.frames40.
std::string sweepName(const std::string& base, const std::string& param, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, ".%s%g", param.c_str(), v);
  return base + buf;
}

struct SweepRow {
  double value;
  std::string status;
  int increments = 0;
  double seconds = 0.0, force = 0.0, torque = 0.0, gap = 0.0, penetration = 0.0, complementarity = 0.0,
         sliding = 0.0, clearance = 0.0, deviation = 0.0;
};

SweepRow sweepRow(double value, const poise_result* edited) {
  poise_result_info info;
  info.struct_size = sizeof info;
  poise_result_get_info(edited, &info);
  poise_edit_info e;
  e.struct_size = sizeof e;
  poise_result_get_edit(edited, &e);
  SweepRow row{value, info.status};
  row.increments = info.step_count;
  row.seconds = info.total_seconds;
  row.force = info.force_max_bw;
  row.torque = info.torque_max_bwm;
  row.gap = info.joint_gap_max_mm;
  row.penetration = info.penetration_max_mm;
  row.complementarity = info.complementarity_max;
  row.sliding = e.foot_sliding_mm;
  row.clearance = e.foot_clearance_mm;
  row.deviation = info.link_position_rms_mm;
  return row;
}

std::string sweepTable(const std::string& param, std::vector<SweepRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const SweepRow& x, const SweepRow& y) { return x.value < y.value; });
  std::string table = "| " + param + " | status | solves | seconds | force max bw | torque max bw m | joint gap mm | "
                      "penetration mm | complementarity | sliding mm/contact frame | clearance mm | link dev RMS mm |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SweepRow& r : rows) {
    char line[512];
    std::snprintf(line, sizeof line, "| %g | %s | %d | %.1f | %.2g | %.2g | %.2g | %.2g | %.2g | %.2f | %.1f | %.1f |\n",
                  r.value, r.status.c_str(), r.increments, r.seconds, r.force, r.torque, r.gap, r.penetration,
                  r.complementarity, r.sliding, r.clearance, r.deviation);
    table += line;
  }
  return table;
}

struct EditJob {
  poise_context* ctx;
  const poise_clip* clip;
  std::string input, out_stem;
  std::string out_ext = ".glb";  // of -o: the format every written motion takes
  SolveOptions solve;
  EditParameters edit;
  RagdollSettings ragdoll;
  OutputFiles out;
};

int editOnce(const EditJob& job, const poise_result* base) {
  poise_edit_def def;
  fillEditDef(job.solve, job.edit, def);
  ResultHandle edited;
  const poise_status s = poise_result_edit(base, &def, receive(edited));
  return finishSolve(job.ctx, job.clip, s, edited.get(), job.out, job.ragdoll, job.solve.quiet);
}

// The clip's own value, then outwards on each side, each value continued from its neighbour.
int editSweep(const EditJob& job, const Sweep& sweep, const poise_result* base) {
  poise_result_info binfo;
  binfo.struct_size = sizeof binfo;
  poise_result_get_info(base, &binfo);
  double own = 0.0;
  if (sweep.param == "stride") own = std::hypot(binfo.cyclic_translation[0], binfo.cyclic_translation[2]);
  if (sweep.param == "frames") own = binfo.frame_count;
  std::vector<double> up, down;
  for (int i = 0; sweep.from + i * sweep.step <= sweep.to + 1e-9; ++i) {
    const double v = sweep.from + i * sweep.step;
    (v >= own ? up : down).push_back(v);
  }
  std::reverse(down.begin(), down.end());
  int rc = 0;
  std::vector<SweepRow> rows;
  for (const std::vector<double>* side : {&up, &down}) {
    ResultHandle previous;
    const poise_result* from = base;
    for (double v : *side) {
      EditParameters edit = job.edit;
      if (sweep.param == "slope") edit.slope_deg = v;
      else if (sweep.param == "heading") edit.heading_deg = v;
      else if (sweep.param == "stride") edit.stride_m = v;
      else edit.frames = static_cast<int>(std::lround(v));
      poise_edit_def def;
      fillEditDef(job.solve, edit, def);
      ResultHandle edited;
      std::printf("\n%s = %g\n", sweep.param.c_str(), v);
      const poise_status es = poise_result_edit(from, &def, receive(edited));
      const CallError edit_error(job.ctx, es);
      if (!job.solve.quiet) std::fprintf(stderr, "\n");
      if (!edited) {
        edit_error.print();
        rows.push_back(SweepRow{v, "error"});
        rc = 1;
        break;
      }
      printResult(edited.get());
      const std::string name = sweepName(job.out_stem, sweep.param, v);
      OutputFiles files = job.out;
      files.report = name + ".report.json";
      files.gltf = name + job.out_ext;
      files.html.clear();
      if (writeOutputs(job.ctx, job.clip, edited.get(), files, job.ragdoll)) rc = 1;
      rows.push_back(sweepRow(v, edited.get()));
      previous = std::move(edited);
      from = previous.get();
      if (es != POISE_OK) {
        edit_error.print();
        rc = 1;
        break;  // the next values would start from a failed point
      }
    }
  }
  const std::string table = sweepTable(sweep.param, rows);
  std::printf("\n%s", table.c_str());
  const std::string md = job.out_stem + ".sweep.md";
  if (!outputsAllowed(job.ctx, {job.clip}, {md})) {
    rc = 1;
  } else if (std::FILE* f = std::fopen(md.c_str(), "w")) {
    std::fprintf(f, "# poise edit --sweep %s=%g:%g:%g %s\n\n%s", sweep.param.c_str(), sweep.from, sweep.to,
                 sweep.step, job.input.c_str(), table.c_str());
    std::fclose(f);
    std::printf("summary: %s\n", md.c_str());
  } else {
    std::fprintf(stderr, "poise: cannot write %s\n", md.c_str());
    rc = 1;
  }
  return rc;
}

int runEdit(const Invocation& inv) {
  if (inv.positionals.size() != 1) return usageError(inv, "one input file, IN");
  EditJob job;
  job.input = inv.positionals[0];
  InputSettings in;
  Sweep sweep;
  if (!readInputSettings(inv, in) || !readSolveOptions(inv, job.solve) || !readEditParameters(inv, job.edit) ||
      !readRagdollSettings(inv, job.ragdoll) || !readOutputFiles(inv, job.out) || !readSweep(inv, sweep))
    return 2;
  if (in.all_animations()) return usageError(inv, "--anim all is for retarget, clean, batch and info; edit takes one animation");
  if (!sweep.param.empty() && (!job.out.report.empty() || !job.out.html.empty()))
    return usageError(inv, "--report and --html are for a single edit; a sweep names a report per value");
  job.solve.cyclic = true;
  // The library refuses these too, but only after the cleanup the edit starts from.
  const EditParameters& e = job.edit;
  if (std::abs(e.slope_deg) >= 60.0 || std::abs(e.heading_deg) > 360.0 || e.stride_m < 0.0 || e.stride_m > 5.0 ||
      (e.frames != 0 && (e.frames < 4 || e.frames > 1000)))
    return usageError(inv, "edit parameters out of range (|slope| < 60 deg, |heading| <= 360 deg, stride 0..5 m, "
                           "frames 4..1000)");
  const std::string& gltf = job.out.gltf;
  if (!motionOutputAllowed(gltf)) return 2;
  job.out_ext = gltf.empty() ? ".glb" : gltf.substr(gltf.size() - 4);
  job.out_stem = gltf.empty() ? stem(job.input) + ".edit" : gltf.substr(0, gltf.size() - 4);
  if (job.out.report.empty()) job.out.report = job.out_stem + ".report.json";
  job.out.gltf = job.out_stem + job.out_ext;

  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  job.ctx = ctx.get();
  ClipHandle clip = loadClip(ctx.get(), job.input, in);
  if (!clip) return 1;
  job.clip = clip.get();
  const std::vector<std::string> outputs =
      sweep.param.empty() ? std::vector<std::string>{job.out.report, job.out.gltf, job.out.html}
                          : std::vector<std::string>{job.out_stem + ".sweep.md"};
  if (!outputsAllowed(ctx.get(), {clip.get()}, outputs)) return 1;
  printClipSummary(clip.get());
  poise_cleanup_def cdef;
  fillCleanupDef(job.solve, cdef);
  ResultHandle base;
  std::printf("cleaning the cycle (the start of every edit)\n");
  const poise_status s = poise_clip_clean(clip.get(), &cdef, receive(base));
  const CallError clean_error(ctx.get(), s);
  if (!job.solve.quiet) std::fprintf(stderr, "\n");
  if (!base) return clean_error.print();
  printResult(base.get());
  if (s != POISE_OK) return clean_error.print();
  return sweep.param.empty() ? editOnce(job, base.get()) : editSweep(job, sweep, base.get());
}

}  // namespace

const Command kEditCommand = {
    "edit",
    "clean a range as one cycle, then edit its slope, heading, stride or cycle length",
    "edit IN [options]",
    "Clean IN's range as one cycle (--cyclic implied), then edit it by continuation in small\n"
    "warm-started increments (5 deg slope, 10 deg heading, 5 cm stride, 3 frames). --sweep solves\n"
    "every value from FROM to TO, each continued from its neighbour nearer the clip's own, and\n"
    "writes OUT.<param><value>.glb and .report.json per value and OUT.sweep.md, a summary table\n"
    "(OUT from -o, default the input's name with .edit). Without --sweep it writes OUT.glb and\n"
    "the report (default OUT.report.json).\n",
    {&kInputOptions, &kRangeOption, &kCleanupOptions, &kSolveOptions, &kEditParameterOptions, &kSweepOption,
     &kEditWeightOptions, &kValidateOption, &kRagdollOptions, &kReportOption, &kGltfOptions, &kExportOptions, &kRangeOnlyOption, &kHtmlOption},
    runEdit};

}  // namespace poise_cli
