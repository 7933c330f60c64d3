// The angular velocity of a link relative to its parent over frames t, t+1, against a target:
// a cost of the editing objective and of a transition's gap.
#pragma once
#include "formulation/editing_terms.hpp"
#include "formulation/index_lists.hpp"
#include "formulation/problem_data.hpp"
#include "nlp/problem.hpp"

namespace poise::formulation {

// The short-way angular velocity of a relative rotation change a1 a0*, scaled by 2/dt.
inline Eigen::Vector3d shortWayVelocity(const Eigen::Quaterniond& a1, const Eigen::Quaterniond& a0, double inv_dt) {
  Eigen::Quaterniond d = a1 * a0.conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  return 2.0 * inv_dt * d.vec();
}

// |w_rel - target|^2 for `joint` over frames t, t+1 (wrapped), w_rel its child's angular
// velocity relative to its parent.
inline void addRelativeAngularVelocity(const ProblemData& d, nlp::Problem& nlp, int t, const RigJoint& joint,
                                       const Eigen::Vector3d& target, int group) {
  const ProblemLayout& at = d.layout;
  const int tn = at.wrap(t + 1);
  RelativeAngularVelocity rv{1.0 / d.dt, target};
  nlp.addCost(nlp::makeAutoDiff<16, 1>(rv),
              concat({range(at.q(t, joint.child), 4), range(at.q(t, joint.parent), 4), range(at.q(tn, joint.child), 4),
                      range(at.q(tn, joint.parent), 4)}),
              group);
}

}  // namespace poise::formulation
