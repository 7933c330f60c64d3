// Where every variable and constraint row of the cleanup NLP lives. Variables are stored frame
// by frame: the 20 link poses (p, q), the 19 joint wrenches (f, tau), then the contact block
// of each foot corner. Rows come in blocks, in this order: kinematics (frame by frame),
// dynamics (frame by frame), contacts (frame by frame, corner by corner), minimum separations.
#pragma once
#include <vector>

#include "poise/settings.hpp"

namespace poise::formulation {

// Per contact corner and frame: lambda, beta_1..4 (d = +X, -X, +Z, -Z), gamma, then the slacks
// s_gap, s_1..4, s_mu.
constexpr int kContactVars = 12;
constexpr int kLambda = 0, kBeta = 1, kGamma = 5, kSlackGap = 6, kSlackSlip = 7, kSlackCone = 11;
// The complementarity pairs of a corner: lambda-s_gap, beta_i-s_i, gamma-s_mu.
constexpr int kPairsPerCorner = 6;

// A lower bound on the distance between two link COMs, at every frame.
struct MinimumSeparation {
  int a, b;
  double distance_m;
};
// The separations the options ask for, in the order of their row blocks.
std::vector<MinimumSeparation> minimumSeparations(const SolveSettings& options);

class ProblemLayout {
 public:
  ProblemLayout(const Rig& rig, int frames, const SolveSettings& options);

  int frames() const { return frames_; }
  int contacts() const { return contacts_; }
  bool cyclic() const { return cyclic_; }
  // Index of frame t within the cycle (t in -1..T for neighbours of a cyclic clip).
  int wrap(int t) const { return (t + frames_) % frames_; }

  int variableCount() const { return frames_ * vars_per_frame_; }
  int p(int t, int l) const { return t * vars_per_frame_ + 7 * l; }
  int q(int t, int l) const { return p(t, l) + 3; }
  int f(int t, int j) const { return t * vars_per_frame_ + 7 * kLinkCount + 6 * j; }
  int tau(int t, int j) const { return f(t, j) + 3; }
  int contact(int t, int k) const { return t * vars_per_frame_ + 7 * kLinkCount + 6 * kJointCount + kContactVars * k; }

  // Frames with Newton-Euler rows: every frame of a cycle; an open clip's inner frames.
  int firstDynamicFrame() const { return cyclic_ ? 0 : 1; }
  int endDynamicFrame() const { return cyclic_ ? frames_ : frames_ - 1; }
  // Successive quaternions t, t+1 are tied (same hemisphere) except after an open clip's end.
  bool hasNextFrame(int t) const { return t + 1 < frames_ || cyclic_; }

  int rowCount() const { return separation_base_ + separations_ * frames_; }
  // Kinematics, per frame: per link its unit-quaternion row then (hasNextFrame) its hemisphere
  // row; the root's orientation limit; per joint its orientation limit then 3 alignment rows.
  int unitQuaternionRow(int t, int l) const { return kinematicsBase(t) + l * (hasNextFrame(t) ? 2 : 1); }
  int hemisphereRow(int t, int l) const { return unitQuaternionRow(t, l) + 1; }
  int rootOrientationRow(int t) const { return kinematicsBase(t) + kLinkCount * (hasNextFrame(t) ? 2 : 1); }
  int jointOrientationRow(int t, int j) const { return rootOrientationRow(t) + 1 + 4 * j; }
  int jointAlignmentRows(int t, int j) const { return jointOrientationRow(t, j) + 1; }
  // Dynamics, per dynamic frame and link: 3 Newton rows, then 3 Euler rows.
  int newtonRows(int t, int l) const { return dynamics_base_ + (t - firstDynamicFrame()) * 6 * kLinkCount + 6 * l; }
  int eulerRows(int t, int l) const { return newtonRows(t, l) + 3; }
  // Contacts, per frame and corner: the gap row, 4 slip rows, the cone row, then (relaxation
  // only) one row per complementarity product.
  int gapRow(int t, int k) const { return contact_base_ + (t * contacts_ + k) * rows_per_corner_; }
  int slipRows(int t, int k) const { return gapRow(t, k) + 1; }
  int coneRow(int t, int k) const { return gapRow(t, k) + 5; }
  int productRow(int t, int k, int pair) const { return gapRow(t, k) + 6 + pair; }
  // Minimum separations: one row per frame for each of minimumSeparations().
  int separationRow(int s, int t) const { return separation_base_ + s * frames_ + t; }

 private:
  int kinematicsBase(int t) const { return t * (2 * kLinkCount + 1 + 4 * kJointCount); }

  int frames_ = 0, contacts_ = 0, vars_per_frame_ = 0;
  bool cyclic_ = false;
  int rows_per_corner_ = 0, separations_ = 0;
  int dynamics_base_ = 0, contact_base_ = 0, separation_base_ = 0;
};

}  // namespace poise::formulation
