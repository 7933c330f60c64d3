// The cleanup NLP (DESIGN.md 3, 3a) in characteristic units: its variable layout, the terms it
// lists, and the map from a solution vector back to a physical Solution in SI units.
#pragma once
#include <vector>

#include "formulation/quat.hpp"
#include "nlp/problem.hpp"
#include "poise/scaling.hpp"
#include "poise/settings.hpp"

namespace poise::formulation {

struct Units {
  double mass = 1.0, length = 1.0, time = 1.0;
  double force() const { return mass * length / (time * time); }
  double torque() const { return force() * length; }
  double velocity() const { return length / time; }
};

// The chapter's rounded characteristic units (section 4.6.4). Complementarity products, and so
// the penalty weights and relaxation bounds of its schedules, are expressed in these units.
constexpr Units kReferenceUnits{8.0, 0.5, 0.025};

// Per contact corner and frame: lambda, beta_1..4 (d = +X, -X, +Z, -Z), gamma, then the slacks
// s_gap, s_1..4, s_mu.
constexpr int kContactVars = 12;
// Tangent directions of the friction pyramid, in the order of the beta variables.
inline const Eigen::Vector3d kTangent[4] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                            Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
constexpr int kLambda = 0, kBeta = 1, kGamma = 5, kSlackGap = 6, kSlackSlip = 7, kSlackCone = 11;

// Where an editing solve starts: a motion with its forces (SI), on which the search limits are
// centred and from which the heading frames of the editing objectives are taken. Without
// one, the reference is the start (physical processing).
struct ProblemStart {
  const Solution* solution = nullptr;
  CyclicOffset target_offset;  // the targets' own offset between cycles (editing objectives)
};

// Heading rotation (about vertical) of each frame: the whole-body COM velocity's direction,
// blended towards the pelvis's facing when the COM moves slower than 0.3 m/s.
std::vector<Eigen::Quaterniond> headingFrames(const Rig& rig, const LinkTrajectory& motion, bool cyclic,
                                              const CyclicOffset& offset);

class CleanupProblem {
 public:
  // `reference` holds exactly the frames to optimize (the targets); `offset` is used when
  // physics.cyclic.
  CleanupProblem(const Rig& rig, const LinkTrajectory& reference, const CleanupOptions& options, const Units& units,
                 const CyclicOffset& offset, const ProblemStart& start = {});

  nlp::Problem& nlp() { return nlp_; }
  const nlp::Problem& nlp() const { return nlp_; }
  int frames() const { return frames_; }

  void setPenalty(double rho);        // exact penalty weight (solver units)
  // Warm start of the next penalty step: the penalty's gradient with respect to each pair
  // variable is rho k x_partner, so raising rho by `delta` would break dual feasibility at the
  // previous optimum; adding delta k x_partner to each pair variable's lower-bound multiplier
  // keeps it (all pair variables are bounded below by 0 and the penalty is their only cost).
  void shiftPenaltyMultipliers(double delta, const std::vector<double>& x, std::vector<double>& z_lower) const;
  void setRelaxation(double alpha);   // bound on each product (solver units)
  // Largest complementarity product at x, solver units.
  double complementarityMax(const double* x) const;
  Solution solution(const double* x) const;

  int p(int t, int l) const { return frameBase(t) + 7 * l; }
  int q(int t, int l) const { return p(t, l) + 3; }
  int f(int t, int j) const { return frameBase(t) + 7 * kLinkCount + 6 * j; }
  int tau(int t, int j) const { return f(t, j) + 3; }
  int contact(int t, int k) const { return frameBase(t) + 7 * kLinkCount + 6 * kJointCount + kContactVars * k; }

 private:
  int frameBase(int t) const { return t * vars_per_frame_; }
  int wrap(int t) const { return (t + frames_) % frames_; }
  FrameMap mapFor(int t) const;  // for a neighbour index t in -1..T
  void addVariables();
  void addKinematics();
  void addDynamics(int t);
  void addContacts(int t);
  void addObjective();
  void addEditingObjective(int g_pos, int g_com, int g_ori, int g_ang);
  void addSynthesisTerms();
  // |w_rel - target|^2 for `joint` over frames t, t+1 (wrapped), w_rel its child's angular
  // velocity relative to its parent: the editing term and the gap term.
  void addRelativeAngularVelocity(int t, const RigJoint& joint, const Eigen::Vector3d& target, int group);
  bool hasTarget(int t) const {
    return options_.target_frames.empty() || (t >= 0 && t < static_cast<int>(options_.target_frames.size()) &&
                                              options_.target_frames[t] != 0);
  }

  const Rig& rig_;
  const LinkTrajectory& ref_;
  LinkTrajectory init_;       // the start: the reference, or ProblemStart's motion
  const Solution* start_ = nullptr;
  CyclicOffset target_offset_;
  CleanupOptions options_;
  Units units_;
  CyclicOffset offset_;
  int frames_ = 0;
  int contacts_ = 0;
  int vars_per_frame_ = 0;
  double dt_ = 0.0;  // scaled
  nlp::Problem nlp_;
  int penalty_group_ = -1;
  struct Pair {
    int a, b;     // the two variables
    double k;     // converts their product into reference units
    int row;      // relaxation: the row bounded by alpha / k; -1 for the penalty
  };
  std::vector<Pair> complementarity_pairs_;
};

}  // namespace poise::formulation
