#include "formulation/problem_layout.hpp"

namespace poise::formulation {

std::vector<MinimumSeparation> minimumSeparations(const SolveSettings& options) {
  std::vector<MinimumSeparation> out;
  if (options.min_foot_separation_m > 0.0) out.push_back({kFootL, kFootR, options.min_foot_separation_m});
  if (options.min_hand_hip_separation_m > 0.0) {
    out.push_back({kHandL, kPelvis, options.min_hand_hip_separation_m});
    out.push_back({kHandR, kPelvis, options.min_hand_hip_separation_m});
  }
  return out;
}

ProblemLayout::ProblemLayout(const Rig& rig, int frames, const SolveSettings& options)
    : frames_(frames), contacts_(static_cast<int>(rig.contacts.size())), cyclic_(options.physics.cyclic) {
  vars_per_frame_ = 7 * kLinkCount + 6 * kJointCount + kContactVars * contacts_;
  const bool relaxation = options.method == ComplementarityMethod::Relaxation;
  rows_per_corner_ = 6 + (relaxation ? kPairsPerCorner : 0);
  separations_ = static_cast<int>(minimumSeparations(options).size());
  // An open clip's last frame has no hemisphere rows.
  dynamics_base_ = kinematicsBase(frames_) - (cyclic_ ? 0 : kLinkCount);
  contact_base_ = dynamics_base_ + (endDynamicFrame() - firstDynamicFrame()) * 6 * kLinkCount;
  separation_base_ = contact_base_ + frames_ * contacts_ * rows_per_corner_;
}

}  // namespace poise::formulation
