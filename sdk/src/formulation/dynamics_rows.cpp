#include "formulation/dynamics_rows.hpp"

#include <utility>

#include "formulation/dynamics_terms.hpp"
#include "formulation/index_lists.hpp"

namespace poise::formulation {

namespace {
using nlp::LinearTerm;
using nlp::makeAutoDiff;

// The rows of dynamic frame t.
void addFrame(const ProblemData& d, int t, nlp::Problem& nlp) {
  const ProblemLayout& at = d.layout;
  const Units& u = d.units;
  const Eigen::Vector3d g = d.options.physics.gravity * (u.time * u.time / u.length);
  const int tm = at.wrap(t - 1), tp = at.wrap(t + 1);
  const FrameMap prev = d.neighbourMap(t - 1), next = d.neighbourMap(t + 1);
  for (int l = 0; l < kLinkCount; ++l) {
    const RigLink& link = d.rig.links[l];
    const double m = link.mass / u.mass;
    const double c = d.dt * d.dt / m;
    // Forces acting on this link: joints (+f on the child, -f on the parent) and contacts.
    std::vector<std::pair<int, double>> joints;  // joint index, sign
    for (int j = 0; j < kJointCount; ++j) {
      if (d.rig.joints[j].child == l) joints.push_back({j, 1.0});
      if (d.rig.joints[j].parent == l) joints.push_back({j, -1.0});
    }
    std::vector<int> corners;
    for (int k = 0; k < d.contacts(); ++k)
      if (d.rig.contacts[k].link == l) corners.push_back(k);

    // Newton, position form: (p+ - 2p + p-) - dt^2 g - dt^2/m (sum f) = 0.
    {
      const int n = 9 + 3 * static_cast<int>(joints.size()) + 5 * static_cast<int>(corners.size());
      auto lin = std::make_unique<LinearTerm>(3, n);
      const Eigen::Matrix3d Rm = prev.rot.toRotationMatrix(), Rp = next.rot.toRotationMatrix();
      for (int r = 0; r < 3; ++r) {
        for (int cc = 0; cc < 3; ++cc) {
          lin->a(r, cc) = Rm(r, cc);
          lin->a(r, 6 + cc) = Rp(r, cc);
        }
        lin->a(r, 3 + r) = -2.0;
        lin->b(r) = prev.shift[r] + next.shift[r] - d.dt * d.dt * g[r];
      }
      std::vector<int> vars = concat({range(at.p(tm, l), 3), range(at.p(t, l), 3), range(at.p(tp, l), 3)});
      int col = 9;
      for (auto [j, sign] : joints) {
        for (int r = 0; r < 3; ++r) lin->a(r, col + r) = -sign * c;
        const auto v = range(at.f(t, j), 3);
        vars.insert(vars.end(), v.begin(), v.end());
        col += 3;
      }
      for (int k : corners) {
        const int base = at.contact(t, k);
        lin->a(1, col + 0) = -c;                                   // lambda along +Y
        lin->a(0, col + 1) = -c;  lin->a(0, col + 2) = c;          // beta along +X, -X
        lin->a(2, col + 3) = -c;  lin->a(2, col + 4) = c;          // beta along +Z, -Z
        const auto v = range(base + kLambda, 5);
        vars.insert(vars.end(), v.begin(), v.end());
        col += 5;
      }
      nlp.addConstraint(std::move(lin), vars, at.newtonRows(t, l));
    }

    // Euler: dt (h+ - h-)/m - dt^2/m (sum tau + sum r x f) = 0, as a sum of terms on 3 rows.
    const int rows = at.eulerRows(t, l);
    AngularMomentumChange amc{link.inertia / (u.mass * u.length * u.length) / m, prev, next};
    nlp.addConstraint(makeAutoDiff<12, 3>(amc),
                      concat({range(at.q(tm, l), 4), range(at.q(t, l), 4), range(at.q(tp, l), 4)}), rows);
    if (!joints.empty()) {
      auto lin = std::make_unique<LinearTerm>(3, 3 * static_cast<int>(joints.size()));
      std::vector<int> vars;
      int col = 0;
      for (auto [j, sign] : joints) {
        for (int r = 0; r < 3; ++r) lin->a(r, col + r) = -sign * c;
        const auto v = range(at.tau(t, j), 3);
        vars.insert(vars.end(), v.begin(), v.end());
        col += 3;
        const RigJoint& joint = d.rig.joints[j];
        ForceMoment fm{(sign > 0 ? joint.anchor_child : joint.anchor_parent) / u.length, sign * c};
        nlp.addConstraint(makeAutoDiff<7, 3>(fm), concat({range(at.q(t, l), 4), range(at.f(t, j), 3)}), rows);
      }
      nlp.addConstraint(std::move(lin), vars, rows);
    }
    for (int k : corners) {
      ContactMoment cm{d.rig.contacts[k].body_point / u.length, c};
      nlp.addConstraint(makeAutoDiff<9, 3>(cm), concat({range(at.q(t, l), 4), range(at.contact(t, k) + kLambda, 5)}),
                        rows);
    }
  }
}
}  // namespace

void addDynamicsRows(const ProblemData& data, nlp::Problem& nlp) {
  for (int t = data.layout.firstDynamicFrame(); t < data.layout.endDynamicFrame(); ++t) addFrame(data, t, nlp);
}

}  // namespace poise::formulation
