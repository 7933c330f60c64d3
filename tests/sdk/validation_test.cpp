#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "poise/error.hpp"
#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "poise/solution.hpp"
#include "poise/validation.hpp"

using namespace poise;

namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr double kPi = 3.14159265358979323846;

// The rest pose moved rigidly: at time s the whole-body COM is at com(s) and the body has the
// orientation rotation(s) about it.
template <class Com, class Rotation>
LinkTrajectory rigidMotion(const Rig& rig, int frames, Com com, Rotation rotation) {
  LinkTrajectory motion(frames, kDt);
  const Eigen::Vector3d c0 = rig.restCom();
  for (int t = 0; t < frames; ++t) {
    const double s = t * kDt;
    const Eigen::Quaterniond q = rotation(s);
    for (int l = 0; l < kLinkCount; ++l) motion.pose(t, l) = {com(s) + q * (rig.links[l].rest_com - c0), q};
  }
  return motion;
}

// The rest pose (soles on y = 0), shifted, held still.
LinkTrajectory standing(const Rig& rig, int frames, const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d c = rig.restCom() + shift;
  return rigidMotion(rig, frames, [&](double) { return c; },
                     [](double) { return Eigen::Quaterniond::Identity(); });
}

// Frame t = step^t(start): a rigid body walking along a straight line or a circle.
LinkTrajectory walking(const Rig& rig, int frames, const CyclicOffset& step, const Eigen::Vector3d& lift) {
  LinkTrajectory motion(frames, kDt);
  RigPose pose = restPose(rig);
  for (LinkPose& p : pose) p.p += lift;
  for (int t = 0; t < frames; ++t) {
    motion.setFrame(t, pose);
    for (LinkPose& p : pose) p = step.apply(p);
  }
  return motion;
}

Solution withoutForces(const Rig& rig, const LinkTrajectory& motion) {
  Solution s;
  s.trajectory = motion;
  s.joint_force.assign(size_t(motion.frames()) * kJointCount, Eigen::Vector3d::Zero());
  s.joint_torque = s.joint_force;
  s.contact_force.assign(size_t(motion.frames()) * rig.contacts.size(), Eigen::Vector3d::Zero());
  return s;
}

// The test's own dynamics of link l at frame t (1..T-2): the force m (a - g) and the rate of
// change of angular momentum that its motion needs.
struct Needs {
  Eigen::Vector3d force, momentum_rate;
};

Eigen::Vector3d momentum(const Rig& rig, const LinkTrajectory& m, int t, int l) {
  const Eigen::Quaterniond &q0 = m.pose(t, l).q, &q1 = m.pose(t + 1, l).q;
  const Eigen::Vector3d w = 2.0 / kDt * (q1 * q0.conjugate()).vec();
  const Eigen::Matrix3d R = q0.toRotationMatrix();
  return R * rig.links[l].inertia * R.transpose() * w;
}

Needs needs(const Rig& rig, const LinkTrajectory& m, int t, int l, const Eigen::Vector3d& g) {
  const Eigen::Vector3d a = (m.pose(t + 1, l).p - 2.0 * m.pose(t, l).p + m.pose(t - 1, l).p) / (kDt * kDt);
  return {rig.links[l].mass * (a - g), (momentum(rig, m, t, l) - momentum(rig, m, t - 1, l)) / kDt};
}

bool inSubtree(const Rig& rig, int link, int top) {
  for (int k = link; k >= 0; k = rig.links[k].parent)
    if (k == top) return true;
  return false;
}

// Joint forces that balance every link but the pelvis exactly: joint j carries everything its
// child's subtree needs, f = sum F, tau = sum [dh/dt + (p - J) x F] about the joint point J.
Solution balanced(const Rig& rig, const LinkTrajectory& m, const Eigen::Vector3d& g) {
  Solution s = withoutForces(rig, m);
  for (int t = 1; t + 1 < m.frames(); ++t)
    for (int j = 0; j < kJointCount; ++j) {
      const Eigen::Vector3d J = jointPositionFromChild(rig, m.frame(t), j);
      Eigen::Vector3d f = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
      for (int l = 0; l < kLinkCount; ++l)
        if (inSubtree(rig, l, rig.joints[j].child)) {
          const Needs n = needs(rig, m, t, l, g);
          f += n.force;
          tau += n.momentum_rate + (m.pose(t, l).p - J).cross(n.force);
        }
      s.joint_force[t * kJointCount + j] = f;
      s.joint_torque[t * kJointCount + j] = tau;
    }
  return s;
}

// What is left for the pelvis: the whole body's moment imbalance about the pelvis COM.
Eigen::Vector3d rootImbalance(const Rig& rig, const LinkTrajectory& m, int t, const Eigen::Vector3d& g) {
  Eigen::Vector3d M = Eigen::Vector3d::Zero();
  for (int l = 0; l < kLinkCount; ++l) {
    const Needs n = needs(rig, m, t, l, g);
    M += n.momentum_rate + (m.pose(t, l).p - m.pose(t, kPelvis).p).cross(n.force);
  }
  return M;
}

// Free fall from 3 m while spinning about a tilted axis: every link is accelerated by its
// neighbours (centripetal forces, gyroscopic torques), the whole body by gravity alone.
LinkTrajectory spinningFall(const Rig& rig, int frames, const Eigen::Vector3d& g) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 1.0, 0.5).normalized();
  const Eigen::Vector3d start(0.1, 3.0, 0.2), velocity(0.4, 1.0, -0.3);
  return rigidMotion(
      rig, frames,
      [&](double s) -> Eigen::Vector3d { return start + s * velocity + (0.5 * s * s) * g; },
      [&](double s) {
        return Eigen::Quaterniond(Eigen::AngleAxisd(2.5 * s, axis)) *
               Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
      });
}

double maxNorm(const std::vector<Eigen::Vector3d>& v) {
  double m = 0.0;
  for (const Eigen::Vector3d& x : v) m = std::max(m, x.norm());
  return m;
}

}  // namespace

TEST(ValidationResiduals, ExactJointForcesLeaveOnlyTheWholeBodyImbalance) {
  const Rig rig = defaultRig();
  const PhysicsSettings physics;
  const LinkTrajectory motion = spinningFall(rig, 10, physics.gravity);
  const Solution solution = balanced(rig, motion, physics.gravity);
  ASSERT_GT(maxNorm(solution.joint_force), 10.0) << "the motion should need real joint forces";
  ASSERT_GT(maxNorm(solution.joint_torque), 1.0);

  const ResidualReport r = checkResiduals(rig, solution, physics);
  ASSERT_EQ(r.force_max_per_link_n.size(), size_t(kLinkCount));
  for (int l = 0; l < kLinkCount; ++l) {
    EXPECT_LT(r.force_max_per_link_n[l], 1e-6) << linkName(l);  // free fall: the pelvis too
    if (l != kPelvis) {
      EXPECT_LT(r.torque_max_per_link_nm[l], 1e-6) << linkName(l);
    }
  }
  EXPECT_LT(r.whole_body_force_max_n, 1e-6);
  EXPECT_LT(r.joint_gap_max_mm, 1e-9);

  // The pelvis is left with the whole body's moment imbalance (a body spinning about a
  // non-principal axis needs a torque); the hand of god measures the same from the motion
  // alone, about the whole-body COM (the same point's moment, since the net force is zero).
  const HandOfGod hog = handOfGod(rig, motion, physics);
  ASSERT_EQ(hog.torque_bwm.size(), 8u);
  const double bw = rig.total_mass * physics.gravity.norm();
  double worst = 0.0;
  for (int t = 1; t <= 8; ++t) {
    const double imbalance = rootImbalance(rig, motion, t, physics.gravity).norm();
    worst = std::max(worst, imbalance);
    EXPECT_NEAR(hog.torque_bwm[t - 1] * bw, imbalance, 1e-6) << "frame " << t;
    EXPECT_LT(hog.force_bw[t - 1], 1e-9);
  }
  EXPECT_GT(worst, 0.05);
  EXPECT_NEAR(r.torque_max_per_link_nm[kPelvis], worst, 1e-6);
  EXPECT_NEAR(r.torque_max_nm, worst, 1e-6);
  EXPECT_NEAR(r.torque_max_bwm, worst / bw, 1e-9);
}

TEST(ValidationResiduals, PerturbedForcesShowUpWhereTheyAct) {
  const Rig rig = defaultRig();
  const PhysicsSettings physics;
  const LinkTrajectory motion = spinningFall(rig, 8, physics.gravity);
  const Solution exact = balanced(rig, motion, physics.gravity);
  const int t = 4, elbow = kForearmL - 1;
  const int child = rig.joints[elbow].child, parent = rig.joints[elbow].parent;
  const Eigen::Matrix3d Rc = motion.pose(t, child).q.toRotationMatrix();
  const Eigen::Matrix3d Ra = motion.pose(t, parent).q.toRotationMatrix();

  {  // 1 N more at the elbow: both arm links are off by 1 N and by its moment arm
    Solution s = exact;
    const Eigen::Vector3d df(0.0, 0.0, 1.0);
    s.joint_force[t * kJointCount + elbow] += df;
    const ResidualReport r = checkResiduals(rig, s, physics);
    EXPECT_NEAR(r.force_max_n, 1.0, 1e-6);
    EXPECT_NEAR(r.force_max_per_link_n[child], 1.0, 1e-6);
    EXPECT_NEAR(r.force_max_per_link_n[parent], 1.0, 1e-6);
    EXPECT_LT(r.force_max_per_link_n[kChest], 1e-6);
    EXPECT_LT(r.whole_body_force_max_n, 1e-6);  // joint forces cancel in the whole body
    EXPECT_NEAR(r.torque_max_per_link_nm[child], (Rc * rig.joints[elbow].anchor_child).cross(df).norm(), 1e-6);
    EXPECT_NEAR(r.torque_max_per_link_nm[parent], (Ra * rig.joints[elbow].anchor_parent).cross(df).norm(), 1e-6);
  }
  {  // a pure torque acts on both sides, opposite
    Solution s = exact;
    s.joint_torque[t * kJointCount + elbow] += Eigen::Vector3d(0.5, 0.0, 0.0);
    const ResidualReport r = checkResiduals(rig, s, physics);
    EXPECT_NEAR(r.torque_max_per_link_nm[child], 0.5, 1e-6);
    EXPECT_NEAR(r.torque_max_per_link_nm[parent], 0.5, 1e-6);
    EXPECT_LT(r.force_max_n, 1e-6);
  }
  {  // a ground force on a corner is external: it unbalances the foot and the whole body
    Solution s = exact;
    const int k = 0, foot = rig.contacts[k].link;
    const Eigen::Vector3d f(0.0, 5.0, 0.0);
    s.contact_force[t * rig.contacts.size() + k] = f;
    const ResidualReport r = checkResiduals(rig, s, physics);
    EXPECT_NEAR(r.force_max_per_link_n[foot], 5.0, 1e-6);
    EXPECT_NEAR(r.whole_body_force_max_n, 5.0, 1e-6);
    const Eigen::Vector3d lever = motion.pose(t, foot).q * rig.contacts[k].body_point;
    EXPECT_NEAR(r.torque_max_per_link_nm[foot], lever.cross(f).norm(), 1e-6);
  }
  {  // frame 0 is not a dynamics frame of a non-cyclic motion
    Solution s = exact;
    s.joint_force[elbow] += Eigen::Vector3d(100.0, 0.0, 0.0);
    EXPECT_LT(checkResiduals(rig, s, physics).force_max_n, 1e-6);
  }
}

TEST(ValidationResiduals, GravityIsWhatAnUnsupportedBodyLacks) {
  const Rig rig = defaultRig();
  const ResidualReport r = checkResiduals(rig, withoutForces(rig, standing(rig, 4)), PhysicsSettings{});
  double heaviest = 0.0;
  for (const RigLink& l : rig.links) heaviest = std::max(heaviest, l.mass * 9.81);
  EXPECT_NEAR(r.force_max_n, heaviest, 1e-9);
  EXPECT_NEAR(r.whole_body_force_max_n, rig.total_mass * 9.81, 1e-9);
  EXPECT_LT(r.torque_max_nm, 1e-12);
}

TEST(ValidationResiduals, JointGapOfAMovedLink) {
  const Rig rig = defaultRig();
  Solution s = withoutForces(rig, standing(rig, 3));
  EXPECT_LT(checkResiduals(rig, s, {}).joint_gap_max_mm, 1e-9);
  s.trajectory.pose(1, kHandL).p.x() += 0.003;
  EXPECT_NEAR(checkResiduals(rig, s, {}).joint_gap_max_mm, 3.0, 1e-9);
}

TEST(ValidationResiduals, PenetrationBelowTheGround) {
  const Rig rig = defaultRig();
  EXPECT_LT(checkResiduals(rig, withoutForces(rig, standing(rig, 3)), {}).penetration_max_mm, 1e-9);
  const Solution low = withoutForces(rig, standing(rig, 3, Eigen::Vector3d(0.0, -0.004, 0.0)));
  EXPECT_NEAR(checkResiduals(rig, low, {}).penetration_max_mm, 4.0, 1e-9);
}

TEST(ValidationResiduals, FrictionConeViolation) {
  const Rig rig = defaultRig();
  PhysicsSettings physics;
  physics.friction = 0.05;
  Solution s = withoutForces(rig, standing(rig, 3));
  s.contact_force[1] = Eigen::Vector3d(10.0, 100.0, 0.0);  // frame 0, corner 1
  EXPECT_NEAR(checkResiduals(rig, s, physics).friction_cone_max_n, 5.0, 1e-9);
  s.contact_force[1] = Eigen::Vector3d(0.0, -3.0, 0.0);  // pulling on the ground
  EXPECT_NEAR(checkResiduals(rig, s, physics).friction_cone_max_n, 3.0, 1e-12);
  s.contact_force[1] = Eigen::Vector3d(2.0, 100.0, -2.0);  // inside the pyramid
  EXPECT_EQ(checkResiduals(rig, s, physics).friction_cone_max_n, 0.0);
  // Inside the round cone (|f_t| = 4.95 N < 5 N) but outside the pyramid the solver uses
  // (|f_x| + |f_z| = 7 N).
  s.contact_force[1] = Eigen::Vector3d(3.5, 100.0, 3.5);
  EXPECT_NEAR(checkResiduals(rig, s, physics).friction_cone_max_n, 2.0, 1e-9);
}

TEST(ValidationResiduals, ComplementarityOfGapAndOfSlip) {
  const Rig rig = defaultRig();
  const size_t K = rig.contacts.size();
  {  // 100 N on a corner 1 cm above the ground
    Solution s = withoutForces(rig, standing(rig, 3, Eigen::Vector3d(0.0, 0.01, 0.0)));
    s.contact_force[2 * K + 3] = Eigen::Vector3d(0.0, 100.0, 0.0);
    EXPECT_NEAR(checkResiduals(rig, s, {}).complementarity_gap_max, 1.0, 1e-9);
  }
  {  // sliding at 0.1 m/s with friction inside the cone, then on its edge
    const CyclicOffset step{0.0, Eigen::Vector3d(0.1 * kDt, 0.0, 0.0)};
    Solution s = withoutForces(rig, walking(rig, 3, step, Eigen::Vector3d::Zero()));
    s.contact_force[2 * K + 5] = Eigen::Vector3d(0.0, 100.0, 0.0);
    const ResidualReport r = checkResiduals(rig, s, {});
    EXPECT_NEAR(r.complementarity_slip_max, 0.1 * 100.0, 1e-9);
    EXPECT_LT(r.complementarity_gap_max, 1e-12);
    s.contact_force[2 * K + 5] = Eigen::Vector3d(-100.0, 100.0, 0.0);
    EXPECT_LT(checkResiduals(rig, s, {}).complementarity_slip_max, 1e-9);
  }
}

TEST(ValidationResiduals, MismatchedForceArraysAreRejected) {
  const Rig rig = defaultRig();
  Solution s = withoutForces(rig, standing(rig, 3));
  s.contact_force.pop_back();
  EXPECT_THROW(checkResiduals(rig, s, {}), Error);
}

TEST(ValidationHandOfGod, StandingNeedsNoneFloatingNeedsBodyWeight) {
  const Rig rig = defaultRig();
  const PhysicsSettings physics;
  const HandOfGod still = handOfGod(rig, standing(rig, 6), physics);
  ASSERT_EQ(still.force_bw.size(), 4u);
  EXPECT_LT(still.force_max_bw, 1e-3);
  EXPECT_LT(still.torque_max_bwm, 1e-3);

  // Anywhere on the ground, facing anywhere.
  const CyclicOffset elsewhere{2.0, Eigen::Vector3d(1.5, 0.0, -2.0)};
  LinkTrajectory moved = standing(rig, 6);
  for (int t = 0; t < moved.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) moved.pose(t, l) = elsewhere.apply(moved.pose(t, l));
  const HandOfGod there = handOfGod(rig, moved, physics);
  EXPECT_LT(there.force_max_bw, 1e-3);
  EXPECT_LT(there.torque_max_bwm, 1e-3);

  const HandOfGod floating = handOfGod(rig, standing(rig, 6, Eigen::Vector3d(0.0, 0.5, 0.0)), physics);
  ASSERT_EQ(floating.force_bw.size(), 4u);
  for (double f : floating.force_bw) EXPECT_NEAR(f, 1.0, 1e-6);
  EXPECT_NEAR(floating.force_mean_bw, 1.0, 1e-6);
  EXPECT_LT(floating.torque_max_bwm, 1e-9);
}

TEST(ValidationHandOfGod, FrictionLimitsTheHorizontalPush) {
  // Standing still while gravity pulls sideways at 0.5 g as well (like being accelerated
  // along +X). Without friction the corners push only vertically: they can carry the weight
  // and balance the moment (the COM is over the feet) but the 0.5 bw sideways is left over.
  // A wider cone contains a narrower one, so more friction never needs more hand of god.
  const Rig rig = defaultRig();
  PhysicsSettings physics;
  physics.gravity = Eigen::Vector3d(-0.5 * 9.81, -9.81, 0.0);
  const double bw = rig.total_mass * physics.gravity.norm();
  physics.friction = 0.0;
  const HandOfGod frictionless = handOfGod(rig, standing(rig, 4), physics);
  EXPECT_NEAR(frictionless.force_max_bw * bw, rig.total_mass * 0.5 * 9.81, 1e-6);
  EXPECT_LT(frictionless.torque_max_bwm, 1e-9);
  physics.friction = 0.2;
  const HandOfGod slippery = handOfGod(rig, standing(rig, 4), physics);
  physics.friction = 1.0;
  const HandOfGod grippy = handOfGod(rig, standing(rig, 4), physics);
  EXPECT_LT(slippery.force_max_bw, frictionless.force_max_bw - 0.05);
  EXPECT_LT(grippy.force_max_bw, slippery.force_max_bw - 0.05);
}

TEST(CyclicOffset, AppliesYawThenTranslationAndInverts) {
  const CyclicOffset h{kPi / 2.0, Eigen::Vector3d(1.0, 0.0, 2.0)};
  const LinkPose x{Eigen::Vector3d(1.0, 0.5, 0.0), Eigen::Quaterniond::Identity()};
  const LinkPose y = h.apply(x);
  EXPECT_LT((y.p - Eigen::Vector3d(1.0, 0.5, 1.0)).norm(), 1e-12);  // +X turns to -Z about +Y
  EXPECT_LT(y.q.angularDistance(h.rotation()), 1e-12);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 10; ++i) {
    const LinkPose p{Eigen::Vector3d(u(rng), u(rng), u(rng)),
                     Eigen::Quaterniond(Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()))};
    const LinkPose back = h.applyInverse(h.apply(p));
    EXPECT_LT((back.p - p.p).norm(), 1e-12);
    EXPECT_LT(back.q.angularDistance(p.q), 1e-9);
  }
}

TEST(CyclicResiduals, StraightUniformWalkIsBalancedAcrossTheWrap) {
  // Weightless, at constant velocity, without forces: balanced at every frame, including the
  // wrap-around ones, only if frames -1 and T come through the right offset.
  const Rig rig = defaultRig();
  const int T = 12;
  const Eigen::Vector3d v(0.3, 0.0, 1.2);
  PhysicsSettings physics;
  physics.gravity.setZero();
  physics.cyclic = true;
  physics.offset.translation = T * kDt * v;
  const Solution s = withoutForces(rig, walking(rig, T, {0.0, kDt * v}, Eigen::Vector3d::Zero()));
  const ResidualReport r = checkResiduals(rig, s, physics);
  EXPECT_LT(r.force_max_n, 1e-9);
  EXPECT_LT(r.torque_max_nm, 1e-9);
  EXPECT_EQ(r.force_max_bw, 0.0);  // no body weight to compare with

  physics.offset.translation *= 0.5;  // half a cycle short: a jolt at the wrap
  EXPECT_GT(checkResiduals(rig, s, physics).force_max_n, 100.0);
}

TEST(CyclicResiduals, TurningWalkWrapsLikeEveryOtherFrame) {
  // Each frame is the previous one turned by a step yaw and moved: every frame's residual is a
  // rotated copy of every other's, so the cyclic maxima (wrap frames included) must equal
  // the non-cyclic ones.
  const Rig rig = defaultRig();
  const int T = 12;
  const CyclicOffset step{0.05, Eigen::Vector3d(0.01, 0.0, 0.02)};
  const LinkTrajectory motion = walking(rig, T, step, Eigen::Vector3d(0.0, 0.3, 0.0));
  PhysicsSettings physics;
  const ResidualReport open = checkResiduals(rig, withoutForces(rig, motion), physics);
  LinkPose origin;
  for (int t = 0; t < T; ++t) origin = step.apply(origin);  // the offset of T steps
  physics.cyclic = true;
  physics.offset = {T * step.yaw, origin.p};
  const ResidualReport closed = checkResiduals(rig, withoutForces(rig, motion), physics);
  ASSERT_GT(open.torque_max_nm, 1e-3);
  for (int l = 0; l < kLinkCount; ++l) {
    EXPECT_NEAR(closed.force_max_per_link_n[l], open.force_max_per_link_n[l], 1e-8) << linkName(l);
    EXPECT_NEAR(closed.torque_max_per_link_nm[l], open.torque_max_per_link_nm[l], 1e-8) << linkName(l);
  }

  // A full extra turn flips the quaternion's sign, not the orientation: nothing changes.
  physics.offset.yaw += 2.0 * kPi;
  EXPECT_NEAR(checkResiduals(rig, withoutForces(rig, motion), physics).torque_max_nm, closed.torque_max_nm, 1e-8);

  // The hand of god wraps the same way: a floating turning walk needs about its weight.
  const HandOfGod hog = handOfGod(rig, motion, physics);
  ASSERT_EQ(hog.force_bw.size(), size_t(T));
  for (double f : hog.force_bw) EXPECT_NEAR(f, hog.force_bw[0], 1e-9);
}

// Frames: both feet evenly loaded; left on one corner, right on two; left below a tenth of body
// weight (not stance), right lifted.
TEST(ValidationFootLoad, SharesOfTheMostLoadedCorner) {
  const Rig rig = defaultRig();
  Solution s = withoutForces(rig, standing(rig, 3));
  const int K = static_cast<int>(rig.contacts.size());
  const double weight = rig.total_mass * 9.81;
  std::vector<int> corners[2];
  for (int k = 0; k < K; ++k) corners[rig.contacts[k].link == kFootL ? 0 : 1].push_back(k);
  ASSERT_EQ(corners[0].size(), 4u);
  ASSERT_EQ(corners[1].size(), 4u);
  auto load = [&](int t, int foot, int i, double n) {
    s.contact_force[size_t(t) * K + corners[foot][i]] = Eigen::Vector3d(0.3 * n, n, 0.0);
  };
  for (int foot = 0; foot < 2; ++foot)
    for (int i = 0; i < 4; ++i) load(0, foot, i, weight / 8);
  load(1, 0, 2, 0.5 * weight);
  load(1, 1, 0, 0.25 * weight);
  load(1, 1, 3, 0.25 * weight);
  load(2, 0, 1, 0.05 * weight);
  FootMetrics m = footMetrics(rig, s, PhysicsSettings{});
  EXPECT_EQ(m.stance_foot_frames, 4);  // frame 0 both, frame 1 both
  EXPECT_EQ(m.single_corner_frames, 1);
  EXPECT_NEAR(m.max_corner_share_mean, (0.25 + 0.25 + 1.0 + 0.5) / 4, 1e-12);
  // A solution whose forces do not match its frames leaves the fields empty.
  s.contact_force.pop_back();
  m = footMetrics(rig, s, PhysicsSettings{});
  EXPECT_EQ(m.stance_foot_frames, 0);
  EXPECT_EQ(m.max_corner_share_mean, 0.0);
}

// A known displacement of one link at one frame shows up in that link's and that frame's
// figures and nowhere else, and the breakdown adds up to the totals.
TEST(ValidationDeviation, BreakdownByLinkAndFrame) {
  const Rig rig = defaultRig();
  const LinkTrajectory reference = standing(rig, 4);
  LinkTrajectory result = reference;
  result.pose(2, kFootR).p += Eigen::Vector3d(0.0, 0.0, 0.012);
  result.pose(2, kFootR).q = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  const Deviation d = deviationFrom(rig, result, reference);
  ASSERT_EQ(d.link_position_rms_mm_by_link.size(), size_t(kLinkCount));
  ASSERT_EQ(d.orientation_rms_deg_by_link.size(), size_t(kLinkCount));
  ASSERT_EQ(d.com_mm_by_frame.size(), 4u);
  for (int l = 0; l < kLinkCount; ++l) {
    EXPECT_NEAR(d.link_position_rms_mm_by_link[l], l == kFootR ? 12.0 / 2.0 : 0.0, 1e-9);  // RMS over 4 frames
    EXPECT_NEAR(d.orientation_rms_deg_by_link[l], l == kFootR ? 0.1 * 180.0 / kPi / 2.0 : 0.0, 1e-9);
  }
  for (int t = 0; t < 4; ++t) {
    EXPECT_NEAR(d.link_position_rms_mm_by_frame[t], t == 2 ? 12.0 / std::sqrt(double(kLinkCount)) : 0.0, 1e-9);
    EXPECT_NEAR(d.com_mm_by_frame[t], t == 2 ? 12.0 * rig.links[kFootR].mass / rig.total_mass : 0.0, 1e-9);
  }
  EXPECT_NEAR(d.link_position_rms_mm, 12.0 / std::sqrt(4.0 * kLinkCount), 1e-9);
  EXPECT_NEAR(d.com_rms_mm, d.com_mm_by_frame[2] / 2.0, 1e-9);
}
