// Every variable of the problem with its bounds and its starting value.
#pragma once
#include "formulation/problem_data.hpp"
#include "nlp/problem.hpp"

namespace poise::formulation {

// Adds the layout's variables to `nlp`: link poses at the start motion within the search
// limits, joint wrenches and contact forces at the start's (zero without one), slacks and
// slip speeds consistent with the start motion.
void addVariables(const ProblemData& data, nlp::Problem& nlp);

}  // namespace poise::formulation
