// Bullet ragdoll playback: the multibody agrees with the rig's own kinematics and conventions,
// Bullet's precision matches its headers, the controller is deterministic, and a cleaned
// window plays with feedforward (and under the tracking controller) where PD alone does worse.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "poise/cleanup.hpp"
#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/ragdoll.hpp"
#include "sdk/default_retarget.hpp"
#include "test_paths.hpp"
#include "validation/bullet_ragdoll.hpp"

using namespace poise;
using poise::test_clips::defaultRetarget;
using poise::test_clips::window;
using validation::BulletRagdoll;
using validation::RagdollState;

namespace {

Eigen::Quaterniond randomRotation(std::mt19937& rng, double max_angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, max_angle);
  Eigen::Vector3d axis(n(rng), n(rng), n(rng));
  return Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), axis.normalized()));
}

RagdollState randomState(std::mt19937& rng) {
  RagdollState s;
  s.pose.root_position = Eigen::Vector3d(0.1, 1.5, -0.2);  // high above the ground: no contact
  s.pose.root_orientation = randomRotation(rng, 1.0);
  for (int j = 0; j < kJointCount; ++j) s.pose.rotation.push_back(randomRotation(rng, 0.6));
  std::normal_distribution<double> n(0.0, 1.0);
  s.root_velocity = Eigen::Vector3d(n(rng), n(rng), n(rng));
  s.root_omega = Eigen::Vector3d(n(rng), n(rng), n(rng));
  for (int j = 0; j < kJointCount; ++j) s.joint_omega.emplace_back(n(rng), n(rng), n(rng));
  return s;
}

PhysicsSettings noGravity() {
  PhysicsSettings p;
  p.gravity = Eigen::Vector3d::Zero();
  return p;
}

// Random poses put limbs through each other: the kinematic checks run without self-collision.
RagdollOptions noSelfCollision() {
  RagdollOptions o;
  o.self_collision = false;
  return o;
}

double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

}  // namespace

TEST(Ragdoll, BulletLibraryMatchesTheHeadersPrecision) {
  // A library of the other precision would make bulletPrecisionCheck's box come back wrong
  // (and every later call corrupt memory); docs/ragdoll.md.
  EXPECT_EQ(bulletPrecisionCheck(), "");
  EXPECT_EQ(bulletScalarBytes(), 8) << "built against bullet-float64";
}

TEST(Ragdoll, MultibodyPoseMatchesTheRigsForwardKinematics) {
  const Rig& rig = defaultRetarget().rig;
  std::mt19937 rng(3);
  BulletRagdoll ragdoll(rig, noGravity(), noSelfCollision());
  for (int trial = 0; trial < 5; ++trial) {
    const RagdollState s = randomState(rng);
    ragdoll.setState(s);
    const RigPose want = forwardKinematics(rig, s.pose);
    const RigPose got = ragdoll.linkPoses();
    for (int l = 0; l < kLinkCount; ++l) {
      EXPECT_LT((got[l].p - want[l].p).norm(), 1e-9) << linkName(l);
      EXPECT_LT(angle(got[l].q, want[l].q), 1e-9) << linkName(l);
    }
    const RagdollState back = ragdoll.state();
    EXPECT_LT((back.pose.root_position - s.pose.root_position).norm(), 1e-12);
    EXPECT_LT((back.root_omega - s.root_omega).norm(), 1e-12);
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_LT(angle(back.pose.rotation[j], s.pose.rotation[j]), 1e-9);
      EXPECT_LT((back.joint_omega[j] - s.joint_omega[j]).norm(), 1e-9);
    }
  }
}

TEST(Ragdoll, JointVelocityIsTheChildsRelativeAngularVelocityInItsOwnFrame) {
  // r(t + h) = r(t) exp(w h) for the child-frame relative angular velocity w: checked by one
  // short free-flight step (no gravity, no torque; the velocity barely changes in 10 us).
  const Rig& rig = defaultRetarget().rig;
  std::mt19937 rng(11);
  BulletRagdoll ragdoll(rig, noGravity(), noSelfCollision());
  const RagdollState s = randomState(rng);
  ragdoll.setState(s);
  const double h = 1e-5;
  ragdoll.step(h, std::vector<Eigen::Vector3d>(kJointCount, Eigen::Vector3d::Zero()));
  const RagdollState after = ragdoll.state();
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector3d& w = s.joint_omega[j];
    const Eigen::Quaterniond predicted = s.pose.rotation[j] * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * h, w.normalized()));
    EXPECT_LT(angle(after.pose.rotation[j], predicted), 0.02 * w.norm() * h) << "joint " << j;
  }
  const Eigen::Quaterniond root_predicted =
      Eigen::Quaterniond(Eigen::AngleAxisd(s.root_omega.norm() * h, s.root_omega.normalized())) * s.pose.root_orientation;
  EXPECT_LT(angle(after.pose.root_orientation, root_predicted), 0.02 * s.root_omega.norm() * h) << "root omega is world";
}

TEST(Ragdoll, JointTorqueActsLikeEqualAndOppositeLinkTorques) {
  // The controller's torques are the rig's joint torques (on the child, the opposite on the
  // parent): the same step with the pair pushed as external link torques must agree.
  const Rig& rig = defaultRetarget().rig;
  std::mt19937 rng(7);
  const RagdollState s = randomState(rng);
  for (int j : {0, 6, 13, 15}) {
    const Eigen::Vector3d world_torque(3.0, -2.0, 5.0);
    BulletRagdoll a(rig, noGravity(), noSelfCollision()), b(rig, noGravity(), noSelfCollision());
    a.setState(s);
    b.setState(s);
    const Eigen::Quaterniond child = forwardKinematics(rig, s.pose)[j + 1].q;
    std::vector<Eigen::Vector3d> torque(kJointCount, Eigen::Vector3d::Zero());
    torque[j] = child.conjugate() * world_torque;  // child body frame
    a.step(1e-3, torque);
    b.stepWithLinkTorque(1e-3, j + 1, rig.joints[j].parent, world_torque);
    const RagdollState sa = a.state(), sb = b.state();
    double changed = 0.0;
    for (int i = 0; i < kJointCount; ++i) {
      EXPECT_LT((sa.joint_omega[i] - sb.joint_omega[i]).norm(), 1e-7) << "joint " << j << ", velocity of " << i;
      changed = std::max(changed, (sa.joint_omega[i] - s.joint_omega[i]).norm());
    }
    EXPECT_LT((sa.root_omega - sb.root_omega).norm(), 1e-7);
    EXPECT_GT(changed, 1e-4) << "the torque must have done something";
  }
}

TEST(Ragdoll, AdjacentLinksNeverCollideAndOthersDo) {
  const Rig& rig = defaultRetarget().rig;
  RagdollOptions o;
  BulletRagdoll with(rig, PhysicsSettings{}, o);
  // 190 pairs, 19 of them parent and child; some others already touch at rest.
  EXPECT_GT(with.selfCollisionPairs(), 100);
  EXPECT_LT(with.selfCollisionPairs(), 190 - 19 + 1);
  o.self_collision = false;
  BulletRagdoll without(rig, PhysicsSettings{}, o);
  EXPECT_EQ(without.selfCollisionPairs(), 0);
}

TEST(Ragdoll, UnactuatedRagdollFallsAndPdKeepsItUpLonger) {
  // The jump's first (standing) frame held for 1.5 s, its feet on the ground: with no motor the
  // body collapses at once and the fall detector fires; PD alone (no root control, nothing
  // to balance it) keeps it up clearly longer. A broken controller would fall at once too.
  const RetargetResult& r = defaultRetarget();
  RigPose stand = r.reference.frame(0);
  double lowest = 1e9;
  for (const ContactPoint& c : r.rig.contacts) lowest = std::min(lowest, (stand[c.link].p + stand[c.link].q * c.body_point).y());
  for (LinkPose& p : stand) p.p.y() -= lowest;
  LinkTrajectory still(90, 1.0 / 60.0);
  for (int t = 0; t < still.frames(); ++t) still.setFrame(t, stand);
  RagdollOptions limp;
  limp.pd_frequency_hz = 0.0;
  const RagdollRun fallen = playRagdoll(r.rig, still, nullptr, PhysicsSettings{}, limp, "limp");
  const RagdollRun held = playRagdoll(r.rig, still, nullptr, PhysicsSettings{}, RagdollOptions{}, "pd");
  std::printf("limp: fell %d at %.3f s, rms %.1f mm; pd: fell %d at %.3f s, rms %.1f mm\n", fallen.fell, fallen.fell_at_s,
              fallen.tracking_rms_mm, held.fell, held.fell_at_s, held.tracking_rms_mm);
  EXPECT_TRUE(fallen.fell);
  EXPECT_GT(fallen.tracking_max_mm, 200.0);
  EXPECT_TRUE(!held.fell || held.fell_at_s > fallen.fell_at_s + 0.2);
  EXPECT_LT(held.error_mm[20], fallen.error_mm[20]);
  EXPECT_EQ(held.frames, 89);  // frames 1..89: the first and last have no dynamics
  EXPECT_EQ(static_cast<int>(held.error_mm.size()), held.frames);
}

TEST(Ragdoll, PlaybackIsDeterministic) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 0, 30);
  const RagdollRun a = playRagdoll(r.rig, ref, nullptr, PhysicsSettings{}, RagdollOptions{}, "a");
  const RagdollRun b = playRagdoll(r.rig, ref, nullptr, PhysicsSettings{}, RagdollOptions{}, "b");
  ASSERT_EQ(a.error_mm.size(), b.error_mm.size());
  for (size_t i = 0; i < a.error_mm.size(); ++i) EXPECT_EQ(a.error_mm[i], b.error_mm[i]) << i;
  EXPECT_EQ(a.root_drift_m, b.root_drift_m);
}

TEST(Ragdoll, CyclicMotionPlaysEveryCycle) {
  const RetargetResult& r = defaultRetarget();
  PhysicsSettings cyclic;
  cyclic.cyclic = true;
  cyclic.offset.yaw = 0.0;
  cyclic.offset.translation = Eigen::Vector3d(0.0, 0.0, 0.0);
  const LinkTrajectory ref = window(r.reference, 0, 12);  // standing: a cycle of near-stillness
  RagdollOptions o;
  o.cycles = 3;
  const RagdollRun run = playRagdoll(r.rig, ref, nullptr, cyclic, o, "cyclic");
  EXPECT_EQ(run.frames, 3 * 12 + 1);
}

TEST(Ragdoll, RefusesWhatCannotBePlayed) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 0, 10);
  EXPECT_THROW(playRagdoll(r.rig, window(r.reference, 0, 2), nullptr, PhysicsSettings{}, RagdollOptions{}, "x"), Error);
  LinkTrajectory nan = ref;
  nan.pose(4, kHandL).p.x() = std::nan("");
  EXPECT_THROW(playRagdoll(r.rig, nan, nullptr, PhysicsSettings{}, RagdollOptions{}, "x"), Error);
  Solution wrong;
  wrong.trajectory = ref;
  wrong.joint_torque.resize(3);
  EXPECT_THROW(playRagdoll(r.rig, ref, &wrong, PhysicsSettings{}, RagdollOptions{}, "x"), Error);
  RagdollOptions bad;
  bad.substeps = 0;
  EXPECT_THROW(playRagdoll(r.rig, ref, nullptr, PhysicsSettings{}, bad, "x"), Error);
  bad = RagdollOptions{};
  bad.pd_frequency_hz = std::nan("");
  EXPECT_THROW(playRagdoll(r.rig, ref, nullptr, PhysicsSettings{}, bad, "x"), Error);
}

TEST(Ragdoll, CleanedWindowWithFeedforwardTracksBetterThanTheInput) {
  // The first 12 frames of the default jump (standing, the crouch beginning), cleaned; the
  // cleaned motion with its torques must play without falling and track better than the raw
  // input with PD alone, and better than itself without the feedforward.
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 0, 12);
  const CleanupResult res = cleanup(r.rig, ref, SolveSettings{});
  ASSERT_TRUE(res.solved()) << res.message;
  RagdollOptions options;
  options.controller = RagdollController::Tracking;  // all five runs
  const RagdollValidation v = validateOnRagdoll(r.rig, res.solution, res.reference, res.physics, options);
  ASSERT_TRUE(v.has_tracking);
  for (const RagdollRun* run : {&v.cleaned_ff, &v.cleaned_pd, &v.input_pd, &v.cleaned_tracking, &v.input_tracking})
    std::printf("%s: rms %.2f mm, max %.2f mm, drift %.4f m, fell %d at %.2f s\n", run->name.c_str(),
                run->tracking_rms_mm, run->tracking_max_mm, run->root_drift_m, run->fell, run->fell_at_s);
  EXPECT_FALSE(v.cleaned_ff.fell);
  EXPECT_LT(v.cleaned_ff.tracking_rms_mm, v.input_pd.tracking_rms_mm);
  EXPECT_LT(v.cleaned_ff.tracking_rms_mm, v.cleaned_pd.tracking_rms_mm);
  EXPECT_LT(v.cleaned_ff.tracking_rms_mm, 20.0);
  // The tracking controller: up, closer than joint PD alone, and the cleaned motion closer than
  // the raw input under the same controller.
  EXPECT_FALSE(v.cleaned_tracking.fell);
  EXPECT_LT(v.cleaned_tracking.tracking_rms_mm, v.cleaned_pd.tracking_rms_mm);
  EXPECT_LT(v.cleaned_tracking.tracking_rms_mm, v.input_tracking.tracking_rms_mm);
}
