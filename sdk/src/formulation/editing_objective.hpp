// The editing objective (editing_objectives): the tracking terms made independent of where
// and in which direction the motion travels. Positions relative to the whole-body COM in the
// heading frame, the COM's height (anchored once horizontally), the COM over the feet,
// orientations and angular velocities relative to each link's parent (the pelvis: to the
// heading frame). Adders of the objective table (weighted_term.hpp), called per target frame.
#pragma once
#include <vector>

#include "formulation/weighted_term.hpp"

namespace poise::formulation {

// What the editing adders share, computed once per problem.
struct EditingFrames {
  std::vector<Eigen::Quaterniond> start_heading;   // Y_t, of the start motion
  std::vector<Eigen::Quaterniond> target_heading;  // of the targets
  int first_target = 0;     // the frame that anchors the COM horizontally
  double anchor_scale = 1;  // sqrt(number of target frames)
};
// Throws when gravity has no vertical component to project the COM along.
EditingFrames editingFrames(const ProblemData& data);

void addRelativeLinkPositions(const TermSite& site, int t, int);       // link_position
void addComHeight(const TermSite& site, int t, int);                   // com_position
void addComOverFeet(const TermSite& site, int t, int);                 // com_over_feet
void addRelativeOrientations(const TermSite& site, int t, int);        // link_orientation
void addRelativeAngularVelocities(const TermSite& site, int t, int);   // angular_velocity

}  // namespace poise::formulation
