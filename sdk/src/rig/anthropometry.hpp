// Anthropometric tables the rig is sized from. Fractions only; no geometry here.
#pragma once
#include "poise/rig.hpp"

namespace poise::anthropometry {

// Fraction of total body mass per link. de Leva (1996), adjusted Zatsiorsky-Seluyanov, male.
// The trunk's three parts and head+neck are split over our finer links; the sum is exactly 1.
double massFraction(int link);

// Cross-section of each link's shape as fractions of stature: for boxes width (lateral) and
// depth (front-back); for capsules the radius is `width`.
struct Section {
  Shape::Kind kind;
  double width;
  double depth;
};
Section section(int link);

}  // namespace poise::anthropometry
