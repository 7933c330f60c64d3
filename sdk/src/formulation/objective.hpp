// The objective: every weighted term of the table (weighted_term.hpp) that the options ask
// for, each in its own cost group.
#pragma once
#include "formulation/problem_data.hpp"
#include "nlp/problem.hpp"

namespace poise::formulation {

void addObjective(const ProblemData& data, nlp::Problem& nlp);

}  // namespace poise::formulation
