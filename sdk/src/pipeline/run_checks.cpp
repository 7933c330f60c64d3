#include "pipeline/run_checks.hpp"

namespace poise::pipeline {

RunChecks checkRun(const Rig& rig, const CleanupResult& solve) {
  RunChecks c;
  c.residuals = checkResiduals(rig, solve.solution, solve.physics);
  c.input_hand_of_god = handOfGod(rig, solve.reference, solve.physics);
  c.output_hand_of_god = handOfGod(rig, solve.solution.trajectory, solve.physics);
  c.deviation = deviationFrom(rig, solve.solution.trajectory, solve.reference);
  c.feet = footMetrics(rig, solve.solution, solve.physics);
  return c;
}

CleanupProgressFn recording(const CleanupProgressFn& progress, std::vector<CleanupProgress>& history) {
  return [&history, progress](const CleanupProgress& p) {
    history.push_back(p);
    return progress ? progress(p) : true;
  };
}

}  // namespace poise::pipeline
