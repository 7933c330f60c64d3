// Terms for synthesis and transitions: the knee bending towards the toes, feet slow near the
// ground, a transition gap's relative angular velocities held near its blend's, the load
// spread evenly over a foot's corners (objective table adders, weighted_term.hpp, whole clip),
// and the minimum-separation rows.
#pragma once
#include "formulation/weighted_term.hpp"

namespace poise::formulation {

void addKneeDirection(const TermSite& site, int, int);
void addFootGroundVelocity(const TermSite& site, int, int);
// Frame pairs where either end has no target; the wrap pair of a cycle is left out.
void addGapAngularVelocity(const TermSite& site, int, int);
void addFootLoadSpread(const TermSite& site, int, int);

// |p_a - p_b| >= distance at every frame, for each of minimumSeparations().
void addMinimumSeparationRows(const ProblemData& data, nlp::Problem& nlp);

}  // namespace poise::formulation
