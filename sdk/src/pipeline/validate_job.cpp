#include "poise/pipeline.hpp"

namespace poise {

void validateRun(Run& run, const RagdollOptions& options) {
  run.ragdoll = validateOnRagdoll(run.rig, run.solve.solution, run.solve.reference, run.solve.physics, options);
}

}  // namespace poise
