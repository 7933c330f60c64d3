#include "formulation/cleanup_problem.hpp"

#include <algorithm>

#include "formulation/dynamics_rows.hpp"
#include "formulation/kinematic_rows.hpp"
#include "formulation/objective.hpp"
#include "formulation/synthesis_terms.hpp"
#include "formulation/variables.hpp"

namespace poise::formulation {

// The families add their terms in this order, which fixes the Jacobian's and the Hessian's
// sparsity order; the rows' places are the layout's whatever the order.
CleanupProblem::CleanupProblem(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options,
                               const Units& units, const CyclicOffset& offset, const ProblemStart& start,
                               const std::vector<char>& held_frames)
    : data_(rig, reference, options, units, offset, start, held_frames) {
  addVariables(data_, nlp_);
  nlp_.addRows(data_.layout.rowCount(), 0.0, 0.0);  // equalities unless a family bounds them otherwise
  addKinematicRows(data_, nlp_);
  addDynamicsRows(data_, nlp_);
  complementarity_ = addContactRows(data_, nlp_);
  addObjective(data_, nlp_);
  addMinimumSeparationRows(data_, nlp_);
  nlp_.finalize();
}

void CleanupProblem::setPenalty(double rho) {
  if (complementarity_.penalty_group >= 0) nlp_.setGroupWeight(complementarity_.penalty_group, rho);
}

void CleanupProblem::shiftPenaltyMultipliers(double delta, const std::vector<double>& x,
                                             std::vector<double>& z_lower) const {
  if (x.size() != z_lower.size()) return;
  for (const ComplementarityPair& p : complementarity_.pairs) {
    z_lower[p.a] += delta * p.k * x[p.b];
    z_lower[p.b] += delta * p.k * x[p.a];
  }
}

void CleanupProblem::setRelaxation(double alpha) {
  for (const ComplementarityPair& p : complementarity_.pairs)
    if (p.row >= 0) nlp_.setRowBounds(p.row, -nlp::kInf, alpha / p.k);
}

double CleanupProblem::complementarityMax(const double* x) const {
  double worst = 0.0;
  for (const ComplementarityPair& p : complementarity_.pairs) worst = std::max(worst, p.k * x[p.a] * x[p.b]);
  return worst;
}

Solution CleanupProblem::solution(const double* x) const {
  const ProblemLayout& at = data_.layout;
  const Units& u = data_.units;
  Solution s;
  s.trajectory = LinkTrajectory(frames(), data_.ref.dt());
  for (int t = 0; t < frames(); ++t) {
    for (int l = 0; l < kLinkCount; ++l) {
      LinkPose& pose = s.trajectory.pose(t, l);
      pose.p = Eigen::Vector3d(x[at.p(t, l)], x[at.p(t, l) + 1], x[at.p(t, l) + 2]) * u.length;
      pose.q = Eigen::Quaterniond(x[at.q(t, l)], x[at.q(t, l) + 1], x[at.q(t, l) + 2], x[at.q(t, l) + 3]).normalized();
    }
    for (int j = 0; j < kJointCount; ++j) {
      s.joint_force.push_back(Eigen::Vector3d(x[at.f(t, j)], x[at.f(t, j) + 1], x[at.f(t, j) + 2]) * u.force());
      s.joint_torque.push_back(Eigen::Vector3d(x[at.tau(t, j)], x[at.tau(t, j) + 1], x[at.tau(t, j) + 2]) *
                               u.torque());
    }
    for (int k = 0; k < data_.contacts(); ++k) {
      const double* c = x + at.contact(t, k);
      s.contact_force.push_back(Eigen::Vector3d(c[kBeta] - c[kBeta + 1], c[kLambda], c[kBeta + 2] - c[kBeta + 3]) *
                                u.force());
    }
  }
  return s;
}

}  // namespace poise::formulation
