#include <cmath>

#include "pipeline/run_checks.hpp"
#include "poise/error.hpp"
#include "poise/pipeline.hpp"

namespace poise {

namespace {

// Two animations of one file share the skeleton's rest pose but not quite the rig: each
// foot's sole is measured in its own animation's stance. B's world poses fit A's rig as well
// when the difference is small; other characters are refused.
void checkSameCharacter(const Rig& a, const Rig& b, std::vector<std::string>& warnings) {
  bool same = std::abs(b.total_mass - a.total_mass) < 1e-6 && b.links.size() == a.links.size();
  double max_com_shift = 0.0, max_mass_change = 0.0;
  for (size_t l = 0; same && l < a.links.size(); ++l) {
    max_mass_change = std::max(max_mass_change, std::abs(b.links[l].mass - a.links[l].mass));
    max_com_shift = std::max(max_com_shift, (b.links[l].rest_com - a.links[l].rest_com).norm());
  }
  same = same && max_mass_change <= 0.01 * a.total_mass && max_com_shift <= 0.02 * a.height;
  if (!same)
    throw Error(ErrorCode::InvalidArgument,
                "transition: A and B have different rigs (use two animations or ranges of one file)");
  if (max_mass_change > 1e-6 || max_com_shift > 1e-4)
    warnings.push_back("transition: B's rig differs slightly from A's (link COM up to " +
                       std::to_string(max_com_shift * 1000.0) + " mm, mass up to " + std::to_string(max_mass_change) +
                       " kg); solving on A's rig");
}

}  // namespace

Run runTransition(const TransitionPart& a, const TransitionPart& b, int first_frame, const RunSource& source,
                  const TransitionOptions& options, const CleanupProgressFn& progress) {
  if (!a.rig || !b.rig) throw Error(ErrorCode::InvalidArgument, "transition: a motion without its rig");
  Run run;
  checkSameCharacter(*a.rig, *b.rig, run.warnings);
  run.kind = RunKind::Transition;
  run.source = source;
  run.rig = *a.rig;
  run.settings = options.solve;
  run.first_frame = first_frame;
  run.gap_frames = options.gap_frames;
  run.solve = transition(run.rig, a.frames, b.frames, options, pipeline::recording(progress, run.progress));
  EditSection section;
  section.kind = "transition";
  section.gap_frames = options.gap_frames;
  section.frames_a = a.frames.frames();
  section.frames_b = b.frames.frames();
  run.edit = section;
  run.ground_offset_m = source.ground_offset_m + run.solve.ground_shift_m;
  run.checks = pipeline::checkRun(run.rig, run.solve);
  return run;
}

}  // namespace poise
