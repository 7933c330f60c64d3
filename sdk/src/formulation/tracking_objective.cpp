#include "formulation/tracking_objective.hpp"

#include <cmath>

#include "formulation/index_lists.hpp"
#include "formulation/objective_terms.hpp"

namespace poise::formulation {

namespace {
using nlp::LinearLeastSquaresTerm;
using nlp::LinearTerm;
using nlp::makeAutoDiff;
}  // namespace

void addLinkPosition(const TermSite& s, int t, int l) {
  const ProblemData& d = s.data;
  if (!d.hasTarget(t)) return;
  const double m = d.rig.links[l].mass / d.units.mass;
  const LinkPose& r = d.ref.pose(t, l);
  auto pos = std::make_unique<LinearLeastSquaresTerm>(3, 3);
  for (int i = 0; i < 3; ++i) {
    pos->a(i, i) = std::sqrt(m);
    pos->b(i) = std::sqrt(m) * r.p[i] / d.units.length;
  }
  s.nlp.addCost(std::move(pos), range(d.layout.p(t, l), 3), s.group);
}

void addComPosition(const TermSite& s, int t, int) {
  const ProblemData& d = s.data;
  if (!d.hasTarget(t)) return;
  const Units& u = d.units;
  const double total = d.rig.total_mass / u.mass;
  auto com = std::make_unique<LinearLeastSquaresTerm>(3, 3 * kLinkCount);
  std::vector<int> vars;
  const Eigen::Vector3d target = d.ref.com(d.rig, t) / u.length;
  for (int l = 0; l < kLinkCount; ++l) {
    const double share = d.rig.links[l].mass / u.mass / total;
    for (int r = 0; r < 3; ++r) com->a(r, 3 * l + r) = share;
    const auto v = range(d.layout.p(t, l), 3);
    vars.insert(vars.end(), v.begin(), v.end());
  }
  for (int r = 0; r < 3; ++r) com->b(r) = target[r];
  s.nlp.addCost(std::move(com), vars, s.group);
}

void addLinkOrientation(const TermSite& s, int t, int l) {
  const ProblemData& d = s.data;
  if (!d.hasTarget(t)) return;
  const double m = d.rig.links[l].mass / d.units.mass;
  const LinkPose& r = d.ref.pose(t, l);
  // m (1 - q . q_ref): the scalar part of q q_ref*, linear in q.
  auto ori = std::make_unique<LinearTerm>(1, 4);
  const double qr[4] = {r.q.w(), r.q.x(), r.q.y(), r.q.z()};
  for (int i = 0; i < 4; ++i) ori->a(0, i) = -m * qr[i];
  ori->b(0) = m;
  s.nlp.addCost(std::move(ori), range(d.layout.q(t, l), 4), s.group);
}

void addAngularVelocity(const TermSite& s, int t, int l) {
  const ProblemData& d = s.data;
  const ProblemLayout& at = d.layout;
  if (!d.hasTarget(t) || !at.hasNextFrame(t) || !d.hasTarget(at.wrap(t + 1))) return;
  const FrameMap next = d.neighbourMap(t + 1);
  const LinkPose& r = d.ref.pose(t, l);
  const Eigen::Quaterniond qn = next.rot * d.ref.pose(at.wrap(t + 1), l).q;
  const Eigen::Vector3d target = (2.0 / d.dt) * (qn * r.q.conjugate()).vec();
  AngularVelocityTracking av{1.0 / d.dt, target, next};
  s.nlp.addCost(makeAutoDiff<8, 1>(av), concat({range(at.q(t, l), 4), range(at.q(at.wrap(t + 1), l), 4)}), s.group);
}

void addTorque(const TermSite& s, int t, int j) {
  auto sq = std::make_unique<LinearLeastSquaresTerm>(3, 3);
  for (int i = 0; i < 3; ++i) sq->a(i, i) = 1.0;
  s.nlp.addCost(std::move(sq), range(s.data.layout.tau(t, j), 3), s.group);
}

void addTorqueVariability(const TermSite& s, int t, int j) {
  const ProblemData& d = s.data;
  const ProblemLayout& at = d.layout;
  if (t == 0 && !d.cyclic()) return;
  // tau_t - map(tau_t-1): across the cycle boundary the previous torque is rotated.
  const Eigen::Matrix3d R = d.neighbourMap(t - 1).rot.toRotationMatrix();
  auto var = std::make_unique<LinearLeastSquaresTerm>(3, 6);
  for (int i = 0; i < 3; ++i) {
    var->a(i, i) = 1.0;
    for (int k = 0; k < 3; ++k) var->a(i, 3 + k) = -R(i, k);
  }
  s.nlp.addCost(std::move(var), concat({range(at.tau(t, j), 3), range(at.tau(at.wrap(t - 1), j), 3)}), s.group);
}

void addContactVariability(const TermSite& s, int t, int k) {
  const ProblemData& d = s.data;
  const ProblemLayout& at = d.layout;
  if (t == 0 && !d.cyclic()) return;
  const Eigen::Matrix3d R = d.neighbourMap(t - 1).rot.toRotationMatrix();
  // Force as a linear map of (lambda, beta_1..4): (b1 - b2, lambda, b3 - b4).
  Eigen::Matrix<double, 3, 5> F = Eigen::Matrix<double, 3, 5>::Zero();
  F(1, 0) = 1.0;
  F(0, 1) = 1.0;
  F(0, 2) = -1.0;
  F(2, 3) = 1.0;
  F(2, 4) = -1.0;
  const Eigen::Matrix<double, 3, 5> Fprev = R * F;
  auto var = std::make_unique<LinearLeastSquaresTerm>(3, 10);
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 5; ++c) {
      var->a(i, c) = F(i, c);
      var->a(i, 5 + c) = -Fprev(i, c);
    }
  s.nlp.addCost(std::move(var), concat({range(at.contact(t, k), 5), range(at.contact(at.wrap(t - 1), k), 5)}),
                s.group);
}

}  // namespace poise::formulation
