#include "formulation/cleanup_problem.hpp"

#include <algorithm>
#include <cmath>

#include "formulation/contact_terms.hpp"
#include "formulation/dynamics_terms.hpp"
#include "formulation/editing_terms.hpp"
#include "formulation/kinematic_terms.hpp"
#include "formulation/objective_terms.hpp"
#include "poise/error.hpp"

namespace poise::formulation {

namespace {
using nlp::kInf;
using nlp::LinearLeastSquaresTerm;
using nlp::LinearTerm;
using nlp::makeAutoDiff;

std::vector<int> range(int first, int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = first + i;
  return v;
}
std::vector<int> concat(std::initializer_list<std::vector<int>> parts) {
  std::vector<int> v;
  for (const auto& p : parts) v.insert(v.end(), p.begin(), p.end());
  return v;
}
constexpr double kMaxSlipSpeed = 20.0;  // m/s
}  // namespace

CleanupProblem::CleanupProblem(const Rig& rig, const LinkTrajectory& reference, const CleanupOptions& options,
                               const Units& units, const CyclicOffset& offset, const ProblemStart& start)
    : rig_(rig), ref_(reference), options_(options), units_(units), offset_(offset) {
  frames_ = reference.frames();
  init_ = start.solution ? start.solution->trajectory : reference;
  start_ = start.solution;
  target_offset_ = start.target_offset;
  if (!options.target_frames.empty() && options.target_frames.size() != static_cast<size_t>(frames_))
    throw Error(ErrorCode::InvalidArgument, "cleanup: target_frames must have one entry per frame");
  if (init_.frames() != frames_)
    throw Error(ErrorCode::InvalidArgument, "cleanup: the start motion has " + std::to_string(init_.frames()) +
                                                " frames, the targets " + std::to_string(frames_));
  if (start_ && (start_->joint_force.size() != static_cast<size_t>(frames_ * kJointCount) ||
                 start_->contact_force.size() != static_cast<size_t>(frames_ * rig.contacts.size())))
    start_ = nullptr;  // a motion without forces: start them at zero
  contacts_ = static_cast<int>(rig.contacts.size());
  const int min_frames = options.physics.cyclic ? 2 : 3;
  if (frames_ < min_frames)
    throw Error(ErrorCode::InvalidArgument, "cleanup needs at least " + std::to_string(min_frames) +
                                                " frames (the clip has " + std::to_string(frames_) + ")");
  vars_per_frame_ = 7 * kLinkCount + 6 * kJointCount + kContactVars * contacts_;
  dt_ = reference.dt() / units.time;
  addVariables();
  addKinematics();
  const bool cyclic = options.physics.cyclic;
  for (int t = cyclic ? 0 : 1; t < (cyclic ? frames_ : frames_ - 1); ++t) addDynamics(t);
  for (int t = 0; t < frames_; ++t) addContacts(t);
  addObjective();
  addSynthesisTerms();
  nlp_.finalize();
}

FrameMap CleanupProblem::mapFor(int t) const {
  FrameMap m;
  if (t >= 0 && t < frames_) return m;
  const Eigen::Quaterniond r = offset_.rotation();
  const Eigen::Vector3d d = offset_.translation / units_.length;
  if (t >= frames_) {  // frame T = H(frame 0)
    m.rot = r;
    m.shift = d;
  } else {             // frame -1 = H^-1(frame T-1)
    m.rot = r.conjugate();
    m.shift = -(r.conjugate() * d);
  }
  return m;
}

void CleanupProblem::addVariables() {
  const double L = units_.length;
  for (int t = 0; t < frames_; ++t) {
    nlp_.addVariables(vars_per_frame_, 0.0);
    const double limit_m = hasTarget(t) ? options_.position_limit_m : options_.free_position_limit_m;
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& r = init_.pose(t, l);
      for (int i = 0; i < 3; ++i) {
        const double v = r.p[i] / L, box = limit_m / L;
        nlp_.setInitial(p(t, l) + i, v);
        nlp_.setBounds(p(t, l) + i, v - box, v + box);
      }
      const double qc[4] = {r.q.w(), r.q.x(), r.q.y(), r.q.z()};
      for (int i = 0; i < 4; ++i) {
        nlp_.setInitial(q(t, l) + i, qc[i]);
        nlp_.setBounds(q(t, l) + i, -1.5, 1.5);
      }
    }
    for (int k = 0; k < contacts_; ++k) {
      const int c = contact(t, k);
      for (int i = 0; i < kContactVars; ++i) nlp_.setBounds(c + i, 0.0, kInf);
      // Slip speeds are physical velocities: a generous cap keeps the feasible set compact.
      const double v_max = kMaxSlipSpeed / units_.velocity();
      nlp_.setBounds(c + kGamma, 0.0, v_max);
      for (int i = 0; i < 4; ++i) nlp_.setBounds(c + kSlackSlip + i, 0.0, 3.0 * v_max);
      // Slacks start consistent with the reference; forces start at zero.
      const ContactPoint& cp = rig_.contacts[k];
      auto corner = [&](int frame) {
        const LinkPose& pose = init_.pose(frame, cp.link);
        return Eigen::Vector3d((pose.p + pose.q * cp.body_point) / L);
      };
      const Eigen::Vector3d x = corner(t);
      // The slip velocity as its constraint defines it (addContacts).
      Eigen::Vector3d v;
      if (t > 0) {
        v = (corner(t) - corner(t - 1)) / dt_;
      } else if (options_.physics.cyclic) {
        const FrameMap m = mapFor(-1);
        v = (corner(0) - (m.rot * corner(frames_ - 1) + m.shift)) / dt_;
      } else {
        v = (corner(std::min(1, frames_ - 1)) - corner(0)) / dt_;
      }
      double gamma = 0.0;
      for (const auto& d : kTangent) gamma = std::max(gamma, -d.dot(v));
      nlp_.setInitial(c + kSlackGap, std::max(x.y(), 0.0));
      nlp_.setInitial(c + kGamma, gamma);
      for (int i = 0; i < 4; ++i) nlp_.setInitial(c + kSlackSlip + i, gamma + kTangent[i].dot(v));
      nlp_.setInitial(c + kSlackCone, 0.0);
      if (start_) {  // the start's ground force split into normal and pyramid components
        const Eigen::Vector3d F = start_->contactForce(t, k, contacts_) / units_.force();
        const double lambda = std::max(F.y(), 0.0);
        const double beta[4] = {std::max(F.x(), 0.0), std::max(-F.x(), 0.0), std::max(F.z(), 0.0),
                                std::max(-F.z(), 0.0)};
        nlp_.setInitial(c + kLambda, lambda);
        double sum = 0.0;
        for (int i = 0; i < 4; ++i) {
          nlp_.setInitial(c + kBeta + i, beta[i]);
          sum += beta[i];
        }
        nlp_.setInitial(c + kSlackCone, std::max(options_.physics.friction * lambda - sum, 0.0));
      }
    }
    if (start_) {
      for (int j = 0; j < kJointCount; ++j)
        for (int i = 0; i < 3; ++i) {
          nlp_.setInitial(f(t, j) + i, start_->jointForce(t, j)[i] / units_.force());
          nlp_.setInitial(tau(t, j) + i, start_->jointTorque(t, j)[i] / units_.torque());
        }
    }
  }
}

void CleanupProblem::addKinematics() {
  const double L = units_.length;
  const bool cyclic = options_.physics.cyclic;
  for (int t = 0; t < frames_; ++t) {
    const double limit_deg = hasTarget(t) ? options_.orientation_limit_deg : options_.free_orientation_limit_deg;
    const double cos_limit = std::cos(0.5 * std::min(limit_deg, 179.0) * M_PI / 180.0);
    for (int l = 0; l < kLinkCount; ++l) {
      nlp_.addConstraint(makeAutoDiff<4, 1>(UnitQuaternion{}), range(q(t, l), 4), nlp_.addRows(1, 0.0, 0.0));
      if (t + 1 < frames_ || cyclic) {
        SameHemisphere h{mapFor(t + 1)};
        nlp_.addConstraint(makeAutoDiff<8, 1>(h), concat({range(q(t, l), 4), range(q(wrap(t + 1), l), 4)}),
                           nlp_.addRows(1, 0.0, kInf));
      }
    }
    // The root's orientation and each joint's stay within the limit of their initial values.
    nlp_.addConstraint(makeAutoDiff<4, 1>(OrientationNear{init_.pose(t, kPelvis).q}), range(q(t, kPelvis), 4),
                       nlp_.addRows(1, cos_limit, kInf));
    for (int j = 0; j < kJointCount; ++j) {
      const RigJoint& joint = rig_.joints[j];
      const Eigen::Quaterniond r0 = init_.pose(t, joint.parent).q.conjugate() * init_.pose(t, joint.child).q;
      nlp_.addConstraint(makeAutoDiff<8, 1>(JointOrientationLimit{r0.normalized()}),
                         concat({range(q(t, joint.child), 4), range(q(t, joint.parent), 4)}),
                         nlp_.addRows(1, cos_limit, kInf));
      JointAlignment align{joint.anchor_child / L, joint.anchor_parent / L};
      nlp_.addConstraint(makeAutoDiff<14, 3>(align),
                         concat({range(p(t, joint.child), 7), range(p(t, joint.parent), 7)}),
                         nlp_.addRows(3, 0.0, 0.0));
    }
  }
}

void CleanupProblem::addDynamics(int t) {
  const Units& u = units_;
  const Eigen::Vector3d g = options_.physics.gravity * (u.time * u.time / u.length);
  const int tm = wrap(t - 1), tp = wrap(t + 1);
  const FrameMap prev = mapFor(t - 1), next = mapFor(t + 1);
  for (int l = 0; l < kLinkCount; ++l) {
    const RigLink& link = rig_.links[l];
    const double m = link.mass / u.mass;
    const double c = dt_ * dt_ / m;
    // Forces acting on this link: joints (+f on the child, -f on the parent) and contacts.
    std::vector<std::pair<int, double>> joints;  // joint index, sign
    for (int j = 0; j < kJointCount; ++j) {
      if (rig_.joints[j].child == l) joints.push_back({j, 1.0});
      if (rig_.joints[j].parent == l) joints.push_back({j, -1.0});
    }
    std::vector<int> corners;
    for (int k = 0; k < contacts_; ++k)
      if (rig_.contacts[k].link == l) corners.push_back(k);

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
        lin->b(r) = prev.shift[r] + next.shift[r] - dt_ * dt_ * g[r];
      }
      std::vector<int> vars = concat({range(p(tm, l), 3), range(p(t, l), 3), range(p(tp, l), 3)});
      int col = 9;
      for (auto [j, sign] : joints) {
        for (int r = 0; r < 3; ++r) lin->a(r, col + r) = -sign * c;
        const auto v = range(f(t, j), 3);
        vars.insert(vars.end(), v.begin(), v.end());
        col += 3;
      }
      for (int k : corners) {
        const int base = contact(t, k);
        lin->a(1, col + 0) = -c;                                   // lambda along +Y
        lin->a(0, col + 1) = -c;  lin->a(0, col + 2) = c;          // beta along +X, -X
        lin->a(2, col + 3) = -c;  lin->a(2, col + 4) = c;          // beta along +Z, -Z
        const auto v = range(base + kLambda, 5);
        vars.insert(vars.end(), v.begin(), v.end());
        col += 5;
      }
      nlp_.addConstraint(std::move(lin), vars, nlp_.addRows(3, 0.0, 0.0));
    }

    // Euler: dt (h+ - h-)/m - dt^2/m (sum tau + sum r x f) = 0, as a sum of terms on 3 rows.
    const int rows = nlp_.addRows(3, 0.0, 0.0);
    AngularMomentumChange amc{link.inertia / (u.mass * u.length * u.length) / m, prev, next};
    nlp_.addConstraint(makeAutoDiff<12, 3>(amc), concat({range(q(tm, l), 4), range(q(t, l), 4), range(q(tp, l), 4)}),
                       rows);
    if (!joints.empty()) {
      auto lin = std::make_unique<LinearTerm>(3, 3 * static_cast<int>(joints.size()));
      std::vector<int> vars;
      int col = 0;
      for (auto [j, sign] : joints) {
        for (int r = 0; r < 3; ++r) lin->a(r, col + r) = -sign * c;
        const auto v = range(tau(t, j), 3);
        vars.insert(vars.end(), v.begin(), v.end());
        col += 3;
        const RigJoint& joint = rig_.joints[j];
        ForceMoment fm{(sign > 0 ? joint.anchor_child : joint.anchor_parent) / u.length, sign * c};
        nlp_.addConstraint(makeAutoDiff<7, 3>(fm), concat({range(q(t, l), 4), range(f(t, j), 3)}), rows);
      }
      nlp_.addConstraint(std::move(lin), vars, rows);
    }
    for (int k : corners) {
      ContactMoment cm{rig_.contacts[k].body_point / u.length, c};
      nlp_.addConstraint(makeAutoDiff<9, 3>(cm), concat({range(q(t, l), 4), range(contact(t, k) + kLambda, 5)}), rows);
    }
  }
}

void CleanupProblem::addContacts(int t) {
  const bool cyclic = options_.physics.cyclic;
  const double mu = options_.physics.friction;
  const bool penalty = options_.method == ComplementarityMethod::ExactPenalty;
  if (penalty && penalty_group_ < 0) penalty_group_ = nlp_.addCostGroup("complementarity", 0.0);
  for (int k = 0; k < contacts_; ++k) {
    const ContactPoint& cp = rig_.contacts[k];
    const Eigen::Vector3d b = cp.body_point / units_.length;
    const int c = contact(t, k);
    // s_gap - height = 0
    {
      const int row = nlp_.addRows(1, 0.0, 0.0);
      nlp_.addConstraint(makeAutoDiff<7, 1>(NegativeCornerHeight{b}), range(p(t, cp.link), 7), row);
      auto lin = std::make_unique<LinearTerm>(1, 1);
      lin->a(0, 0) = 1.0;
      nlp_.addConstraint(std::move(lin), {c + kSlackGap}, row);
    }
    // s_i - gamma - d_i . v = 0, v = (x_t - x_t-1)/dt (frame 0 of an open clip: x_1 - x_0).
    {
      const int rows = nlp_.addRows(4, 0.0, 0.0);
      int now = t, before = t - 1;
      if (!cyclic && t == 0) {
        now = std::min(1, frames_ - 1);
        before = 0;
      }
      NegativeCornerSlip slip{b, 1.0 / dt_, mapFor(before)};
      nlp_.addConstraint(makeAutoDiff<14, 4>(slip), concat({range(p(now, cp.link), 7), range(p(wrap(before), cp.link), 7)}),
                         rows);
      auto lin = std::make_unique<LinearTerm>(4, 5);
      for (int i = 0; i < 4; ++i) {
        lin->a(i, 0) = -1.0;    // gamma
        lin->a(i, 1 + i) = 1.0; // s_i
      }
      nlp_.addConstraint(std::move(lin), concat({{c + kGamma}, range(c + kSlackSlip, 4)}), rows);
    }
    // s_mu - mu lambda + sum beta = 0
    {
      auto lin = std::make_unique<LinearTerm>(1, 6);
      lin->a(0, 0) = -mu;
      for (int i = 0; i < 4; ++i) lin->a(0, 1 + i) = 1.0;
      lin->a(0, 5) = 1.0;
      nlp_.addConstraint(std::move(lin), concat({range(c + kLambda, 5), {c + kSlackCone}}), nlp_.addRows(1, 0.0, 0.0));
    }
    // The complementarity pairs. Their products are measured in the chapter's reference
    // units, whatever units the solver uses, so the published rho and alpha schedules keep
    // their meaning (and scaling on/off compare the same problem).
    const Units& u = units_;
    const double force = u.force() / kReferenceUnits.force();
    const double k_gap = force * u.length / kReferenceUnits.length;
    const double k_slip = force * u.velocity() / kReferenceUnits.velocity();
    const struct { int a, b; double k; } pairs[6] = {
        {c + kLambda, c + kSlackGap, k_gap},           {c + kBeta, c + kSlackSlip, k_slip},
        {c + kBeta + 1, c + kSlackSlip + 1, k_slip},   {c + kBeta + 2, c + kSlackSlip + 2, k_slip},
        {c + kBeta + 3, c + kSlackSlip + 3, k_slip},   {c + kGamma, c + kSlackCone, k_slip}};
    for (const auto& pr : pairs) {
      complementarity_pairs_.push_back({pr.a, pr.b, pr.k, -1});
      if (penalty) {
        nlp_.addCost(makeAutoDiff<2, 1>(Product{}), {pr.a, pr.b}, penalty_group_, pr.k);
      } else {
        const int row = nlp_.addRows(1, -kInf, kInf);
        complementarity_pairs_.back().row = row;
        nlp_.addConstraint(makeAutoDiff<2, 1>(Product{}), {pr.a, pr.b}, row);
      }
    }
  }
}

void CleanupProblem::addObjective() {
  const Units& u = units_;
  const ObjectiveWeights& w = options_.weights;
  const bool cyclic = options_.physics.cyclic;
  // Weights are given for SI quantities; these factors keep the objective's value in SI.
  const int g_pos = nlp_.addCostGroup("link_position", w.link_position * u.mass * u.length * u.length);
  const int g_com = nlp_.addCostGroup("com_position", w.com_position * u.length * u.length);
  const int g_ori = nlp_.addCostGroup("link_orientation", w.link_orientation * u.mass);
  const int g_ang = nlp_.addCostGroup("angular_velocity", w.angular_velocity / (u.time * u.time));
  const int g_tau = nlp_.addCostGroup("torque", w.torque * u.torque() * u.torque());
  const int g_cvar = nlp_.addCostGroup("contact_variability", w.contact_variability * u.force() * u.force());
  const int g_tvar = nlp_.addCostGroup("torque_variability", w.torque_variability * u.torque() * u.torque());
  const double total = rig_.total_mass / u.mass;

  if (options_.editing_objectives) addEditingObjective(g_pos, g_com, g_ori, g_ang);
  for (int t = 0; t < frames_; ++t) {
    // COM of the whole body.
    if (!options_.editing_objectives && hasTarget(t)) {
      auto com = std::make_unique<LinearLeastSquaresTerm>(3, 3 * kLinkCount);
      std::vector<int> vars;
      const Eigen::Vector3d target = ref_.com(rig_, t) / u.length;
      for (int l = 0; l < kLinkCount; ++l) {
        const double share = rig_.links[l].mass / u.mass / total;
        for (int r = 0; r < 3; ++r) com->a(r, 3 * l + r) = share;
        const auto v = range(p(t, l), 3);
        vars.insert(vars.end(), v.begin(), v.end());
      }
      for (int r = 0; r < 3; ++r) com->b(r) = target[r];
      nlp_.addCost(std::move(com), vars, g_com);
    }
    for (int l = 0; l < kLinkCount && !options_.editing_objectives && hasTarget(t); ++l) {
      const double m = rig_.links[l].mass / u.mass;
      const LinkPose& r = ref_.pose(t, l);
      auto pos = std::make_unique<LinearLeastSquaresTerm>(3, 3);
      for (int i = 0; i < 3; ++i) {
        pos->a(i, i) = std::sqrt(m);
        pos->b(i) = std::sqrt(m) * r.p[i] / u.length;
      }
      nlp_.addCost(std::move(pos), range(p(t, l), 3), g_pos);
      // m (1 - q . q_ref): the scalar part of q q_ref*, linear in q.
      auto ori = std::make_unique<LinearTerm>(1, 4);
      const double qr[4] = {r.q.w(), r.q.x(), r.q.y(), r.q.z()};
      for (int i = 0; i < 4; ++i) ori->a(0, i) = -m * qr[i];
      ori->b(0) = m;
      nlp_.addCost(std::move(ori), range(q(t, l), 4), g_ori);
      if ((t + 1 < frames_ || cyclic) && hasTarget(wrap(t + 1))) {
        const FrameMap next = mapFor(t + 1);
        const Eigen::Quaterniond qn = next.rot * ref_.pose(wrap(t + 1), l).q;
        const Eigen::Vector3d target = (2.0 / dt_) * (qn * r.q.conjugate()).vec();
        AngularVelocityTracking av{1.0 / dt_, target, next};
        nlp_.addCost(makeAutoDiff<8, 1>(av), concat({range(q(t, l), 4), range(q(wrap(t + 1), l), 4)}), g_ang);
      }
    }
    for (int j = 0; j < kJointCount; ++j) {
      auto sq = std::make_unique<LinearLeastSquaresTerm>(3, 3);
      for (int i = 0; i < 3; ++i) sq->a(i, i) = 1.0;
      nlp_.addCost(std::move(sq), range(tau(t, j), 3), g_tau);
      if (t > 0 || cyclic) {
        // tau_t - map(tau_t-1): across the cycle boundary the previous torque is rotated.
        const Eigen::Matrix3d R = mapFor(t - 1).rot.toRotationMatrix();
        auto var = std::make_unique<LinearLeastSquaresTerm>(3, 6);
        for (int i = 0; i < 3; ++i) {
          var->a(i, i) = 1.0;
          for (int k = 0; k < 3; ++k) var->a(i, 3 + k) = -R(i, k);
        }
        nlp_.addCost(std::move(var), concat({range(tau(t, j), 3), range(tau(wrap(t - 1), j), 3)}), g_tvar);
      }
    }
    if (t > 0 || cyclic) {
      const Eigen::Matrix3d R = mapFor(t - 1).rot.toRotationMatrix();
      for (int k = 0; k < contacts_; ++k) {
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
        nlp_.addCost(std::move(var), concat({range(contact(t, k), 5), range(contact(wrap(t - 1), k), 5)}), g_cvar);
      }
    }
  }
}

std::vector<Eigen::Quaterniond> headingFrames(const Rig& rig, const LinkTrajectory& motion, bool cyclic,
                                              const CyclicOffset& offset) {
  const int T = motion.frames();
  std::vector<Eigen::Quaterniond> out(T, Eigen::Quaterniond::Identity());
  if (T == 0) return out;
  std::vector<Eigen::Vector3d> c(T);
  for (int t = 0; t < T; ++t) c[t] = motion.com(rig, t);
  const Eigen::Quaterniond r = offset.rotation();
  auto comAt = [&](int t) -> Eigen::Vector3d {
    if (!cyclic) return c[std::clamp(t, 0, T - 1)];
    int n = 0;
    while (t >= T) { t -= T; ++n; }
    while (t < 0) { t += T; --n; }
    Eigen::Vector3d x = c[t];
    for (; n > 0; --n) x = r * x + offset.translation;
    for (; n < 0; ++n) x = r.conjugate() * (x - offset.translation);
    return x;
  };
  const int k = std::max(1, std::min(5, T / 4));
  for (int t = 0; t < T; ++t) {
    const int a = cyclic ? t - k : std::max(t - k, 0), b = cyclic ? t + k : std::min(t + k, T - 1);
    Eigen::Vector3d v = comAt(b) - comAt(a);
    v.y() = 0.0;
    const double speed = b > a ? v.norm() / ((b - a) * motion.dt()) : 0.0;
    const Eigen::Vector3d facing = motion.pose(t, kPelvis).q * Eigen::Vector3d::UnitZ();
    const double yaw_f = std::atan2(facing.x(), facing.z());
    double yaw = yaw_f;
    if (speed > 1e-6) {
      const double yaw_v = std::atan2(v.x(), v.z());
      const double blend = std::clamp(speed / 0.3, 0.0, 1.0);
      yaw = yaw_f + blend * std::remainder(yaw_v - yaw_f, 2.0 * M_PI);
    }
    out[t] = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
  }
  return out;
}

namespace {
// The short-way angular velocity of a relative rotation change a1 a0*, scaled by 2/dt.
Eigen::Vector3d shortWayVelocity(const Eigen::Quaterniond& a1, const Eigen::Quaterniond& a0, double inv_dt) {
  Eigen::Quaterniond d = a1 * a0.conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  return 2.0 * inv_dt * d.vec();
}
}  // namespace

void CleanupProblem::addEditingObjective(int g_pos, int g_com, int g_ori, int g_ang) {
  const Units& u = units_;
  const ObjectiveWeights& w = options_.weights;
  const bool cyclic = options_.physics.cyclic;
  const double L = u.length;
  const std::vector<Eigen::Quaterniond> Y = headingFrames(rig_, init_, cyclic, offset_);
  const std::vector<Eigen::Quaterniond> Yr = headingFrames(rig_, ref_, cyclic, target_offset_);
  const double total = rig_.total_mass;
  const Eigen::Vector3d g = options_.physics.gravity;
  if (!(std::abs(g.y()) > 0.1 * g.norm()))
    throw Error(ErrorCode::InvalidArgument, "editing objectives need gravity with a vertical component");
  const int g_feet = nlp_.addCostGroup("com_over_feet", w.com_over_feet * L * L);
  const Eigen::Quaterniond rot = offset_.rotation(), rot_ref = target_offset_.rotation();
  // Target frame t+1 for angular velocities: across the cycle boundary, frame 0 mapped by the
  // targets' own offset.
  auto refNext = [&](int t, int l) {
    return t + 1 < frames_ ? ref_.pose(t + 1, l).q : rot_ref * ref_.pose(0, l).q;
  };
  auto refHeadingNext = [&](int t) { return t + 1 < frames_ ? Yr[t + 1] : rot_ref * Yr[0]; };
  auto headingNext = [&](int t) { return t + 1 < frames_ ? Y[t + 1] : rot * Y[0]; };

  int first_target = 0, target_count = 0;
  while (first_target < frames_ && !hasTarget(first_target)) ++first_target;
  for (int t = 0; t < frames_; ++t) target_count += hasTarget(t) ? 1 : 0;
  const double anchor_scale = std::sqrt(static_cast<double>(target_count));
  for (int t = 0; t < frames_; ++t) {
    if (!hasTarget(t)) continue;
    std::vector<int> vars;
    for (int l = 0; l < kLinkCount; ++l) {
      const auto v = range(p(t, l), 3);
      vars.insert(vars.end(), v.begin(), v.end());
    }
    const Eigen::Vector3d cbar = ref_.com(rig_, t);
    // Link COMs relative to the whole-body COM, in the heading frame.
    {
      auto pos = std::make_unique<LinearLeastSquaresTerm>(3 * kLinkCount, 3 * kLinkCount);
      for (int l = 0; l < kLinkCount; ++l) {
        const double sq = std::sqrt(rig_.links[l].mass / u.mass);
        const Eigen::Vector3d target = Y[t] * (Yr[t].conjugate() * (ref_.pose(t, l).p - cbar)) / L;
        for (int i = 0; i < 3; ++i) {
          const int row = 3 * l + i;
          pos->a(row, 3 * l + i) += sq;
          for (int k = 0; k < kLinkCount; ++k) pos->a(row, 3 * k + i) -= sq * rig_.links[k].mass / total;
          pos->b(row) = sq * target[i];
        }
      }
      nlp_.addCost(std::move(pos), vars, g_pos);
    }
    // COM height; at the first frame with a target also its horizontal position, held at the
    // start's: the relative terms leave the motion free to slide as a whole otherwise. That
    // anchor weighs as much as the COM term over every target frame: at one frame's weight a
    // cycle whose offset turns a little (the jog's 1.7 deg) drifted sideways 0.10 m per
    // 3-frame increment of its length, a shift that cost less than it saved (docs/editing.md).
    {
      const bool anchor = t == first_target;
      auto com = std::make_unique<LinearLeastSquaresTerm>(anchor ? 3 : 1, 3 * kLinkCount);
      const Eigen::Vector3d c0 = init_.com(rig_, t) / L;
      for (int k = 0; k < kLinkCount; ++k) {
        com->a(0, 3 * k + 1) = rig_.links[k].mass / total;
        if (anchor) {
          com->a(1, 3 * k + 0) = anchor_scale * rig_.links[k].mass / total;
          com->a(2, 3 * k + 2) = anchor_scale * rig_.links[k].mass / total;
        }
      }
      com->b(0) = cbar.y() / L;
      if (anchor) {
        com->b(1) = anchor_scale * c0.x();
        com->b(2) = anchor_scale * c0.z();
      }
      nlp_.addCost(std::move(com), vars, g_com);
    }
    // COM projected along gravity onto the ground, relative to the midpoint of the feet, in the
    // heading frame; the target's gravity is vertical.
    {
      const Eigen::Matrix3d Rt = Y[t].conjugate().toRotationMatrix();
      Eigen::Matrix3d proj = Eigen::Matrix3d::Identity();
      proj.col(1) -= g / g.y();  // c - (c_y / g_y) g
      proj.row(1).setZero();
      auto feet = std::make_unique<LinearLeastSquaresTerm>(2, 3 * kLinkCount);
      for (int k = 0; k < kLinkCount; ++k) {
        Eigen::Matrix3d C = rig_.links[k].mass / total * proj;
        if (k == kFootL || k == kFootR) C -= 0.5 * Eigen::Vector3d(1, 0, 1).asDiagonal().toDenseMatrix();
        const Eigen::Matrix3d M = Rt * C;
        for (int c = 0; c < 3; ++c) {
          feet->a(0, 3 * k + c) = M(0, c);
          feet->a(1, 3 * k + c) = M(2, c);
        }
      }
      Eigen::Vector3d d = cbar - 0.5 * (ref_.pose(t, kFootL).p + ref_.pose(t, kFootR).p);
      d.y() = 0.0;
      const Eigen::Vector3d target = Yr[t].conjugate() * d / L;
      feet->b(0) = target.x();
      feet->b(1) = target.z();
      nlp_.addCost(std::move(feet), vars, g_feet);
    }
    // Orientations: the pelvis in the heading frame, every other link relative to its parent.
    {
      const double m = rig_.links[kPelvis].mass / u.mass;
      const Eigen::Quaterniond qt = Y[t] * Yr[t].conjugate() * ref_.pose(t, kPelvis).q;
      auto ori = std::make_unique<LinearTerm>(1, 4);
      const double qr[4] = {qt.w(), qt.x(), qt.y(), qt.z()};
      for (int i = 0; i < 4; ++i) ori->a(0, i) = -m * qr[i];
      ori->b(0) = m;
      nlp_.addCost(std::move(ori), range(q(t, kPelvis), 4), g_ori);
    }
    for (int j = 0; j < kJointCount; ++j) {
      const RigJoint& joint = rig_.joints[j];
      const Eigen::Quaterniond r = ref_.pose(t, joint.parent).q.conjugate() * ref_.pose(t, joint.child).q;
      RelativeOrientation ro{rig_.links[joint.child].mass / u.mass, r.normalized()};
      nlp_.addCost(makeAutoDiff<8, 1>(ro), concat({range(q(t, joint.child), 4), range(q(t, joint.parent), 4)}), g_ori);
    }
    // Angular velocities over [t, t+1], relative like the orientations.
    if ((t + 1 < frames_ || cyclic) && hasTarget(wrap(t + 1))) {
      const double inv_dt = 1.0 / dt_;
      {
        const Eigen::Quaterniond s0 = Yr[t].conjugate() * ref_.pose(t, kPelvis).q;
        const Eigen::Quaterniond s1 = refHeadingNext(t).conjugate() * refNext(t, kPelvis);
        HeadingAngularVelocity hv{inv_dt, shortWayVelocity(s1, s0, inv_dt), Y[t], headingNext(t), mapFor(t + 1)};
        nlp_.addCost(makeAutoDiff<8, 1>(hv), concat({range(q(t, kPelvis), 4), range(q(wrap(t + 1), kPelvis), 4)}),
                     g_ang);
      }
      for (int j = 0; j < kJointCount; ++j) {
        const RigJoint& joint = rig_.joints[j];
        const Eigen::Quaterniond r0 = ref_.pose(t, joint.parent).q.conjugate() * ref_.pose(t, joint.child).q;
        const Eigen::Quaterniond r1 = refNext(t, joint.parent).conjugate() * refNext(t, joint.child);
        addRelativeAngularVelocity(t, joint, shortWayVelocity(r1, r0, inv_dt), g_ang);
      }
    }
  }
}

void CleanupProblem::addRelativeAngularVelocity(int t, const RigJoint& joint, const Eigen::Vector3d& target,
                                                int group) {
  const int tn = wrap(t + 1);
  RelativeAngularVelocity rv{1.0 / dt_, target};
  nlp_.addCost(makeAutoDiff<16, 1>(rv),
               concat({range(q(t, joint.child), 4), range(q(t, joint.parent), 4), range(q(tn, joint.child), 4),
                       range(q(tn, joint.parent), 4)}),
               group);
}

void CleanupProblem::addSynthesisTerms() {
  const Units& u = units_;
  const ObjectiveWeights& w = options_.weights;
  const bool cyclic = options_.physics.cyclic;
  const double L = u.length;
  if (w.knee_direction > 0.0) {
    const int group = nlp_.addCostGroup("knee_direction", w.knee_direction);
    const int legs[2][3] = {{kThighL, kShinL, kFootL}, {kThighR, kShinR, kFootR}};
    for (const auto& leg : legs) {
      const RigJoint& hip = rig_.joints[leg[0] - 1];
      const RigJoint& knee = rig_.joints[leg[1] - 1];
      const RigJoint& ankle = rig_.joints[leg[2] - 1];
      const double length = ((knee.rest_position - hip.rest_position).norm() +
                             (ankle.rest_position - knee.rest_position).norm()) / L;
      KneeDirection kd{hip.anchor_child / L, knee.anchor_parent / L, ankle.anchor_parent / L, Eigen::Vector3d::UnitZ(),
                       1.0 / (length * length * length)};
      for (int t = 0; t < frames_; ++t)
        nlp_.addCost(makeAutoDiff<18, 1>(kd),
                     concat({range(p(t, leg[0]), 7), range(p(t, leg[1]), 7), range(q(t, leg[2]), 4)}), group);
    }
  }
  if (w.foot_ground_velocity > 0.0) {
    const int group = nlp_.addCostGroup("foot_ground_velocity", w.foot_ground_velocity * u.velocity() * u.velocity());
    for (int k = 0; k < contacts_; ++k) {
      const ContactPoint& cp = rig_.contacts[k];
      for (int t = cyclic ? 0 : 1; t < frames_; ++t) {
        FootGroundVelocity fv{cp.body_point / L, 1.0 / dt_, options_.foot_velocity_height_m / L, mapFor(t - 1)};
        nlp_.addCost(makeAutoDiff<14, 1>(fv), concat({range(p(t, cp.link), 7), range(p(wrap(t - 1), cp.link), 7)}),
                     group);
      }
    }
  }
  if (w.gap_angular_velocity > 0.0) {
    // Frame pairs where either end has no target; the wrap pair of a cycle is left out.
    const int group = nlp_.addCostGroup("gap_angular_velocity", w.gap_angular_velocity / (u.time * u.time));
    for (int t = 0; t + 1 < frames_; ++t) {
      if (hasTarget(t) && hasTarget(t + 1)) continue;
      for (const RigJoint& joint : rig_.joints) {
        auto relative = [&](int f) { return init_.pose(f, joint.parent).q.conjugate() * init_.pose(f, joint.child).q; };
        addRelativeAngularVelocity(t, joint, shortWayVelocity(relative(t + 1), relative(t), 1.0 / dt_), group);
      }
    }
  }
  if (w.foot_load_spread > 0.0) {
    const int group = nlp_.addCostGroup("foot_load_spread", w.foot_load_spread * u.force() * u.force());
    for (int foot : {kFootL, kFootR}) {
      std::vector<int> corners;
      for (int k = 0; k < contacts_; ++k)
        if (rig_.contacts[k].link == foot) corners.push_back(k);
      const int n = static_cast<int>(corners.size());
      if (n < 2) continue;
      for (int t = 0; t < frames_; ++t) {
        auto spread = std::make_unique<LinearLeastSquaresTerm>(n, n);
        std::vector<int> vars;
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) spread->a(i, j) = (i == j ? 1.0 : 0.0) - 1.0 / n;
          vars.push_back(contact(t, corners[i]) + kLambda);
        }
        nlp_.addCost(std::move(spread), vars, group);
      }
    }
  }
  auto separation = [&](int a, int b, double d) {
    for (int t = 0; t < frames_; ++t)
      nlp_.addConstraint(makeAutoDiff<6, 1>(SquaredDistance{}), concat({range(p(t, a), 3), range(p(t, b), 3)}),
                         nlp_.addRows(1, d * d / (L * L), kInf));
  };
  if (options_.min_foot_separation_m > 0.0) separation(kFootL, kFootR, options_.min_foot_separation_m);
  if (options_.min_hand_hip_separation_m > 0.0) {
    separation(kHandL, kPelvis, options_.min_hand_hip_separation_m);
    separation(kHandR, kPelvis, options_.min_hand_hip_separation_m);
  }
}

void CleanupProblem::setPenalty(double rho) {
  if (penalty_group_ >= 0) nlp_.setGroupWeight(penalty_group_, rho);
}

void CleanupProblem::shiftPenaltyMultipliers(double delta, const std::vector<double>& x,
                                             std::vector<double>& z_lower) const {
  if (x.size() != z_lower.size()) return;
  for (const Pair& p : complementarity_pairs_) {
    z_lower[p.a] += delta * p.k * x[p.b];
    z_lower[p.b] += delta * p.k * x[p.a];
  }
}

void CleanupProblem::setRelaxation(double alpha) {
  for (const Pair& p : complementarity_pairs_)
    if (p.row >= 0) nlp_.setRowBounds(p.row, -kInf, alpha / p.k);
}

double CleanupProblem::complementarityMax(const double* x) const {
  double worst = 0.0;
  for (const Pair& p : complementarity_pairs_) worst = std::max(worst, p.k * x[p.a] * x[p.b]);
  return worst;
}

Solution CleanupProblem::solution(const double* x) const {
  Solution s;
  s.trajectory = LinkTrajectory(frames_, ref_.dt());
  for (int t = 0; t < frames_; ++t) {
    for (int l = 0; l < kLinkCount; ++l) {
      LinkPose& pose = s.trajectory.pose(t, l);
      pose.p = Eigen::Vector3d(x[p(t, l)], x[p(t, l) + 1], x[p(t, l) + 2]) * units_.length;
      pose.q = Eigen::Quaterniond(x[q(t, l)], x[q(t, l) + 1], x[q(t, l) + 2], x[q(t, l) + 3]).normalized();
    }
    for (int j = 0; j < kJointCount; ++j) {
      s.joint_force.push_back(Eigen::Vector3d(x[f(t, j)], x[f(t, j) + 1], x[f(t, j) + 2]) * units_.force());
      s.joint_torque.push_back(Eigen::Vector3d(x[tau(t, j)], x[tau(t, j) + 1], x[tau(t, j) + 2]) * units_.torque());
    }
    for (int k = 0; k < contacts_; ++k) {
      const double* c = x + contact(t, k);
      s.contact_force.push_back(Eigen::Vector3d(c[kBeta] - c[kBeta + 1], c[kLambda], c[kBeta + 2] - c[kBeta + 3]) *
                                units_.force());
    }
  }
  return s;
}

}  // namespace poise::formulation
