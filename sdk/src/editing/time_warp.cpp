// Time warping: a cycle resampled to another number of frames over the same duration.
#include "poise/edit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "editing/cycle_geometry.hpp"

namespace poise {

using namespace editing;

namespace {

// Phase sample of a cycle at s in [0, T): frames i and i+1 (i+1 == T: offset of frame 0).
template <class Fn>
void samplePhase(int T, int frames, Fn fn) {
  for (int t = 0; t < frames; ++t) {
    const double s = static_cast<double>(t) * T / frames;
    int i = static_cast<int>(std::floor(s));
    i = std::min(i, T - 1);
    fn(t, i, s - i);
  }
}

}  // namespace

LinkTrajectory timeWarpCycle(const LinkTrajectory& cycle, const CyclicOffset& offset, int frames) {
  const int T = cycle.frames();
  if (T < 2 || frames < 2) bad("time warp: a cycle needs at least 2 frames");
  LinkTrajectory out(frames, cycle.dt());
  samplePhase(T, frames, [&](int t, int i, double w) {
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& a = cycle.pose(i, l);
      const LinkPose b = i + 1 < T ? cycle.pose(i + 1, l) : offset.apply(cycle.pose(0, l));
      out.pose(t, l) = lerpPose(a, b, w);
    }
  });
  out.alignHemispheres();
  return out;
}

Solution timeWarpCycle(const Solution& cycle, const CyclicOffset& offset, int frames) {
  const int T = cycle.trajectory.frames();
  Solution out;
  out.trajectory = timeWarpCycle(cycle.trajectory, offset, frames);
  const int contacts = T > 0 ? static_cast<int>(cycle.contact_force.size()) / T : 0;
  const Eigen::Quaterniond r = offset.rotation();
  auto blend = [&](const std::vector<Eigen::Vector3d>& v, int per, std::vector<Eigen::Vector3d>& dst) {
    dst.resize(static_cast<size_t>(frames) * per);
    samplePhase(T, frames, [&](int t, int i, double w) {
      for (int k = 0; k < per; ++k) {
        const Eigen::Vector3d a = v[i * per + k];
        const Eigen::Vector3d b = i + 1 < T ? v[(i + 1) * per + k] : Eigen::Vector3d(r * v[k]);
        dst[t * per + k] = (1.0 - w) * a + w * b;
      }
    });
  };
  blend(cycle.joint_force, kJointCount, out.joint_force);
  blend(cycle.joint_torque, kJointCount, out.joint_torque);
  blend(cycle.contact_force, contacts, out.contact_force);
  return out;
}

}  // namespace poise
