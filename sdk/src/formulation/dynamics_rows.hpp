// The Newton-Euler rows of every dynamic frame: each link's linear and angular momentum
// change against gravity, the joint wrenches and the contact forces on it.
#pragma once
#include "formulation/problem_data.hpp"
#include "nlp/problem.hpp"

namespace poise::formulation {

void addDynamicsRows(const ProblemData& data, nlp::Problem& nlp);

}  // namespace poise::formulation
