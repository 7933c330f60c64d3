#include "rig/anthropometry.hpp"

#include <cassert>

namespace poise::anthropometry {

namespace {
// de Leva 1996 (male): head+neck 6.94, upper trunk 15.96, middle trunk 16.33, lower trunk 11.17,
// upper arm 2.71, forearm 1.62, hand 0.61, thigh 14.16, shank 4.33, foot 1.37 (percent).
// Our split: neck 1.20 + head 5.74; clavicles 1.00 each taken from the upper trunk;
// the middle trunk halved between spine_lower and spine_upper; pelvis = lower trunk.
constexpr double kMassPercent[kLinkCount] = {
    11.17,                     // pelvis
    8.165, 8.165,              // spine_lower, spine_upper
    13.96,                     // chest
    1.20, 5.74,                // neck, head
    1.00, 2.71, 1.62, 0.61,    // left clavicle, upper arm, forearm, hand
    1.00, 2.71, 1.62, 0.61,    // right
    14.16, 4.33, 1.37,         // left thigh, shin, foot
    14.16, 4.33, 1.37,         // right
};

using K = Shape::Kind;
constexpr Section kSections[kLinkCount] = {
    {K::Box, 0.180, 0.110},      // pelvis
    {K::Box, 0.160, 0.100},      // spine_lower
    {K::Box, 0.165, 0.105},      // spine_upper
    {K::Box, 0.185, 0.115},      // chest
    {K::Capsule, 0.030, 0.0},    // neck
    {K::Box, 0.085, 0.110},      // head
    {K::Capsule, 0.022, 0.0},    // clavicle_l
    {K::Capsule, 0.030, 0.0},    // upper_arm_l
    {K::Capsule, 0.024, 0.0},    // forearm_l
    {K::Box, 0.050, 0.020},      // hand_l
    {K::Capsule, 0.022, 0.0},    // clavicle_r
    {K::Capsule, 0.030, 0.0},    // upper_arm_r
    {K::Capsule, 0.024, 0.0},    // forearm_r
    {K::Box, 0.050, 0.020},      // hand_r
    {K::Capsule, 0.045, 0.0},    // thigh_l
    {K::Capsule, 0.032, 0.0},    // shin_l
    {K::Box, 0.058, 0.0},        // foot_l (depth unused: the foot's height is the ankle's)
    {K::Capsule, 0.045, 0.0},    // thigh_r
    {K::Capsule, 0.032, 0.0},    // shin_r
    {K::Box, 0.058, 0.0},        // foot_r
};
}  // namespace

double massFraction(int link) {
  assert(link >= 0 && link < kLinkCount);
  double total = 0.0;
  for (double p : kMassPercent) total += p;
  return kMassPercent[link] / total;
}

Section section(int link) {
  assert(link >= 0 && link < kLinkCount);
  return kSections[link];
}

}  // namespace poise::anthropometry
