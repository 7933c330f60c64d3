// The cleanup NLP in characteristic units, assembled from its term families (variables,
// kinematic, dynamics and contact rows, the objective table, separation rows), with what the
// continuation changes (penalty weight, relaxation bound, warm-start multipliers) and the map
// from a solution vector back to a physical Solution in SI units.
#pragma once
#include <vector>

#include "formulation/contact_rows.hpp"
#include "formulation/problem_data.hpp"
#include "formulation/problem_layout.hpp"
#include "formulation/units.hpp"
#include "nlp/problem.hpp"
#include "poise/scaling.hpp"
#include "poise/settings.hpp"

namespace poise::formulation {

class CleanupProblem {
 public:
  // `reference` holds exactly the frames to optimize (the targets); `offset` is used when
  // physics.cyclic.
  // `held_frames`: as for ProblemData.
  CleanupProblem(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options, const Units& units,
                 const CyclicOffset& offset, const ProblemStart& start = {},
                 const std::vector<char>& held_frames = {});

  nlp::Problem& nlp() { return nlp_; }
  const nlp::Problem& nlp() const { return nlp_; }
  const ProblemLayout& layout() const { return data_.layout; }
  const Units& units() const { return data_.units; }
  int frames() const { return data_.frames(); }

  void setPenalty(double rho);        // exact penalty weight (solver units)
  // Warm start of the next penalty step: the penalty's gradient with respect to each pair
  // variable is rho k x_partner, so raising rho by `delta` would break dual feasibility at the
  // previous optimum; adding delta k x_partner to each pair variable's lower-bound multiplier
  // keeps it (all pair variables are bounded below by 0 and the penalty is their only cost).
  void shiftPenaltyMultipliers(double delta, const std::vector<double>& x, std::vector<double>& z_lower) const;
  void setRelaxation(double alpha);   // bound on each product (solver units)
  // Largest complementarity product at x, solver units.
  double complementarityMax(const double* x) const;
  Solution solution(const double* x) const;

  // The layout's variable indices, for callers that address the problem's variables.
  int p(int t, int l) const { return layout().p(t, l); }
  int q(int t, int l) const { return layout().q(t, l); }
  int f(int t, int j) const { return layout().f(t, j); }
  int tau(int t, int j) const { return layout().tau(t, j); }
  int contact(int t, int k) const { return layout().contact(t, k); }

 private:
  ProblemData data_;
  nlp::Problem nlp_;
  Complementarity complementarity_;
};

}  // namespace poise::formulation
