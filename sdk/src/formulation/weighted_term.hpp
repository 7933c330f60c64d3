// One weighted objective term as the objective table registers it: its name (the cost group,
// and the key of CleanupResult::objective_terms), its weight in ObjectiveWeights, and the
// functions that add its cost terms to the problem.
#pragma once
#include <vector>

#include "formulation/problem_data.hpp"
#include "nlp/problem.hpp"

namespace poise::formulation {

struct EditingFrames;

// Where an adder puts its costs, and what it reads.
struct TermSite {
  const ProblemData& data;
  const EditingFrames* editing;  // editing_objectives only, else null
  nlp::Problem& nlp;
  int group;  // the term's cost group
};

// What one call of a term's adder covers.
enum class Scope {
  Frame,   // frame t
  Link,    // frame t, link `index`
  Joint,   // frame t, joint `index`
  Corner,  // frame t, contact corner `index`
  Clip,    // the whole clip, once (t and index unused)
};

// When the term is part of the problem.
enum class Presence { Always, EditingObjectives, PositiveWeight };

using AddTerms = void (*)(const TermSite& site, int t, int index);

struct WeightedTerm {
  const char* name;
  double ObjectiveWeights::*weight;  // SI
  // The group's weight from the SI weight: scaled so that the objective's value stays in SI.
  double (*solver_weight)(double weight, const Units& units);
  Presence presence;
  Scope scope;     // of `add`
  AddTerms add;    // the world-frame form (physical processing); may be null
  // The form used instead under editing_objectives (heading frames, relative to parents),
  // called for each frame with a target; null = `add` in both.
  AddTerms add_heading;
};

// The table, in the order of the cost groups (and of the report's objective_terms).
const std::vector<WeightedTerm>& weightedTerms();

}  // namespace poise::formulation
