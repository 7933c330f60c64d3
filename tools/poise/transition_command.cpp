// `poise transition`: synthesize a transition from one clip's range to another's.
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

// A, then B: each with the --anim and --range given after it (before B: A's).
struct TransitionInput {
  std::string path;
  InputSettings settings;
  TimeRange range;
};

bool readTransitionInputs(const Invocation& inv, const InputSettings& shared, TransitionInput (&inputs)[2]) {
  for (size_t i = 0; i < 2; ++i) {
    inputs[i].path = inv.positionals[i];
    inputs[i].settings = shared;
    inputs[i].settings.anim.clear();
  }
  for (const GivenOption& given : inv.options) {
    TransitionInput& input = inputs[given.positionals_before >= 2 ? 1 : 0];
    const std::string name = given.spec->name;
    if (name == "--anim") input.settings.anim = given.value;
    if (name == "--range" && !parseTimeRange(given.value, input.range))
      return badValue(inv, "--range takes START:END in seconds, END > START, not '" + given.value + "'");
  }
  return true;
}

// A turning copy of B: B's range cleaned as a cycle, its heading edited.
ResultHandle turnB(poise_context* ctx, poise_clip* b, const TimeRange& range, const SolveOptions& solve,
                   double heading_deg, int& rc) {
  SolveOptions cycle = solve;
  cycle.cyclic = true;
  cycle.range = range;
  poise_cleanup_def cdef;
  fillCleanupDef(cycle, cdef);
  std::printf("cleaning B as a cycle, then editing its heading by %g deg per cycle\n", heading_deg);
  ResultHandle b_cycle, b_turn;
  poise_status s = poise_clip_clean(b, &cdef, receive(b_cycle));
  if (s == POISE_OK) {
    EditParameters edit;
    edit.heading_deg = heading_deg;
    poise_edit_def edef;
    fillEditDef(cycle, edit, edef);
    s = poise_result_edit(b_cycle.get(), &edef, receive(b_turn));
  }
  if (!solve.quiet) std::fprintf(stderr, "\n");
  if (s != POISE_OK) {
    rc = failWith(ctx, s);
    return nullptr;
  }
  printResult(b_turn.get());
  return b_turn;
}

int runTransition(const Invocation& inv) {
  if (inv.positionals.size() != 2) return usageError(inv, "two inputs, A and B");
  InputSettings shared;
  TransitionInput inputs[2];
  SolveOptions solve;
  TransitionSettings transition;
  RagdollSettings ragdoll;
  OutputFiles out;
  if (!readInputSettings(inv, shared) || !readTransitionInputs(inv, shared, inputs) ||
      !readSolveOptions(inv, solve) || !readTransitionSettings(inv, transition) ||
      !readRagdollSettings(inv, ragdoll) || !readOutputFiles(inv, out))
    return 2;
  if (shared.all_animations()) return usageError(inv, "--anim all is for retarget, clean, batch and info; a transition takes one animation per input");
  if (out.gltf.empty()) out.gltf = stem(inputs[0].path) + ".transition.glb";
  if (out.report.empty()) out.report = stem(out.gltf) + ".report.json";

  ContextHandle ctx = openContext(inv);
  if (!ctx) return 1;
  ClipHandle a = loadClip(ctx.get(), inputs[0].path, inputs[0].settings);
  if (!a) return 1;
  ClipHandle b = loadClip(ctx.get(), inputs[1].path, inputs[1].settings);
  if (!b) return 1;
  if (!outputsAllowed(ctx.get(), {a.get(), b.get()}, {out.report, out.gltf, out.html})) return 1;
  if (!motionOutputAllowed(out.gltf)) return 2;
  printClipSummary(a.get());
  printClipSummary(b.get());
  poise_transition_def def;
  fillTransitionDef(solve, transition, inputs[0].range, inputs[1].range, def);
  ResultHandle b_turn;
  if (transition.given_b_heading) {
    int rc = 0;
    b_turn = turnB(ctx.get(), b.get(), inputs[1].range, solve, transition.b_heading_deg, rc);
    if (!b_turn) return rc;
    def.b_result = b_turn.get();
  }
  ResultHandle result;
  const poise_status s = poise_clip_transition(a.get(), b.get(), &def, receive(result));
  return finishSolve(ctx.get(), a.get(), s, result.get(), out, ragdoll, solve.quiet);
}

}  // namespace

const Command kTransitionCommand = {
    "transition",
    "synthesize a transition from one clip's range to another's",
    "transition A [--anim X] [--range S:E] B [--anim Y] [--range S:E] [options]",
    "Synthesize a transition: targets from A's range, then --gap frames without targets, then B's\n"
    "range, started from a sigmoid blend; A and B may be one file. --anim and --range apply to\n"
    "the input they follow. Writes OUT.glb (default <A>.transition.glb) and its report (default\n"
    "<OUT>.report.json).\n",
    {&kInputOptions, &kRangeOption, &kTransitionOptions, &kSolveOptions, &kEditWeightOptions, &kValidateOption,
     &kRagdollOptions, &kReportOption, &kGltfOptions, &kExportOptions, &kHtmlOption},
    runTransition};

}  // namespace poise_cli
