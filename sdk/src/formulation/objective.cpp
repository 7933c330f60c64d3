#include "formulation/objective.hpp"

#include "formulation/editing_objective.hpp"
#include "formulation/synthesis_terms.hpp"
#include "formulation/tracking_objective.hpp"
#include "formulation/weighted_term.hpp"

namespace poise::formulation {

// Adding a term: its functor (a *_terms.hpp), its adder, one line here, its weight in
// ObjectiveWeights. The group's weight keeps the objective's value in SI.
const std::vector<WeightedTerm>& weightedTerms() {
  using W = ObjectiveWeights;
  using P = Presence;
  static const std::vector<WeightedTerm> table = {
      {"link_position", &W::link_position, [](double w, const Units& u) { return w * u.mass * u.length * u.length; },
       P::Always, Scope::Link, addLinkPosition, addRelativeLinkPositions},
      {"com_position", &W::com_position, [](double w, const Units& u) { return w * u.length * u.length; },
       P::Always, Scope::Frame, addComPosition, addComHeight},
      {"com_over_feet", &W::com_over_feet, [](double w, const Units& u) { return w * u.length * u.length; },
       P::EditingObjectives, Scope::Frame, nullptr, addComOverFeet},
      {"link_orientation", &W::link_orientation, [](double w, const Units& u) { return w * u.mass; },
       P::Always, Scope::Link, addLinkOrientation, addRelativeOrientations},
      {"angular_velocity", &W::angular_velocity, [](double w, const Units& u) { return w / (u.time * u.time); },
       P::Always, Scope::Link, addAngularVelocity, addRelativeAngularVelocities},
      {"torque", &W::torque, [](double w, const Units& u) { return w * u.torque() * u.torque(); },
       P::Always, Scope::Joint, addTorque, nullptr},
      {"contact_variability", &W::contact_variability,
       [](double w, const Units& u) { return w * u.force() * u.force(); }, P::Always, Scope::Corner, addContactVariability, nullptr},
      {"torque_variability", &W::torque_variability,
       [](double w, const Units& u) { return w * u.torque() * u.torque(); }, P::Always, Scope::Joint, addTorqueVariability, nullptr},
      {"knee_direction", &W::knee_direction, [](double w, const Units&) { return w; },
       P::PositiveWeight, Scope::Clip, addKneeDirection, nullptr},
      {"foot_ground_velocity", &W::foot_ground_velocity,
       [](double w, const Units& u) { return w * u.velocity() * u.velocity(); },
       P::PositiveWeight, Scope::Clip, addFootGroundVelocity, nullptr},
      {"gap_angular_velocity", &W::gap_angular_velocity, [](double w, const Units& u) { return w / (u.time * u.time); },
       P::PositiveWeight, Scope::Clip, addGapAngularVelocity, nullptr},
      {"foot_load_spread", &W::foot_load_spread, [](double w, const Units& u) { return w * u.force() * u.force(); },
       P::PositiveWeight, Scope::Clip, addFootLoadSpread, nullptr},
  };
  return table;
}

namespace {
bool present(const WeightedTerm& term, const SolveSettings& o) {
  switch (term.presence) {
    case Presence::Always: return true;
    case Presence::EditingObjectives: return o.editing_objectives;
    case Presence::PositiveWeight: return o.weights.*term.weight > 0.0;
  }
  return false;
}
}  // namespace

// The terms are added in passes that keep every frame's costs together: the heading forms
// frame by frame; then the world forms frame by frame (per frame: frame terms, then link by
// link, joint by joint, corner by corner, each in table order); then the whole-clip terms.
// The order fixes the cost list and so the Hessian's sparsity order.
void addObjective(const ProblemData& d, nlp::Problem& nlp) {
  const std::vector<WeightedTerm>& table = weightedTerms();
  const bool editing = d.options.editing_objectives;
  std::vector<int> groups(table.size(), -1);
  for (size_t i = 0; i < table.size(); ++i)
    if (present(table[i], d.options))
      groups[i] = nlp.addCostGroup(table[i].name, table[i].solver_weight(d.options.weights.*table[i].weight, d.units));
  EditingFrames frames;
  if (editing) frames = editingFrames(d);
  const EditingFrames* heading = editing ? &frames : nullptr;
  auto site = [&](size_t i) { return TermSite{d, heading, nlp, groups[i]}; };
  // The adder of term i for this problem in this pass, or null.
  auto worldAdder = [&](size_t i, Scope scope) -> AddTerms {
    const WeightedTerm& term = table[i];
    if (groups[i] < 0 || term.scope != scope || (editing && term.add_heading)) return nullptr;
    return term.add;
  };

  if (editing)
    for (int t = 0; t < d.frames(); ++t) {
      if (!d.hasTarget(t)) continue;
      for (size_t i = 0; i < table.size(); ++i)
        if (groups[i] >= 0 && table[i].add_heading) table[i].add_heading(site(i), t, -1);
    }
  const struct { Scope scope; int count; } per_frame[] = {
      {Scope::Frame, 1}, {Scope::Link, kLinkCount}, {Scope::Joint, kJointCount}, {Scope::Corner, d.contacts()}};
  for (int t = 0; t < d.frames(); ++t)
    for (const auto& [scope, count] : per_frame)
      for (int index = 0; index < count; ++index)
        for (size_t i = 0; i < table.size(); ++i)
          if (AddTerms add = worldAdder(i, scope)) add(site(i), t, index);
  for (size_t i = 0; i < table.size(); ++i)
    if (AddTerms add = worldAdder(i, Scope::Clip)) add(site(i), -1, -1);
}

}  // namespace poise::formulation
