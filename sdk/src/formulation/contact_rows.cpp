#include "formulation/contact_rows.hpp"

#include <algorithm>

#include "formulation/contact_terms.hpp"
#include "formulation/index_lists.hpp"

namespace poise::formulation {

namespace {
using nlp::kInf;
using nlp::LinearTerm;
using nlp::makeAutoDiff;

// Corner k's rows at frame t.
void addCorner(const ProblemData& d, int t, int k, nlp::Problem& nlp, Complementarity& out) {
  const ProblemLayout& at = d.layout;
  const ContactPoint& cp = d.rig.contacts[k];
  const Eigen::Vector3d b = cp.body_point / d.units.length;
  const int c = at.contact(t, k);
  // s_gap - height = 0
  {
    const int row = at.gapRow(t, k);
    nlp.addConstraint(makeAutoDiff<7, 1>(NegativeCornerHeight{b}), range(at.p(t, cp.link), 7), row);
    auto lin = std::make_unique<LinearTerm>(1, 1);
    lin->a(0, 0) = 1.0;
    nlp.addConstraint(std::move(lin), {c + kSlackGap}, row);
  }
  // s_i - gamma - d_i . v = 0, v = (x_t - x_t-1)/dt (frame 0 of an open clip: x_1 - x_0).
  {
    const int rows = at.slipRows(t, k);
    int now = t, before = t - 1;
    if (!d.cyclic() && t == 0) {
      now = std::min(1, d.frames() - 1);
      before = 0;
    }
    NegativeCornerSlip slip{b, 1.0 / d.dt, d.neighbourMap(before)};
    nlp.addConstraint(makeAutoDiff<14, 4>(slip),
                      concat({range(at.p(now, cp.link), 7), range(at.p(at.wrap(before), cp.link), 7)}), rows);
    auto lin = std::make_unique<LinearTerm>(4, 5);
    for (int i = 0; i < 4; ++i) {
      lin->a(i, 0) = -1.0;     // gamma
      lin->a(i, 1 + i) = 1.0;  // s_i
    }
    nlp.addConstraint(std::move(lin), concat({{c + kGamma}, range(c + kSlackSlip, 4)}), rows);
  }
  // s_mu - mu lambda + sum beta = 0
  {
    auto lin = std::make_unique<LinearTerm>(1, 6);
    lin->a(0, 0) = -d.options.physics.friction;
    for (int i = 0; i < 4; ++i) lin->a(0, 1 + i) = 1.0;
    lin->a(0, 5) = 1.0;
    nlp.addConstraint(std::move(lin), concat({range(c + kLambda, 5), {c + kSlackCone}}), at.coneRow(t, k));
  }
  // The complementarity pairs. Their products are measured in kReferenceUnits, whatever units
  // the solver uses, so the published rho and alpha schedules keep their meaning (and scaling
  // on/off compare the same problem).
  const Units& u = d.units;
  const double force = u.force() / kReferenceUnits.force();
  const double k_gap = force * u.length / kReferenceUnits.length;
  const double k_slip = force * u.velocity() / kReferenceUnits.velocity();
  const struct { int a, b; double k; } pairs[kPairsPerCorner] = {
      {c + kLambda, c + kSlackGap, k_gap},           {c + kBeta, c + kSlackSlip, k_slip},
      {c + kBeta + 1, c + kSlackSlip + 1, k_slip},   {c + kBeta + 2, c + kSlackSlip + 2, k_slip},
      {c + kBeta + 3, c + kSlackSlip + 3, k_slip},   {c + kGamma, c + kSlackCone, k_slip}};
  for (int i = 0; i < kPairsPerCorner; ++i) {
    const auto& pr = pairs[i];
    if (out.penalty_group >= 0) {
      out.pairs.push_back({pr.a, pr.b, pr.k, -1});
      nlp.addCost(makeAutoDiff<2, 1>(Product{}), {pr.a, pr.b}, out.penalty_group, pr.k);
    } else {
      const int row = at.productRow(t, k, i);
      out.pairs.push_back({pr.a, pr.b, pr.k, row});
      nlp.setRowBounds(row, -kInf, kInf);  // until the continuation sets alpha
      nlp.addConstraint(makeAutoDiff<2, 1>(Product{}), {pr.a, pr.b}, row);
    }
  }
}
}  // namespace

Complementarity addContactRows(const ProblemData& d, nlp::Problem& nlp) {
  Complementarity out;
  if (d.options.method == ComplementarityMethod::ExactPenalty)
    out.penalty_group = nlp.addCostGroup("complementarity", 0.0);
  for (int t = 0; t < d.frames(); ++t)
    for (int k = 0; k < d.contacts(); ++k) addCorner(d, t, k, nlp, out);
  return out;
}

}  // namespace poise::formulation
