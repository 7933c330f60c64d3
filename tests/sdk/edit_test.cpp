// Motion editing and transitions: the editing problem's whole-problem derivatives, short real
// edits checked by the independent validation (with the edited gravity), and bad parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "formulation/cleanup_problem.hpp"
#include "poise/edit.hpp"
#include "poise/transition.hpp"
#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/validation.hpp"
#include "sdk/default_retarget.hpp"
#include "sdk/derivative_check.hpp"
#include "solver/continuation.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

using poise::test_clips::defaultRetarget;
using poise::test_clips::window;

// A short standing window of the default clip, cleaned as a cycle that repeats in place
// (identity offset: a yaw offset would make standing a slow turn about a far centre): the
// start of every edit below.
struct Base {
  EditBase base;
  CleanupResult clean;
};
const Base& cleanedStandingCycle() {
  static const Base b = [] {
    const RetargetResult& r = defaultRetarget();
    SolveSettings o;
    o.physics.cyclic = true;
    o.offset_from_reference = false;
    Base out;
    out.clean = cleanup(r.rig, window(r.reference, 0, 6), o);
    out.base.targets = out.clean.reference;
    out.base.offset = out.clean.physics.offset;
    return out;
  }();
  return b;
}

void printIncrements(const EditResult& e) {
  for (const EditIncrement& i : e.increments)
    std::printf("slope %.1f heading %.1f stride %.3f frames %d: %d iterations, %.2f s, %s\n", i.params.slope_deg,
                i.params.heading_deg, i.params.stride_m, i.params.frames, i.iterations, i.seconds, solveStatusName(i.status));
}

void expectValid(const Rig& rig, const CleanupResult& res) {
  const ResidualReport rr = checkResiduals(rig, res.solution, res.physics);
  std::printf("residuals: force %.3g bw, torque %.3g bwm, gap %.3g mm, penetration %.3g mm, compl %.3g\n",
              rr.force_max_bw, rr.torque_max_bwm, rr.joint_gap_max_mm, rr.penetration_max_mm,
              rr.complementarity_max_reference);
  EXPECT_LT(rr.force_max_bw, 1e-3);
  EXPECT_LT(rr.torque_max_bwm, 1e-3);
  EXPECT_LT(rr.joint_gap_max_mm, 0.1);
  EXPECT_LT(rr.penetration_max_mm, 1.0);
  EXPECT_LT(rr.complementarity_max_reference, 1e-6);
}

}  // namespace

// The editing problem (relative objectives, COM over feet, knee, foot velocity, separations,
// a start other than the targets, an edited offset) has the exact sparse derivatives.
TEST(EditProblem, WholeProblemDerivativesWithEditingTerms) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 5);
  SolveSettings o;
  o.physics.cyclic = true;
  o.editing_objectives = true;
  o.weights.knee_direction = 1000.0;
  o.weights.foot_ground_velocity = 10.0;
  o.min_foot_separation_m = 0.1;
  o.min_hand_hip_separation_m = 0.1;
  o.weights.gap_angular_velocity = 0.1;
  o.target_frames = {1, 1, 0, 1, 1};
  o.physics.gravity = Eigen::Vector3d(0.0, -9.81 * std::cos(0.2), -9.81 * std::sin(0.2));
  CyclicOffset target_offset = cyclicOffsetFromReference(ref);
  CyclicOffset offset = target_offset;
  offset.yaw += 0.3;
  Solution start;
  start.trajectory = window(r.reference, 12, 5);
  formulation::Units units{8.0, 0.5, 0.025};
  formulation::CleanupProblem cp(r.rig, ref, o, units, offset, formulation::ProblemStart{&start, target_offset});
  cp.setPenalty(10.0);
  const nlp::Problem& p = cp.nlp();
  // Pose variables of every frame (the new terms read only those), sampled.
  test_clips::expectDerivativesMatchFiniteDifferences(p, 11, [&](std::mt19937&, int) {
    std::vector<int> cols;
    for (int t = 0; t < 5; ++t)
      for (int l : {kPelvis, kChest, kHandL, kThighR, kShinR, kFootR, kFootL})
        for (int i = 0; i < 7; i += 2) cols.push_back(cp.p(t, l) + i);
    return cols;
  });
  // The editing groups are there.
  std::vector<std::string> names;
  for (int g = 0; g < p.groupCount(); ++g) names.push_back(p.groupName(g));
  for (const char* want : {"com_over_feet", "knee_direction", "foot_ground_velocity", "gap_angular_velocity"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
}

// The load-spread term is the weighted sum over feet and frames of (lambda_c - mean)^2, in N:
// zero for a load spread evenly over a foot's corners, w (3/4) F^2 for a load F on one corner.
TEST(EditProblem, FootLoadSpreadWeighsHowUnevenlyAFootBears) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 4);
  SolveSettings o;
  o.physics.cyclic = true;
  o.weights.foot_load_spread = 1e-5;
  const formulation::Units units{8.0, 0.5, 0.025};
  const CyclicOffset off = cyclicOffsetFromReference(ref);
  formulation::CleanupProblem cp(r.rig, ref, o, units, off);
  const nlp::Problem& p = cp.nlp();
  int group = -1;
  for (int g = 0; g < p.groupCount(); ++g)
    if (p.groupName(g) == "foot_load_spread") group = g;
  ASSERT_GE(group, 0);
  std::vector<int> left;
  for (int k = 0; k < static_cast<int>(r.rig.contacts.size()); ++k)
    if (r.rig.contacts[k].link == kFootL) left.push_back(k);
  ASSERT_EQ(left.size(), 4u);
  std::vector<double> x = p.initial();
  auto setLoads = [&](const std::vector<double>& newtons) {
    for (int t = 0; t < cp.frames(); ++t)
      for (int k = 0; k < static_cast<int>(r.rig.contacts.size()); ++k) x[cp.contact(t, k) + formulation::kLambda] = 0.0;
    for (int i = 0; i < 4; ++i) x[cp.contact(1, left[i]) + formulation::kLambda] = newtons[i] / units.force();
  };
  setLoads({700.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(p.groupObjective(x.data(), group), 1e-5 * 0.75 * 700.0 * 700.0, 1e-9);
  setLoads({175.0, 175.0, 175.0, 175.0});
  EXPECT_NEAR(p.groupObjective(x.data(), group), 0.0, 1e-12);
  setLoads({350.0, 350.0, 0.0, 0.0});  // on an edge: two corners
  EXPECT_NEAR(p.groupObjective(x.data(), group), 1e-5 * 4 * 175.0 * 175.0, 1e-9);
  o.weights.foot_load_spread = 0.0;
  formulation::CleanupProblem without(r.rig, ref, o, units, off);
  for (int g = 0; g < without.nlp().groupCount(); ++g) EXPECT_NE(without.nlp().groupName(g), "foot_load_spread");
}

// With no edit and the start equal to the targets, the editing objective's tracking terms are
// zero at the start: the relative targets are consistent with the world ones.
TEST(EditProblem, RelativeTargetsVanishAtTheUneditedMotion) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 6);
  SolveSettings o;
  o.physics.cyclic = true;
  o.editing_objectives = true;
  const CyclicOffset off = cyclicOffsetFromReference(ref);
  formulation::CleanupProblem cp(r.rig, ref, o, formulation::Units{8.0, 0.5, 0.025}, off,
                                 formulation::ProblemStart{nullptr, off});
  const nlp::Problem& p = cp.nlp();
  for (int g = 0; g < p.groupCount(); ++g) {
    const std::string& name = p.groupName(g);
    if (name == "link_position" || name == "com_position" || name == "link_orientation" || name == "com_over_feet") {
      EXPECT_NEAR(p.groupObjective(p.initial().data(), g), 0.0, 1e-9) << name;
    }
  }
}

// The editing terms are blind to where the motion is; only the anchor (the first target
// frame's horizontal COM, at the start's) holds it, and it weighs like the COM term over every
// target frame: a horizontal shift d of the whole motion costs w_com T |d|^2 and leaves the
// COM-relative link positions as they were.
TEST(EditProblem, AnchorHoldsTheMotionWithTheWeightOfEveryTargetFrame) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 6);
  SolveSettings o;
  o.physics.cyclic = true;
  o.editing_objectives = true;
  o.target_frames = {1, 1, 0, 1, 1, 1};  // 5 target frames, the gap in the middle
  const CyclicOffset off = cyclicOffsetFromReference(ref);
  const formulation::Units units{8.0, 0.5, 0.025};
  formulation::CleanupProblem cp(r.rig, ref, o, units, off, formulation::ProblemStart{nullptr, off});
  const nlp::Problem& p = cp.nlp();
  int com = -1, pos = -1;
  for (int g = 0; g < p.groupCount(); ++g) {
    if (p.groupName(g) == "com_position") com = g;
    if (p.groupName(g) == "link_position") pos = g;
  }
  ASSERT_GE(com, 0);
  ASSERT_GE(pos, 0);
  std::vector<double> x = p.initial();
  const double before = p.groupObjective(x.data(), com);
  EXPECT_NEAR(before, 0.0, 1e-12);
  const Eigen::Vector3d d(0.06, 0.0, -0.08);  // 0.1 m sideways and back
  for (int t = 0; t < cp.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l)
      for (int i = 0; i < 3; ++i) x[cp.p(t, l) + i] += d[i] / units.length;
  EXPECT_NEAR(p.groupObjective(x.data(), com), o.weights.com_position * 5 * d.squaredNorm(), 1e-9);
  EXPECT_NEAR(p.groupObjective(x.data(), pos), 0.0, 1e-9);  // relative to the COM: unchanged
}

// Over frame pairs with a frame lacking targets, each joint's relative angular velocity is held
// to the start's: zero at the start; a held pose whose forearm turns by theta at one gap frame
// costs w (2 sin(theta/2) / dt)^2 for each of the two pairs it joins and each of the two joints
// it moves (elbow and wrist).
TEST(EditProblem, GapAngularVelocityHoldsTheGapToTheStartsMotion) {
  const RetargetResult& r = defaultRetarget();
  LinkTrajectory ref = window(r.reference, 10, 6);
  for (int t = 1; t < ref.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) ref.pose(t, l) = ref.pose(0, l);  // one pose, held
  SolveSettings o;
  o.editing_objectives = true;
  o.weights.gap_angular_velocity = 0.1;
  o.target_frames = {1, 1, 0, 0, 1, 1};  // gap pairs (1,2), (2,3), (3,4)
  const formulation::Units units{8.0, 0.5, 0.025};
  formulation::CleanupProblem cp(r.rig, ref, o, units, CyclicOffset{}, formulation::ProblemStart{nullptr, {}});
  const nlp::Problem& p = cp.nlp();
  int group = -1;
  for (int g = 0; g < p.groupCount(); ++g)
    if (p.groupName(g) == "gap_angular_velocity") group = g;
  ASSERT_GE(group, 0);
  std::vector<double> x = p.initial();
  EXPECT_NEAR(p.groupObjective(x.data(), group), 0.0, 1e-12);
  const double theta = 0.3;
  const Eigen::Quaterniond turned =
      ref.pose(2, kForearmL).q * Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()));
  const double qv[4] = {turned.w(), turned.x(), turned.y(), turned.z()};
  for (int i = 0; i < 4; ++i) x[cp.q(2, kForearmL) + i] = qv[i];
  const double w = 2.0 * std::sin(theta / 2.0) / ref.dt();
  EXPECT_NEAR(p.groupObjective(x.data(), group), 0.1 * 4 * w * w, 1e-9 * w * w);
  o.weights.gap_angular_velocity = 0.0;
  formulation::CleanupProblem without(r.rig, ref, o, units, CyclicOffset{}, formulation::ProblemStart{nullptr, {}});
  for (int g = 0; g < without.nlp().groupCount(); ++g) EXPECT_NE(without.nlp().groupName(g), "gap_angular_velocity");
}

TEST(Edit, TimeWarpAndBendKeepTheCycleBoundary) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory cycle = window(r.reference, 10, 12);
  CyclicOffset off;
  off.yaw = 0.2;
  off.translation = Eigen::Vector3d(0.3, 0, 0.9);
  const LinkTrajectory warped = timeWarpCycle(cycle, off, 18);
  ASSERT_EQ(warped.frames(), 18);
  EXPECT_LT((warped.pose(0, kPelvis).p - cycle.pose(0, kPelvis).p).norm(), 1e-12);
  // Bending by a new offset: frame 0 stays, and new(frame 0) continues from the last frame as
  // old(frame 0) did.
  Solution s;
  s.trajectory = cycle;
  s.joint_force.assign(12 * kJointCount, Eigen::Vector3d::Zero());
  s.joint_torque = s.joint_force;
  s.contact_force.assign(12 * r.rig.contacts.size(), Eigen::Vector3d::UnitY());
  CyclicOffset to = off;
  to.yaw += 0.5;
  to.translation = Eigen::Vector3d(-0.2, 0, 1.2);
  const Solution b = bendCycle(r.rig, s, off, to);
  EXPECT_LT((b.trajectory.pose(0, kHandL).p - cycle.pose(0, kHandL).p).norm(), 1e-12);
  const double gap_old = (off.apply(cycle.pose(0, kPelvis)).p - cycle.pose(11, kPelvis).p).norm();
  const double gap_new = (to.apply(b.trajectory.pose(0, kPelvis)).p - b.trajectory.pose(11, kPelvis).p).norm();
  EXPECT_NEAR(gap_old, gap_new, 0.05);
}

// A heading increment's start bends the cycle. The added turn is made about the planted foot,
// so a foot that bears weight in two successive frames moves between them exactly as far as
// it did unbent: the bend adds no sliding, which the exact penalty would charge at rho 1e7.
TEST(Edit, BendTurnsAboutThePlantedFoot) {
  const RetargetResult& r = defaultRetarget();
  const int T = 12, contacts = static_cast<int>(r.rig.contacts.size());
  Solution s;
  s.trajectory = window(r.reference, 10, T);
  s.joint_force.assign(T * kJointCount, Eigen::Vector3d::Zero());
  s.joint_torque = s.joint_force;
  s.contact_force.assign(T * contacts, Eigen::Vector3d::Zero());
  // Left foot planted in frames 0-5, right in 6-11, each corner a quarter of the weight.
  const double w = r.rig.total_mass * 9.81 / 4.0;
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < contacts; ++k)
      if (r.rig.contacts[k].link == (t < 6 ? kFootL : kFootR)) s.contact_force[t * contacts + k] = Eigen::Vector3d(0, w, 0);
  CyclicOffset from;
  from.translation = Eigen::Vector3d(0.0, 0.0, 0.4);
  CyclicOffset to = from;
  to.yaw = 0.3;
  const Solution b = bendCycle(r.rig, s, from, to);
  auto centre = [&](const Solution& m, int t, int foot) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < contacts; ++k)
      if (r.rig.contacts[k].link == foot) {
        const LinkPose& p = m.trajectory.pose(t, foot);
        c += 0.25 * (p.q * r.rig.contacts[k].body_point + p.p);
      }
    return c;
  };
  double turned = 0.0;
  for (int t = 0; t + 1 < T; ++t) {
    if (t == 5) continue;  // the change of feet
    const int foot = t < 6 ? kFootL : kFootR;
    const double own = (centre(s, t + 1, foot) - centre(s, t, foot)).norm();
    const double bent = (centre(b, t + 1, foot) - centre(b, t, foot)).norm();
    EXPECT_NEAR(bent, own, 1e-9) << "frame " << t;
    turned += std::abs(Eigen::AngleAxisd(b.trajectory.pose(t, kPelvis).q * s.trajectory.pose(t, kPelvis).q.conjugate()).angle());
  }
  EXPECT_GT(turned, 0.3);  // the frames did turn
  // Frame 0 stays; forces turn with their frame.
  EXPECT_LT((b.trajectory.pose(0, kHandL).p - s.trajectory.pose(0, kHandL).p).norm(), 1e-12);
  const Eigen::Quaterniond R = b.trajectory.pose(T - 1, kPelvis).q * s.trajectory.pose(T - 1, kPelvis).q.conjugate();
  for (int k = 0; k < contacts; ++k)
    EXPECT_LT((b.contact_force[(T - 1) * contacts + k] - R * s.contact_force[(T - 1) * contacts + k]).norm(), 1e-9);
}

// The offset's yaw turns about the world origin; stride and heading are about the cycle. A
// cycle standing metres from the origin must travel the stride asked for, half the turn off
// its own direction, however far away it stands.
TEST(Edit, EditedOffsetTurnsAboutTheCycleNotTheWorldOrigin) {
  const RetargetResult& r = defaultRetarget();
  EditBase base;
  base.targets = window(r.reference, 10, 12);
  for (int t = 0; t < base.targets.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) base.targets.pose(t, l).p += Eigen::Vector3d(3.0, 0.0, -2.0);
  Eigen::Vector3d c = base.targets.pose(0, kPelvis).p;
  c.y() = 0.0;
  base.offset.yaw = 0.03;
  base.offset.translation = c + Eigen::Vector3d(0.0, 0.0, 1.3) - base.offset.rotation() * c;
  EXPECT_NEAR(baseParameters(base).stride_m, 1.3, 1e-9);

  EditParameters p;
  p.heading_deg = 90.0;
  p.stride_m = 1.1;
  const CyclicOffset o = editedOffset(base, p);
  EXPECT_NEAR(o.yaw, 0.03 + M_PI / 2, 1e-12);
  const Eigen::Vector3d chord = o.rotation() * c + o.translation - c;
  EXPECT_NEAR(chord.y(), 0.0, 1e-12);
  EXPECT_NEAR(chord.x(), 1.1 * std::sin(M_PI / 4), 1e-9);
  EXPECT_NEAR(chord.z(), 1.1 * std::cos(M_PI / 4), 1e-9);
  // No edit: the clip's own offset.
  const CyclicOffset own = editedOffset(base, EditParameters{});
  EXPECT_NEAR((own.translation - base.offset.translation).norm(), 0.0, 1e-12);
}

// An edit of the cleaned standing cycle, solved (the caller checks its increments).
EditResult editStandingCycle(const EditOptions& o) {
  const Base& b = cleanedStandingCycle();
  EXPECT_TRUE(b.clean.solved()) << b.clean.message;
  const EditResult e = editCycle(defaultRetarget().rig, b.base, b.clean, EditParameters{}, o);
  printIncrements(e);
  EXPECT_EQ(e.result.status, SolveStatus::Solved) << e.result.message;
  return e;
}

// The edited motion is valid under the gravity it was solved for, not under the clip's own.
void expectValidOnlyUnderItsGravity(const CleanupResult& res, double slope_deg) {
  const Rig& rig = defaultRetarget().rig;
  EXPECT_NEAR(std::acos(-res.physics.gravity.normalized().y()) * 180.0 / M_PI, slope_deg, 1e-9);
  expectValid(rig, res);
  PhysicsSettings flat = res.physics;
  flat.gravity = Eigen::Vector3d(0, -9.81, 0);
  EXPECT_GT(checkResiduals(rig, res.solution, flat).force_max_bw, 1e-2);
}

TEST(Edit, SlopeEditSatisfiesTheCheckWithRotatedGravity) {
  EditOptions o;
  o.target.slope_deg = 5.0;
  const EditResult e = editStandingCycle(o);
  ASSERT_EQ(e.increments.size(), 1u);
  expectValidOnlyUnderItsGravity(e.result, 5.0);
}

TEST(Edit, HeadingEditChangesTheCyclicYawInIncrements) {
  const Base& b = cleanedStandingCycle();
  ASSERT_TRUE(b.clean.solved()) << b.clean.message;
  const Rig& rig = defaultRetarget().rig;
  // 10 degrees per 0.1 s cycle is already a brisk turn on the spot: in two increments.
  EditOptions o;
  o.target.heading_deg = 10.0;
  o.heading_step_deg = 5.0;
  const EditResult e = editCycle(rig, b.base, b.clean, EditParameters{}, o);
  printIncrements(e);
  EXPECT_EQ(e.result.status, SolveStatus::Solved) << e.result.message;
  ASSERT_EQ(e.increments.size(), 2u);  // 5 degrees each
  EXPECT_NEAR(e.increments[0].params.heading_deg, 5.0, 1e-9);
  EXPECT_NEAR((e.result.physics.offset.yaw - b.clean.physics.offset.yaw) * 180.0 / M_PI, 10.0, 1e-9);
  expectValid(rig, e.result);
  // The motion really turns: the pelvis's facing at the end of the cycle differs from its start
  // by about the edit plus the clip's own turn.
  const auto facing = [&](int t) {
    const Eigen::Vector3d f = e.result.solution.trajectory.pose(t, kPelvis).q * Eigen::Vector3d::UnitZ();
    return std::atan2(f.x(), f.z());
  };
  const int T = e.result.solution.trajectory.frames();
  EXPECT_GT(std::remainder(facing(T - 1) - facing(0), 2 * M_PI) * 180.0 / M_PI, 4.0);
}

TEST(Edit, CombinedSlopeAndHeadingEditMovesBothTogether) {
  // Slope 5 and heading 5 at once: the larger of 5/5 and 5/10 steps is one increment, both
  // parameters moving in it.
  EditOptions o;
  o.target.slope_deg = 5.0;
  o.target.heading_deg = 5.0;
  const EditResult e = editStandingCycle(o);
  ASSERT_EQ(e.increments.size(), 1u);
  EXPECT_NEAR(e.increments[0].params.slope_deg, 5.0, 1e-9);
  EXPECT_NEAR(e.increments[0].params.heading_deg, 5.0, 1e-9);
  EXPECT_NEAR(e.params.slope_deg, 5.0, 1e-9);
  EXPECT_NEAR(e.params.heading_deg, 5.0, 1e-9);
  const double own_yaw = cleanedStandingCycle().clean.physics.offset.yaw;
  EXPECT_NEAR((e.result.physics.offset.yaw - own_yaw) * 180.0 / M_PI, 5.0, 1e-9);
  expectValidOnlyUnderItsGravity(e.result, 5.0);
}

TEST(Edit, RefusesBadParameters) {
  // Parameters are checked before any solve: a start that was never solved will do.
  Base b;
  b.base.targets = window(defaultRetarget().reference, 0, 6);
  b.clean.physics.cyclic = true;
  b.clean.solution.trajectory = b.base.targets;
  const Rig& rig = defaultRetarget().rig;
  auto refused = [&](EditParameters p) {
    EditOptions o;
    o.target = p;
    EXPECT_THROW(editCycle(rig, b.base, b.clean, EditParameters{}, o), Error);
  };
  EditParameters p;
  p.slope_deg = std::nan("");
  refused(p);
  p = {};
  p.slope_deg = 75.0;
  refused(p);
  p = {};
  p.heading_deg = std::numeric_limits<double>::infinity();
  refused(p);
  p = {};
  p.stride_m = -1.0;
  refused(p);
  p = {};
  p.frames = 3;
  refused(p);
  // A non-cyclic start.
  CleanupResult open = b.clean;
  open.physics.cyclic = false;
  EXPECT_THROW(editCycle(rig, b.base, open, EditParameters{}, EditOptions{}), Error);
  EditOptions zero;
  zero.slope_step_deg = 0.0;
  EXPECT_THROW(editCycle(rig, b.base, b.clean, EditParameters{}, zero), Error);
}

TEST(Edit, AFailedIncrementIsRetriedHalfwayFromTheLastSolvedOne) {
  // Which failures: the continuation's rule, by the recorded step's Ipopt status.
  for (const char* s : {"Restoration_Failed", "Error_In_Step_Computation", "Diverging_Iterates",
                        "Infeasible_Problem_Detected", "Search_Direction_Becomes_Too_Small"})
    EXPECT_TRUE(solver::retryableIpoptStatus(s)) << s;
  for (const char* s : {"Maximum_Iterations_Exceeded", "User_Requested_Stop", "Solve_Succeeded", ""})
    EXPECT_FALSE(solver::retryableIpoptStatus(s)) << s;

  // Heading 0 -> 30 in three increments; the second (20) failed after 10 solved.
  auto at = [](double heading, double stride, int frames) {
    EditParameters p;
    p.heading_deg = heading;
    p.stride_m = stride;
    p.frames = frames;
    return p;
  };
  std::vector<EditParameters> plan{at(10, 1.2, 45), at(20, 1.3, 48), at(30, 1.4, 51)};
  int retries = 0;
  ASSERT_TRUE(solver::insertIncrementRetry(plan, 1, plan[0], retries));
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_DOUBLE_EQ(plan[1].heading_deg, 15.0);
  EXPECT_DOUBLE_EQ(plan[1].stride_m, 1.25);
  EXPECT_EQ(plan[1].frames, 47);  // 46.5 rounded away from zero
  EXPECT_DOUBLE_EQ(plan[2].heading_deg, 20.0);  // the failed value comes again after it
  // The halfway value failed too: halve again, from the same solved increment.
  ASSERT_TRUE(solver::insertIncrementRetry(plan, 1, plan[0], retries));
  EXPECT_DOUBLE_EQ(plan[1].heading_deg, 12.5);
  EXPECT_DOUBLE_EQ(plan[2].heading_deg, 15.0);
  EXPECT_FALSE(solver::insertIncrementRetry(plan, 1, plan[0], retries));  // two per gap
  EXPECT_EQ(plan.size(), 5u);
  retries = 0;  // a solved increment resets the count
  EXPECT_TRUE(solver::insertIncrementRetry(plan, 4, plan[3], retries));
  // A one-frame change of the cycle length has no halfway value.
  std::vector<EditParameters> frames{at(0, 1.2, 45), at(0, 1.2, 46)};
  retries = 0;
  EXPECT_FALSE(solver::insertIncrementRetry(frames, 1, frames[0], retries));
  EXPECT_EQ(frames.size(), 2u);
  EXPECT_FALSE(solver::insertIncrementRetry(frames, 2, frames[1], retries));  // past the end
}

TEST(Transition, SetupBlendsOverTheGapWithoutTargets) {
  const RetargetResult& r = defaultRetarget();
  TransitionOptions o = transitionOptions();
  o.gap_frames = 6;
  const LinkTrajectory a = window(r.reference, 0, 4), b = window(r.reference, 40, 4);
  const TransitionSetup s = transitionSetup(r.rig, a, b, o);
  ASSERT_EQ(s.frames.frames(), 14);
  int free = 0;
  for (char c : s.target_frames) free += c == 0;
  EXPECT_EQ(free, 6);
  EXPECT_EQ(s.target_frames[3], 1);
  EXPECT_EQ(s.target_frames[4], 0);
  EXPECT_EQ(s.target_frames[10], 1);
  // The blend starts near a's last pose and ends near b's first (placed) pose.
  EXPECT_LT((s.frames.pose(4, kHandL).p - s.frames.pose(3, kHandL).p).norm(), 0.1);
  EXPECT_LT((s.frames.pose(9, kHandL).p - s.frames.pose(10, kHandL).p).norm(), 0.1);
  TransitionOptions badgap = o;
  badgap.gap_frames = 0;
  EXPECT_THROW(transitionSetup(r.rig, a, b, badgap), Error);
}

TEST(Transition, ShortTransitionSolvesAndValidates) {
  const RetargetResult& r = defaultRetarget();
  TransitionOptions o = transitionOptions();
  o.gap_frames = 4;
  const CleanupResult res = transition(r.rig, window(r.reference, 0, 3), window(r.reference, 4, 3), o);
  EXPECT_EQ(res.status, SolveStatus::Solved) << res.message;
  expectValid(r.rig, res);
}
