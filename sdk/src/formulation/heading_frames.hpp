// The heading frame of each frame of a motion, in which the editing objectives compare a
// motion with its targets whatever direction either travels in.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "poise/solution.hpp"

namespace poise::formulation {

// Heading rotation (about vertical) of each frame: the whole-body COM velocity's direction,
// blended towards the pelvis's facing when the COM moves slower than 0.3 m/s.
std::vector<Eigen::Quaterniond> headingFrames(const Rig& rig, const LinkTrajectory& motion, bool cyclic,
                                              const CyclicOffset& offset);

}  // namespace poise::formulation
