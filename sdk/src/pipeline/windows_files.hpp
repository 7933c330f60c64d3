// What the window stages share inside the SDK: the work folder's file names and the frames and
// settings every window and seam of a plan is solved with.
#pragma once
#include <string>

#include "poise/windows.hpp"

namespace poise::windows {

// Frames a seam's re-solve reaches beyond its overlap on each side: two free, to bridge the
// two windows' states, then two held where the neighbour put them (a pose and a velocity
// continuous with it). The plan leaves every window room for them.
constexpr int kSeamMargin = 4;
constexpr int kSeamHeld = 2;

std::string planPath(const std::string& dir);
std::string resultPath(const std::string& dir, int k);  // the window's report (its solution)
std::string recordPath(const std::string& dir, int k);  // its record, written last: it is done

// The job's range on the plan's ground.
LinkTrajectory takeReference(const WindowJob& job, const WindowPlan& plan);
LinkTrajectory slice(const LinkTrajectory& t, int first, int frames);
// The job's settings with the plan's ground (already applied) and units.
SolveSettings windowSettings(const WindowJob& job, const WindowPlan& plan);
// The plan in the job's work folder, checked to be the job's (InvalidArgument otherwise).
WindowPlan checkedPlan(const WindowJob& job);

}  // namespace poise::windows
