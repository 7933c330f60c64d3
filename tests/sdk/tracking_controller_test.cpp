// The ragdoll's tracking controller (docs/ragdoll.md): its contact forces stay inside the
// friction cones and never pull, its torques never push the root, it keeps a standing ragdoll
// up through a push and follows a known motion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "poise/ragdoll.hpp"
#include "poise/rig.hpp"
#include "validation/balance_layer.hpp"
#include "validation/bullet_ragdoll.hpp"
#include "validation/contact_distribution.hpp"

using namespace poise;
using namespace poise::validation;

namespace {

// Inside the four-sided pyramid the controller uses (hence inside the cone), normal force >= 0.
void expectInsidePyramid(const Eigen::Vector3d& f, double mu) {
  EXPECT_GE(f.y(), -1e-9);
  EXPECT_LE(std::abs(f.x()) + std::abs(f.z()), mu * f.y() + 1e-6) << f.transpose();
  EXPECT_LE(std::hypot(f.x(), f.z()), mu * f.y() + 1e-6);
}

// The rest pose standing on the ground (soles on y = 0), every frame the same.
LinkTrajectory standing(const Rig& rig, int frames, double dt) {
  JointPose rest;
  rest.root_position = rig.links[kPelvis].rest_com;
  rest.rotation.assign(kJointCount, Eigen::Quaterniond::Identity());
  const RigPose pose = forwardKinematics(rig, rest);
  LinkTrajectory t(frames, dt);
  for (int k = 0; k < frames; ++k) t.setFrame(k, pose);
  return t;
}

// Whole-body linear momentum and angular momentum about the world origin.
void momentum(const Rig& rig, const BulletRagdoll& ragdoll, Eigen::Vector3d& p, Eigen::Vector3d& L) {
  const RigPose pose = ragdoll.linkPoses();
  std::vector<Eigen::Vector3d> v, w;
  linkVelocities(rig, pose, ragdoll.state(), v, w);
  p.setZero();
  L.setZero();
  for (int l = 0; l < kLinkCount; ++l) {
    const Eigen::Matrix3d R = pose[l].q.toRotationMatrix();
    p += rig.links[l].mass * v[l];
    L += R * rig.links[l].inertia * R.transpose() * w[l] + pose[l].p.cross(rig.links[l].mass * v[l]);
  }
}

}  // namespace

TEST(TrackingContacts, SpreadAWeightEvenlyOverASymmetricSupport) {
  ContactForceProblem p;
  for (double x : {-0.1, 0.1})
    for (double z : {-0.05, 0.12}) p.points.emplace_back(x, 0.0, z);
  p.reference = Eigen::Vector3d(0.0, 1.0, 0.035);  // above the support's centre
  p.force = Eigen::Vector3d(0.0, 700.0, 0.0);
  p.friction = 0.8;
  const ContactForces f = distributeContactForces(p);
  ASSERT_EQ(f.forces.size(), 4u);
  for (const Eigen::Vector3d& c : f.forces) {
    EXPECT_NEAR(c.y(), 175.0, 0.5);
    EXPECT_NEAR(c.x(), 0.0, 0.5);
    EXPECT_NEAR(c.z(), 0.0, 0.5);
    expectInsidePyramid(c, p.friction);
  }
  EXPECT_NEAR((f.force - p.force).norm(), 0.0, 1.0);
  EXPECT_NEAR(f.moment.norm(), 0.0, 0.5);
}

TEST(TrackingContacts, ProjectOntoTheFrictionPyramidAndNeverPull) {
  // One point under the reference: the best force inside the pyramid for a wanted (300, 100)
  // with mu = 0.5 is the projection onto its edge (0.5, 1): (100, 200).
  ContactForceProblem p;
  p.points = {Eigen::Vector3d::Zero()};
  p.reference = Eigen::Vector3d::Zero();
  p.friction = 0.5;
  p.force = Eigen::Vector3d(300.0, 100.0, 0.0);
  ContactForces f = distributeContactForces(p);
  EXPECT_NEAR(f.forces[0].x(), 100.0, 0.5);
  EXPECT_NEAR(f.forces[0].y(), 200.0, 0.5);
  EXPECT_NEAR(f.forces[0].z(), 0.0, 1e-6);
  expectInsidePyramid(f.forces[0], p.friction);
  // A pull is out of reach: nothing.
  p.force = Eigen::Vector3d(20.0, -100.0, 5.0);
  f = distributeContactForces(p);
  EXPECT_NEAR(f.forces[0].norm(), 0.0, 1e-9);
  // Wrenches of every kind over two feet: always inside, normal forces never negative.
  p.points.clear();
  for (double x : {-0.15, -0.05, 0.05, 0.15}) p.points.emplace_back(x, 0.0, x > 0 ? 0.1 : -0.05);
  p.reference = Eigen::Vector3d(0.0, 0.9, 0.0);
  for (int i = 0; i < 20; ++i) {
    p.force = Eigen::Vector3d(200.0 * std::sin(i), 700.0 * std::cos(0.3 * i), 300.0 * std::cos(i));
    p.moment = Eigen::Vector3d(50.0 * std::cos(2.0 * i), 30.0 * std::sin(i), -80.0 * std::sin(3.0 * i));
    f = distributeContactForces(p);
    for (const Eigen::Vector3d& c : f.forces) expectInsidePyramid(c, p.friction);
  }
}

TEST(TrackingController, ActsThroughTheJointsOnlyNeverOnTheRoot) {
  // In the air with no gravity, told that every foot corner touches (contact_height 100 m),
  // the balance layer asks the "ground" for a large wrench and turns it into leg torques. With
  // no real ground, joint torques only and nothing on the root, the whole body's momentum
  // cannot change; a force on the root would have changed it by the impulse asked for. Three
  // steps from rest, gravity left out of the wish: Bullet's semi-implicit integrator itself
  // drifts the momentum with the square of the joint velocities the torques build up.
  const Rig rig = defaultRig();
  PhysicsSettings physics;
  physics.gravity = Eigen::Vector3d::Zero();
  RagdollOptions options;
  options.self_collision = false;
  BulletRagdoll ragdoll(rig, physics, options);
  RagdollState s;
  s.pose.root_position = rig.links[kPelvis].rest_com + Eigen::Vector3d(0.0, 2.0, 0.0);
  s.pose.rotation.assign(kJointCount, Eigen::Quaterniond::Identity());
  s.joint_omega.assign(kJointCount, Eigen::Vector3d::Zero());
  ragdoll.setState(s);
  ReferenceMomentum ref;
  ref.com = rig.restCom() + Eigen::Vector3d(0.01, 2.02, 0.005);  // above and aside
  ref.free_torque.assign(kJointCount, Eigen::Vector3d::Zero());
  BalanceGains gains;
  gains.contact_height = 100.0;
  Eigen::Vector3d p0, L0;
  momentum(rig, ragdoll, p0, L0);
  double largest = 0.0;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();  // of the contact forces asked for
  const double h = 1.0 / 480.0;
  for (int step = 0; step < 3; ++step) {
    const BalanceCommand c =
        balanceCommand(rig, ragdoll.linkPoses(), ragdoll.state(), ref, Eigen::Vector3d::Zero(), 1.0, gains);
    EXPECT_EQ(c.touching, 8);
    for (const Eigen::Vector3d& t : c.joint_torque) largest = std::max(largest, t.norm());
    for (const Eigen::Vector3d& f : c.contact_force) impulse += h * f;
    ragdoll.step(h, c.joint_torque);
  }
  Eigen::Vector3d p1, L1;
  momentum(rig, ragdoll, p1, L1);
  std::printf("impulse asked %.4f N s, largest joint torque %.1f N m, momentum change %.2e kg m/s, angular %.2e\n",
              impulse.norm(), largest, (p1 - p0).norm(), (L1 - L0).norm());
  EXPECT_GT(largest, 5.0);  // the legs were driven
  EXPECT_GT(impulse.norm(), 0.5);
  // Measured: 6 % of the impulse, the integrator's drift at these joint velocities (see above).
  EXPECT_LT((p1 - p0).norm(), 0.1 * impulse.norm());
  EXPECT_LT((L1 - L0).norm(), 0.1 * impulse.norm() * 1.0 /* m */);
}

TEST(TrackingController, StandingPoseHeldUnderAPush) {
  // Standing still for 1.5 s after a push of 0.3 m/s forward at the start: the tracking
  // controller catches the body over its feet and brings its centre of mass back; joint PD
  // alone does not.
  const Rig rig = defaultRig();
  const double dt = 1.0 / 60.0;
  const LinkTrajectory target = standing(rig, 92, dt);
  RagdollOptions options;
  options.push_velocity = Eigen::Vector3d(0.0, 0.0, 0.3);
  const RagdollRun tracking =
      playRagdoll(rig, target, nullptr, PhysicsSettings{}, options, "tracking", RagdollController::Tracking);
  const RagdollRun pd = playRagdoll(rig, target, nullptr, PhysicsSettings{}, options, "pd", RagdollController::Pd);
  std::printf("push: tracking rms %.1f mm, drift %.1f mm, fell %d; pd rms %.1f mm, drift %.1f mm, fell %d\n",
              tracking.tracking_rms_mm, 1000 * tracking.root_drift_m, tracking.fell, pd.tracking_rms_mm,
              1000 * pd.root_drift_m, pd.fell);
  EXPECT_FALSE(tracking.fell);
  EXPECT_LT(tracking.root_drift_m, 0.01);
  EXPECT_LT(tracking.error_mm.back(), 10.0);
  EXPECT_LT(tracking.tracking_rms_mm, pd.tracking_rms_mm);
}

TEST(TrackingController, FollowsAConstantVelocityMotion) {
  // With no gravity, high in the air, the rest pose gliding at 0.5 m/s and turning about the
  // vertical at 0.5 rad/s: the joints must hold the limbs against the turn's centrifugal pull
  // (the inverse dynamics' feedforward does) and nothing may drift.
  const Rig rig = defaultRig();
  const double dt = 1.0 / 60.0;
  PhysicsSettings physics;
  physics.gravity = Eigen::Vector3d::Zero();
  LinkTrajectory base = standing(rig, 62, dt);
  const Eigen::Vector3d com = rig.restCom();
  LinkTrajectory target(62, dt);
  for (int k = 0; k < 62; ++k) {
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.5 * k * dt, Eigen::Vector3d::UnitY()));
    RigPose f = base.frame(k);
    for (LinkPose& l : f) {
      l.p = turn * (l.p - com) + com + Eigen::Vector3d(0.5 * k * dt, 1.0, 0.0);
      l.q = turn * l.q;
    }
    target.setFrame(k, f);
  }
  RagdollOptions options;
  const RagdollRun run =
      playRagdoll(rig, target, nullptr, physics, options, "tracking", RagdollController::Tracking);
  std::printf("constant velocity: rms %.3f mm, max %.3f mm\n", run.tracking_rms_mm, run.tracking_max_mm);
  EXPECT_FALSE(run.fell);
  EXPECT_LT(run.tracking_max_mm, 2.0);
}
