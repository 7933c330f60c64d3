#include "formulation/problem_data.hpp"

#include <string>

#include "poise/error.hpp"

namespace poise::formulation {

namespace {
// The frame count, once the targets, the start and the options agree on it.
int checkedFrames(const LinkTrajectory& reference, const LinkTrajectory& init, const SolveSettings& options) {
  const int frames = reference.frames();
  if (!options.target_frames.empty() && options.target_frames.size() != static_cast<size_t>(frames))
    throw Error(ErrorCode::InvalidArgument, "cleanup: target_frames must have one entry per frame");
  if (init.frames() != frames)
    throw Error(ErrorCode::InvalidArgument, "cleanup: the start motion has " + std::to_string(init.frames()) +
                                                " frames, the targets " + std::to_string(frames));
  const int min_frames = options.physics.cyclic ? 2 : 3;
  if (frames < min_frames)
    throw Error(ErrorCode::InvalidArgument, "cleanup needs at least " + std::to_string(min_frames) +
                                                " frames (the clip has " + std::to_string(frames) + ")");
  return frames;
}

// A start motion without forces (or with a force count that does not fit) starts them at zero.
const Solution* startForces(const Solution* s, const Rig& rig) {
  if (!s) return nullptr;
  const size_t frames = s->trajectory.frames();
  if (s->joint_force.size() != frames * kJointCount || s->contact_force.size() != frames * rig.contacts.size())
    return nullptr;
  return s;
}
}  // namespace

ProblemData::ProblemData(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options,
                         const Units& units, const CyclicOffset& offset, const ProblemStart& start,
                         const std::vector<char>& held)
    : rig(rig),
      ref(reference),
      init(start.solution ? start.solution->trajectory : reference),
      start(startForces(start.solution, rig)),
      target_offset(start.target_offset),
      held_frames(held),
      options(options),
      units(units),
      offset(offset),
      layout(rig, checkedFrames(reference, init, options), options),
      dt(reference.dt() / units.time) {
  if (!held_frames.empty() && (held_frames.size() != static_cast<size_t>(frames()) || !start.solution))
    throw Error(ErrorCode::InvalidArgument, "cleanup: held frames need a start motion and one entry per frame");
}

FrameMap ProblemData::neighbourMap(int t) const {
  FrameMap m;
  if (t >= 0 && t < frames()) return m;
  const Eigen::Quaterniond r = offset.rotation();
  const Eigen::Vector3d d = offset.translation / units.length;
  if (t >= frames()) {  // frame T = H(frame 0)
    m.rot = r;
    m.shift = d;
  } else {              // frame -1 = H^-1(frame T-1)
    m.rot = r.conjugate();
    m.shift = -(r.conjugate() * d);
  }
  return m;
}

}  // namespace poise::formulation
