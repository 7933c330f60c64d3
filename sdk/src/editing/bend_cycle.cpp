// Bending a cycle from one offset between cycles to another about its planted feet.
#include "poise/edit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "editing/cycle_geometry.hpp"

namespace poise {

using namespace editing;

namespace {
// Vertical load a foot bears in frame t (N), and the centre of its loaded corners.
double footLoad(const Rig& rig, const Solution& s, int t, int foot, Eigen::Vector3d* centre) {
  const int contacts = static_cast<int>(rig.contacts.size());
  double load = 0.0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k = 0; k < contacts; ++k) {
    if (rig.contacts[k].link != foot) continue;
    const double f = std::max(0.0, s.contact_force[t * contacts + k].y());
    const LinkPose& p = s.trajectory.pose(t, foot);
    load += f;
    c += f * (p.q * rig.contacts[k].body_point + p.p);
  }
  if (centre && load > 0.0) *centre = c / load;
  return load;
}
}  // namespace

Solution bendCycle(const Rig& rig, const Solution& cycle, const CyclicOffset& from, const CyclicOffset& to) {
  const int T = cycle.trajectory.frames();
  Solution out = cycle;
  if (T == 0) return out;
  const int contacts = static_cast<int>(cycle.contact_force.size()) / T;
  const bool forces = contacts == static_cast<int>(rig.contacts.size()) && contacts > 0;
  const double planted = 0.05 * rig.total_mass * 9.81;  // a foot bearing 5 % of the weight
  const double delta = to.yaw - from.yaw;

  // Each foot's load and loaded-corner centre, once per frame.
  struct Stance {
    bool planted[2] = {false, false};
    Eigen::Vector3d centre[2];
  };
  std::vector<Stance> stance(T);
  if (forces)
    for (int t = 0; t < T; ++t)
      for (int f = 0; f < 2; ++f)
        stance[t].planted[f] = footLoad(rig, cycle, t, f == 0 ? kFootL : kFootR, &stance[t].centre[f]) > planted;

  // Per step t -> t+1 (frame T is from(frame 0)): a pivot the added turn is made about, and
  // weights for the turn (w) and for the translation left over (v). A foot planted in both
  // frames is the pivot, so it does not slide; with both feet planted the step takes no turn;
  // with none (flight, or no forces) it turns about the COM and takes the translation.
  std::vector<Eigen::Vector3d> pivot(T);
  std::vector<double> w(T), v(T);
  for (int t = 0; t < T; ++t) {
    const Stance& now = stance[t];
    const Stance& next = stance[t + 1 < T ? t + 1 : 0];
    int feet = 0;
    for (int f = 0; f < 2; ++f)
      if (now.planted[f] && next.planted[f]) {
        ++feet;
        pivot[t] = now.centre[f];
      }
    if (feet == 0) pivot[t] = cycle.trajectory.com(rig, t);
    w[t] = feet < 2 ? 1.0 : 0.0;
    v[t] = feet == 0 ? 1.0 : 0.0;
  }
  double W = 0.0, V = 0.0;
  for (int t = 0; t < T; ++t) W += w[t], V += v[t];
  if (W <= 0.0) std::fill(w.begin(), w.end(), 1.0), W = T;
  if (V <= 0.0) std::fill(v.begin(), v.end(), 1.0), V = T;

  // Frame t is moved by M_t(x) = R_t x + b_t, M_0 = identity, M_t+1 = M_t o (turn by eps_t
  // about pivot_t): the pivot of each step is where it would have been, unbent.
  std::vector<Eigen::Quaterniond> R(T + 1);
  std::vector<Eigen::Vector3d> b(T + 1);
  R[0] = Eigen::Quaterniond::Identity();
  b[0] = Eigen::Vector3d::Zero();
  for (int t = 0; t < T; ++t) {
    const Eigen::Quaterniond e = yawRotation(delta * w[t] / W);
    Eigen::Vector3d P = pivot[t];
    P.y() = 0.0;
    b[t + 1] = R[t] * (P - e * P) + b[t];
    R[t + 1] = (R[t] * e).normalized();
  }
  // M_T must take from(frame 0) to to(frame 0): M_T(y) = R_delta (y - d_from) + d_to.
  Eigen::Vector3d rest = to.translation - yawRotation(delta) * from.translation - b[T];
  rest.y() = 0.0;
  double acc = 0.0;
  for (int t = 0; t < T; ++t) {
    const Eigen::Vector3d u = b[t] + (acc / V) * rest;
    acc += v[t];
    for (int l = 0; l < kLinkCount; ++l) {
      LinkPose& p = out.trajectory.pose(t, l);
      p.p = R[t] * p.p + u;
      p.q = (R[t] * p.q).normalized();
    }
    for (int j = 0; j < kJointCount; ++j) {
      out.joint_force[t * kJointCount + j] = R[t] * out.joint_force[t * kJointCount + j];
      out.joint_torque[t * kJointCount + j] = R[t] * out.joint_torque[t * kJointCount + j];
    }
    for (int k = 0; k < contacts; ++k) out.contact_force[t * contacts + k] = R[t] * out.contact_force[t * contacts + k];
  }
  return out;
}

}  // namespace poise
