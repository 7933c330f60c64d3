#include "solver/coarse_to_fine.hpp"

#include <algorithm>
#include <cmath>

namespace poise::solver {

namespace {

// Where instant `s` (in frames of the other grid) falls on a grid of `frames` frames: between
// frame i and i + 1 at weight w; for a cycle, i + 1 == frames is the next cycle's frame 0.
struct Bracket {
  int i = 0, next = 0;
  double w = 0.0;
  bool wraps = false;
};

Bracket bracket(double s, int frames, bool cyclic) {
  Bracket b;
  b.i = static_cast<int>(std::floor(s + 1e-9));
  if (cyclic) {
    b.i = std::clamp(b.i, 0, frames - 1);
    b.next = b.i + 1;
    b.wraps = b.next == frames;
    if (b.wraps) b.next = 0;
  } else {
    b.i = std::clamp(b.i, 0, frames - 2);
    b.next = b.i + 1;
  }
  b.w = std::clamp(s - b.i, 0.0, 1.0);
  if (b.w < 1e-9) b.w = 0.0;
  return b;
}

// a (1 - w) + b w.
double blend(const std::vector<double>& v, int a, int b, double w) { return (1.0 - w) * v[a] + w * v[b]; }

}  // namespace

CoarseGrid coarseGrid(int frames, double dt, bool cyclic, double fps) {
  CoarseGrid g;
  if (!(fps > 0.0) || !(dt > 0.0) || frames < 2) return g;
  const double span = cyclic ? frames * dt : (frames - 1) * dt;
  const int intervals = static_cast<int>(std::lround(span * fps));
  const int coarse = cyclic ? intervals : intervals + 1;
  // Fewer than 4 coarse frames leave no dynamics worth solving; at least a quarter fewer
  // frames than the fine grid, or the coarse stage saves nothing.
  if (coarse < 4 || coarse > frames * 3 / 4) return g;
  g.frames = coarse;
  g.dt = span / intervals;
  return g;
}

LinkTrajectory coarseReference(const LinkTrajectory& fine, const CoarseGrid& grid, bool cyclic,
                               const CyclicOffset& offset) {
  LinkTrajectory out(grid.frames, grid.dt);
  for (int c = 0; c < grid.frames; ++c) {
    const Bracket b = bracket(c * grid.dt / fine.dt(), fine.frames(), cyclic);
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& a = fine.pose(b.i, l);
      const LinkPose next = b.wraps ? offset.apply(fine.pose(b.next, l)) : fine.pose(b.next, l);
      LinkPose& o = out.pose(c, l);
      o.p = (1.0 - b.w) * a.p + b.w * next.p;
      o.q = a.q.slerp(b.w, next.q).normalized();
    }
  }
  out.alignHemispheres();
  return out;
}

IpoptStart interpolateStart(const Rig& rig, const formulation::CleanupProblem& coarse,
                            const formulation::CleanupProblem& fine, const std::vector<double>& xc, double coarse_dt,
                            double fine_dt, const CyclicOffset& offset) {
  const formulation::ProblemLayout& ca = coarse.layout();
  const formulation::ProblemLayout& fa = fine.layout();
  const bool cyclic = fa.cyclic();
  const double L = fine.units().length;
  const Solution cs = coarse.solution(xc.data());
  const Eigen::Matrix3d yaw = offset.rotation().toRotationMatrix();
  const int contacts = fa.contacts();
  IpoptStart out;
  out.x = fine.nlp().initial();
  for (int t = 0; t < fa.frames(); ++t) {
    const Bracket b = bracket(t * fine_dt / coarse_dt, ca.frames(), cyclic);
    // Poses: joint coordinates interpolated, links placed by forward kinematics.
    RigPose a = cs.trajectory.frame(b.i), n = cs.trajectory.frame(b.next);
    if (b.wraps)
      for (LinkPose& pose : n) pose = offset.apply(pose);
    const JointPose ja = jointPoseFromLinks(rig, a), jn = jointPoseFromLinks(rig, n);
    JointPose jp;
    jp.root_position = (1.0 - b.w) * ja.root_position + b.w * jn.root_position;
    jp.root_orientation = ja.root_orientation.slerp(b.w, jn.root_orientation);
    jp.rotation.resize(kJointCount);
    for (int j = 0; j < kJointCount; ++j) jp.rotation[j] = ja.rotation[j].slerp(b.w, jn.rotation[j]);
    const RigPose pose = forwardKinematics(rig, jp);
    for (int l = 0; l < kLinkCount; ++l) {
      // The sign of the link-by-link slerp, which keeps the coarse frames' hemispheres.
      Eigen::Quaterniond q = pose[l].q;
      if (q.dot(a[l].q.slerp(b.w, n[l].q)) < 0.0) q.coeffs() = -q.coeffs();
      for (int i = 0; i < 3; ++i) out.x[fa.p(t, l) + i] = pose[l].p[i] / L;
      const double qc[4] = {q.w(), q.x(), q.y(), q.z()};
      for (int i = 0; i < 4; ++i) out.x[fa.q(t, l) + i] = qc[i];
    }
    // Joint wrenches (world vectors: the next cycle's turned by the offset) and contact
    // variables by lerp.
    auto vec = [&](int index, bool turn) {
      Eigen::Vector3d v(xc[index], xc[index + 1], xc[index + 2]);
      return turn ? Eigen::Vector3d(yaw * v) : v;
    };
    for (int j = 0; j < kJointCount; ++j) {
      const Eigen::Vector3d f = (1.0 - b.w) * vec(ca.f(b.i, j), false) + b.w * vec(ca.f(b.next, j), b.wraps);
      const Eigen::Vector3d tau = (1.0 - b.w) * vec(ca.tau(b.i, j), false) + b.w * vec(ca.tau(b.next, j), b.wraps);
      for (int i = 0; i < 3; ++i) {
        out.x[fa.f(t, j) + i] = f[i];
        out.x[fa.tau(t, j) + i] = tau[i];
      }
    }
    for (int k = 0; k < contacts; ++k)
      for (int i = 0; i < formulation::kContactVars; ++i)
        out.x[fa.contact(t, k) + i] = blend(xc, ca.contact(b.i, k) + i, ca.contact(b.next, k) + i, b.w);
  }
  return out;
}

}  // namespace poise::solver
