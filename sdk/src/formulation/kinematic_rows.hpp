// The kinematic rows of every frame: unit quaternions, one hemisphere for successive
// quaternions, joint alignment, and the search limits on the root's and the joints'
// orientations.
#pragma once
#include "formulation/problem_data.hpp"
#include "nlp/problem.hpp"

namespace poise::formulation {

void addKinematicRows(const ProblemData& data, nlp::Problem& nlp);

}  // namespace poise::formulation
