// The characteristic units the solver works in: every variable and parameter is divided by
// the unit of its dimension, so that the problem's magnitudes are near 1.
#pragma once

namespace poise::formulation {

struct Units {
  double mass = 1.0, length = 1.0, time = 1.0;
  double force() const { return mass * length / (time * time); }
  double torque() const { return force() * length; }
  double velocity() const { return length / time; }
};

// Rounded characteristic units of a human body, those the penalty and relaxation schedules
// were published for: complementarity products are measured in them whatever units the
// solver uses, so that the schedules keep their meaning.
constexpr Units kReferenceUnits{8.0, 0.5, 0.025};

}  // namespace poise::formulation
