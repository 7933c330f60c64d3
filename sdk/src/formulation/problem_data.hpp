// What every term family reads when it adds its rows and costs: the rig, the targets, the
// start, the settings, the units and the layout, fixed for the life of one problem.
#pragma once
#include <vector>

#include "formulation/problem_layout.hpp"
#include "formulation/quat.hpp"
#include "formulation/units.hpp"
#include "poise/settings.hpp"

namespace poise::formulation {

// Where an editing solve starts: a motion with its forces (SI), on which the search limits are
// centred and from which the heading frames of the editing objectives are taken. Without
// one, the reference is the start (physical processing).
struct ProblemStart {
  const Solution* solution = nullptr;
  CyclicOffset target_offset;  // the targets' own offset between cycles (editing objectives)
};

struct ProblemData {
  // Checks that the targets, the start and the options fit together. `held_frames` (empty, or
  // one entry per frame) flags frames whose link poses stay the start's (a window seam's
  // re-solve: its ends stay where the neighbouring windows put them, docs/windows.md); their
  // forces stay free.
  ProblemData(const Rig& rig, const LinkTrajectory& reference, const SolveSettings& options, const Units& units,
              const CyclicOffset& offset, const ProblemStart& start, const std::vector<char>& held_frames = {});

  const Rig& rig;
  const LinkTrajectory& ref;  // the targets
  LinkTrajectory init;        // the start: the reference, or ProblemStart's motion
  const Solution* start;      // the start's forces; null when it has none
  CyclicOffset target_offset;
  std::vector<char> held_frames;
  SolveSettings options;
  Units units;
  CyclicOffset offset;  // between cycles (physics.cyclic)
  ProblemLayout layout;
  double dt;  // scaled

  int frames() const { return layout.frames(); }
  int contacts() const { return layout.contacts(); }
  bool cyclic() const { return layout.cyclic(); }
  bool hasTarget(int t) const {
    return options.target_frames.empty() || (t >= 0 && t < static_cast<int>(options.target_frames.size()) &&
                                             options.target_frames[t] != 0);
  }
  bool held(int t) const {
    return t >= 0 && t < static_cast<int>(held_frames.size()) && held_frames[t] != 0;
  }
  // The map that brings neighbour frame t (-1..T) in from the adjacent cycle: identity inside
  // the clip, the cyclic offset for frame T, its inverse for frame -1.
  FrameMap neighbourMap(int t) const;
};

}  // namespace poise::formulation
