#include "formulation/synthesis_terms.hpp"

#include "formulation/editing_terms.hpp"
#include "formulation/index_lists.hpp"
#include "formulation/relative_angular_velocity.hpp"

namespace poise::formulation {

namespace {
using nlp::LinearLeastSquaresTerm;
using nlp::makeAutoDiff;
}  // namespace

void addKneeDirection(const TermSite& s, int, int) {
  const ProblemData& d = s.data;
  const ProblemLayout& at = d.layout;
  const double L = d.units.length;
  const int legs[2][3] = {{kThighL, kShinL, kFootL}, {kThighR, kShinR, kFootR}};
  for (const auto& leg : legs) {
    const RigJoint& hip = d.rig.joints[leg[0] - 1];
    const RigJoint& knee = d.rig.joints[leg[1] - 1];
    const RigJoint& ankle = d.rig.joints[leg[2] - 1];
    const double length = ((knee.rest_position - hip.rest_position).norm() +
                           (ankle.rest_position - knee.rest_position).norm()) / L;
    KneeDirection kd{hip.anchor_child / L, knee.anchor_parent / L, ankle.anchor_parent / L, Eigen::Vector3d::UnitZ(),
                     1.0 / (length * length * length)};
    for (int t = 0; t < d.frames(); ++t)
      s.nlp.addCost(makeAutoDiff<18, 1>(kd),
                    concat({range(at.p(t, leg[0]), 7), range(at.p(t, leg[1]), 7), range(at.q(t, leg[2]), 4)}),
                    s.group);
  }
}

void addFootGroundVelocity(const TermSite& s, int, int) {
  const ProblemData& d = s.data;
  const ProblemLayout& at = d.layout;
  const double L = d.units.length;
  for (int k = 0; k < d.contacts(); ++k) {
    const ContactPoint& cp = d.rig.contacts[k];
    for (int t = d.cyclic() ? 0 : 1; t < d.frames(); ++t) {
      FootGroundVelocity fv{cp.body_point / L, 1.0 / d.dt, d.options.foot_velocity_height_m / L, d.neighbourMap(t - 1)};
      s.nlp.addCost(makeAutoDiff<14, 1>(fv),
                    concat({range(at.p(t, cp.link), 7), range(at.p(at.wrap(t - 1), cp.link), 7)}), s.group);
    }
  }
}

void addGapAngularVelocity(const TermSite& s, int, int) {
  const ProblemData& d = s.data;
  for (int t = 0; t + 1 < d.frames(); ++t) {
    if (d.hasTarget(t) && d.hasTarget(t + 1)) continue;
    for (const RigJoint& joint : d.rig.joints) {
      auto relative = [&](int f) { return d.init.pose(f, joint.parent).q.conjugate() * d.init.pose(f, joint.child).q; };
      addRelativeAngularVelocity(d, s.nlp, t, joint, shortWayVelocity(relative(t + 1), relative(t), 1.0 / d.dt),
                                 s.group);
    }
  }
}

void addFootLoadSpread(const TermSite& s, int, int) {
  const ProblemData& d = s.data;
  for (int foot : {kFootL, kFootR}) {
    std::vector<int> corners;
    for (int k = 0; k < d.contacts(); ++k)
      if (d.rig.contacts[k].link == foot) corners.push_back(k);
    const int n = static_cast<int>(corners.size());
    if (n < 2) continue;
    for (int t = 0; t < d.frames(); ++t) {
      auto spread = std::make_unique<LinearLeastSquaresTerm>(n, n);
      std::vector<int> vars;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) spread->a(i, j) = (i == j ? 1.0 : 0.0) - 1.0 / n;
        vars.push_back(d.layout.contact(t, corners[i]) + kLambda);
      }
      s.nlp.addCost(std::move(spread), vars, s.group);
    }
  }
}

void addMinimumSeparationRows(const ProblemData& d, nlp::Problem& nlp) {
  const ProblemLayout& at = d.layout;
  const double L = d.units.length;
  const std::vector<MinimumSeparation> separations = minimumSeparations(d.options);
  for (size_t i = 0; i < separations.size(); ++i) {
    const MinimumSeparation& sep = separations[i];
    const double dd = sep.distance_m;
    for (int t = 0; t < d.frames(); ++t) {
      const int row = at.separationRow(static_cast<int>(i), t);
      nlp.setRowBounds(row, dd * dd / (L * L), nlp::kInf);
      nlp.addConstraint(makeAutoDiff<6, 1>(SquaredDistance{}),
                        concat({range(at.p(t, sep.a), 3), range(at.p(t, sep.b), 3)}), row);
    }
  }
}

}  // namespace poise::formulation
