// The contact rows of every frame and foot corner: the gap, slip and friction-cone slack
// definitions, and the complementarity of each slack with its force (or slip speed), either as
// an exact penalty in the objective or as relaxed product rows.
#pragma once
#include <vector>

#include "formulation/problem_data.hpp"
#include "nlp/problem.hpp"

namespace poise::formulation {

struct ComplementarityPair {
  int a, b;  // the two variables
  double k;  // converts their product into kReferenceUnits
  int row;   // relaxation: the row bounded by alpha / k; -1 for the penalty
};

// What the continuation changes: the penalty's cost group (-1 with relaxation) and the pairs.
struct Complementarity {
  int penalty_group = -1;
  std::vector<ComplementarityPair> pairs;
};

// The exact penalty's group is created first, ahead of every objective group, at weight 0
// (the continuation sets rho).
Complementarity addContactRows(const ProblemData& data, nlp::Problem& nlp);

}  // namespace poise::formulation
