// Coarse to fine in time: the early continuation steps solved at a lower frame rate, their
// optimum interpolated to the solve's own rate as the warm start of the last steps
// (docs/solver.md#coarse-to-fine-in-time).
#pragma once
#include "formulation/cleanup_problem.hpp"
#include "poise/motion.hpp"
#include "poise/solution.hpp"
#include "solver/ipopt_adapter.hpp"

namespace poise::solver {

// The coarse grid of a clip of `frames` frames at `dt`: `frames` coarse frames `dt` apart that
// span the same time (an open clip: its first and last frame; a cycle: its whole period, so
// the coarse cycle has the same offset).
struct CoarseGrid {
  int frames = 0;
  double dt = 0.0;
};
// The grid at about `fps`, or frames == 0 when it does not pay: the clip is already at or
// below that rate, or too short for a coarse solve (fewer than 4 coarse frames).
CoarseGrid coarseGrid(int frames, double dt, bool cyclic, double fps);

// `fine` sampled on `grid`: positions by lerp, orientations by slerp, per link (the targets
// keep their values at the instants both grids share). A cycle wraps onto offset(frame 0).
LinkTrajectory coarseReference(const LinkTrajectory& fine, const CoarseGrid& grid, bool cyclic,
                               const CyclicOffset& offset);

// The coarse problem's point `xc` carried to the fine problem's variables. Each fine frame
// lies between two coarse frames: its root position by lerp, the root's and every joint's
// rotation by slerp, the other links placed by forward kinematics (no joint gaps); joint
// wrenches and contact variables by lerp. Without multipliers: Ipopt's own initialization from
// this point converged in fewer iterations than the coarse multipliers carried over
// (docs/benchmarks.md).
IpoptStart interpolateStart(const Rig& rig, const formulation::CleanupProblem& coarse,
                            const formulation::CleanupProblem& fine, const std::vector<double>& xc,
                            double coarse_dt, double fine_dt, const CyclicOffset& offset);

}  // namespace poise::solver
