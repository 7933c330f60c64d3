#include "pipeline/run_checks.hpp"
#include "poise/pipeline.hpp"

namespace poise {

namespace {

// Looks at the range for in-place motion and decides, as `options` asks, whether to clean it
// travelling.
InPlaceSection inPlaceSection(const Rig& rig, const LinkTrajectory& reference, const InPlaceOptions& options) {
  InPlaceSection s;
  s.mode = options.mode;
  s.keep_travel = options.keep_travel;
  s.detection = detectInPlace(rig, reference);
  s.applied = options.mode == InPlaceMode::Yes || (options.mode == InPlaceMode::Auto && s.detection.detected);
  if (s.applied) s.travel_velocity = s.detection.travelVelocity();
  return s;
}

}  // namespace

Run runCleanup(const Rig& rig, const LinkTrajectory& clip, const TimeRange& range, const RunSource& source,
               const SolveSettings& settings, const CleanupProgressFn& progress, const InPlaceOptions& in_place) {
  LinkTrajectory reference = framesInRange(clip, range, "cleanup");
  Run run;
  run.kind = RunKind::Cleanup;
  run.source = source;
  run.rig = rig;
  run.settings = settings;
  run.first_frame = firstFrameOf(clip, range);
  run.in_place = inPlaceSection(rig, reference, in_place);
  if (run.in_place->applied) {
    // The stance feet still, the whole body travelling; a given offset between cycles carries
    // the travel of one period (every frame optimized: frames x dt).
    const Eigen::Vector3d v = run.in_place->travel_velocity;
    reference = withTravel(reference, v);
    if (run.settings.physics.cyclic && !run.settings.offset_from_reference)
      run.settings.physics.offset.translation += v * (reference.frames() * reference.dt());
    if (!run.in_place->detection.detected)
      run.warnings.push_back("in-place cleanup as asked, though the input does not look in place: " +
                             run.in_place->detection.reason);
  } else if (in_place.mode == InPlaceMode::No && run.in_place->detection.detected) {
    run.warnings.push_back("the input looks in place (" + run.in_place->detection.reason +
                           ") but is cleaned as it is, as asked: its stance feet will slide");
  }
  run.solve = cleanup(rig, reference, run.settings, pipeline::recording(progress, run.progress));
  if (run.solve.physics.cyclic) {
    auto base = std::make_shared<EditBase>();
    base->targets = run.solve.reference;
    base->offset = run.solve.physics.offset;
    base->gravity = run.solve.physics.gravity;
    run.edit_base = base;
    run.edit_base_params = baseParameters(*base);
  }
  run.ground_offset_m = source.ground_offset_m + run.solve.ground_shift_m;
  run.checks = pipeline::checkRun(rig, run.solve);
  return run;
}

LinkTrajectory motionToExport(const Run& run) {
  const LinkTrajectory& motion = run.solve.solution.trajectory;
  if (!run.in_place || !run.in_place->removedOnExport()) return motion;
  return withTravel(motion, -run.in_place->travel_velocity);
}

}  // namespace poise
