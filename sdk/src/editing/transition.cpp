// Transition synthesis: a gap without targets between two motions, from a sigmoid blend.
#include "poise/transition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "editing/cycle_geometry.hpp"
#include "formulation/cleanup_problem.hpp"
#include "solver/continuation.hpp"

namespace poise {

using namespace editing;

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

TransitionOptions transitionOptions() {
  TransitionOptions o;
  o.solve = editSolveDefaults();
  o.solve.editing_objectives = true;
  o.solve.weights.knee_direction = 1000.0;
  o.solve.weights.gap_angular_velocity = kTransitionGapAngularVelocityWeight;
  o.solve.min_foot_separation_m = 0.12;
  o.solve.min_hand_hip_separation_m = 0.12;
  return o;
}

TransitionSetup transitionSetup(const Rig& rig, const LinkTrajectory& a, const LinkTrajectory& b,
                                const TransitionOptions& options) {
  if (a.frames() < 2 || b.frames() < 2) bad("transition: each motion needs at least 2 frames");
  if (options.gap_frames < 1 || options.gap_frames > 600) bad("transition: the gap must be 1 to 600 frames");
  if (!(options.blend_steepness > 0.0) || !std::isfinite(options.blend_steepness) || options.blend_steepness > 100.0)
    bad("transition: blend_steepness must be in (0, 100]");
  if (std::abs(a.dt() - b.dt()) > 1e-9) bad("transition: the two motions have different frame rates");
  const int na = a.frames(), nb = b.frames(), gap = options.gap_frames;
  const double dt = a.dt();
  auto velocity = [&](const LinkTrajectory& m, bool at_end) {
    const int k = std::min(5, m.frames() - 1);
    const int i0 = at_end ? m.frames() - 1 - k : 0, i1 = at_end ? m.frames() - 1 : k;
    Eigen::Vector3d v = (m.com(rig, i1) - m.com(rig, i0)) / (k * dt);
    v.y() = 0.0;
    return v;
  };
  auto yawOf = [](const LinkPose& pelvis) {
    const Eigen::Vector3d f = pelvis.q * Eigen::Vector3d::UnitZ();
    return std::atan2(f.x(), f.z());
  };
  // b turned to face where a ends facing and moved to where a's COM would arrive over the gap.
  const Eigen::Quaterniond turn = yawRotation(std::remainder(yawOf(a.pose(na - 1, kPelvis)) - yawOf(b.pose(0, kPelvis)), 2 * M_PI));
  const Eigen::Vector3d va = velocity(a, true), vb = turn * velocity(b, false);
  Eigen::Vector3d ca = a.com(rig, na - 1), cb = b.com(rig, 0);
  ca.y() = cb.y() = 0.0;
  const Eigen::Vector3d arrive = ca + 0.5 * (va + vb) * (gap + 1) * dt;
  LinkTrajectory bb(nb, dt);
  for (int t = 0; t < nb; ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& p = b.pose(t, l);
      bb.pose(t, l).p = turn * (p.p - cb) + arrive;
      bb.pose(t, l).q = (turn * p.q).normalized();
    }

  TransitionSetup s;
  s.frames = LinkTrajectory(na + gap + nb, dt);
  s.target_frames.assign(na + gap + nb, 1);
  for (int t = 0; t < na; ++t) s.frames.setFrame(t, a.frame(t));
  for (int t = 0; t < nb; ++t) s.frames.setFrame(na + gap + t, bb.frame(t));
  const JointPose ja = jointPoseFromLinks(rig, a.frame(na - 1)), jb = jointPoseFromLinks(rig, bb.frame(0));
  const double k = options.blend_steepness;
  auto sigmoid = [](double x) { return 1.0 / (1.0 + std::exp(-x)); };
  const double s0 = sigmoid(-0.5 * k), s1 = sigmoid(0.5 * k);
  for (int g = 1; g <= gap; ++g) {
    const double tau = static_cast<double>(g) / (gap + 1);
    const double w = (sigmoid(k * (tau - 0.5)) - s0) / (s1 - s0);
    JointPose j;
    j.root_orientation = ja.root_orientation.slerp(w, jb.root_orientation).normalized();
    j.root_position = (1.0 - tau) * ja.root_position + tau * jb.root_position;  // constant speed
    j.root_position.y() = (1.0 - w) * ja.root_position.y() + w * jb.root_position.y();
    j.rotation.resize(kJointCount);
    for (int i = 0; i < kJointCount; ++i) j.rotation[i] = ja.rotation[i].slerp(w, jb.rotation[i]).normalized();
    s.frames.setFrame(na + g - 1, forwardKinematics(rig, j));
    s.target_frames[na + g - 1] = 0;
  }
  s.frames.alignHemispheres();
  return s;
}

CleanupResult transition(const Rig& rig, const LinkTrajectory& a, const LinkTrajectory& b,
                         const TransitionOptions& options, const CleanupProgressFn& progress) {
  const TransitionSetup s = transitionSetup(rig, a, b, options);
  SolveSettings o = options.solve;
  o.physics.cyclic = false;
  o.target_frames = s.target_frames;
  return cleanup(rig, s.frames, o, progress);
}

}  // namespace poise
