#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "poise/motion.hpp"
#include "poise/rig.hpp"

using namespace poise;

namespace {

Eigen::Quaterniond randomRotation(std::mt19937& rng, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  return Eigen::Quaterniond(Eigen::AngleAxisd(max_angle * u(rng), axis.normalized()));
}

JointPose randomJointPose(std::mt19937& rng) {
  JointPose jp;
  jp.root_position = Eigen::Vector3d(0.3, 1.0, -0.2);
  jp.root_orientation = randomRotation(rng, 3.0);
  for (int j = 0; j < kJointCount; ++j) jp.rotation.push_back(randomRotation(rng, 1.5));
  return jp;
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

}  // namespace

TEST(Motion, ForwardKinematicsLeavesNoJointGaps) {
  const Rig rig = defaultRig();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const RigPose pose = forwardKinematics(rig, randomJointPose(rng));
    for (int j = 0; j < kJointCount; ++j)
      EXPECT_LT((jointPositionFromChild(rig, pose, j) - jointPositionFromParent(rig, pose, j)).norm(), 1e-12);
    for (const LinkPose& p : pose) EXPECT_NEAR(p.q.norm(), 1.0, 1e-12);
  }
}

TEST(Motion, JointCoordinatesRoundTrip) {
  const Rig rig = defaultRig();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const JointPose jp = randomJointPose(rng);
    const RigPose pose = forwardKinematics(rig, jp);
    const JointPose back = jointPoseFromLinks(rig, pose);
    EXPECT_LT((back.root_position - jp.root_position).norm(), 1e-12);
    EXPECT_LT(angleBetween(back.root_orientation, jp.root_orientation), 1e-9);
    for (int j = 0; j < kJointCount; ++j) EXPECT_LT(angleBetween(back.rotation[j], jp.rotation[j]), 1e-9);
    const RigPose again = forwardKinematics(rig, back);
    for (int l = 0; l < kLinkCount; ++l) EXPECT_LT((again[l].p - pose[l].p).norm(), 1e-12);
  }
}

TEST(Motion, IdentityRotationsGiveTheRestPose) {
  const Rig rig = defaultRig();
  JointPose jp;
  jp.root_position = rig.links[kPelvis].rest_com;
  jp.rotation.assign(kJointCount, Eigen::Quaterniond::Identity());
  const RigPose pose = forwardKinematics(rig, jp);
  for (int l = 0; l < kLinkCount; ++l) EXPECT_LT((pose[l].p - rig.links[l].rest_com).norm(), 1e-12);
}

TEST(Motion, ResampleHalvesRateAndKeepsFrames) {
  const Rig rig = defaultRig();
  // A root moving at constant velocity and turning at constant rate: linear and slerp
  // interpolation are exact for it.
  LinkTrajectory fine(121, 1.0 / 120.0);
  for (int t = 0; t < fine.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      const double time = t / 120.0;
      fine.pose(t, l).p = Eigen::Vector3d(1.3 * time, 1.0, l * 0.1);
      fine.pose(t, l).q = Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * time + 0.1 * l, Eigen::Vector3d::UnitY()));
    }
  const LinkTrajectory coarse = resample(fine, 1.0 / 60.0);
  ASSERT_EQ(coarse.frames(), 61);
  for (int k = 0; k < coarse.frames(); ++k)
    for (int l = 0; l < kLinkCount; ++l) {
      EXPECT_LT((coarse.pose(k, l).p - fine.pose(2 * k, l).p).norm(), 1e-12);
      EXPECT_LT(angleBetween(coarse.pose(k, l).q, fine.pose(2 * k, l).q), 1e-9);
    }
  // Up again: the in-between frames are the exact midpoints.
  const LinkTrajectory back = resample(coarse, 1.0 / 120.0);
  ASSERT_EQ(back.frames(), 121);
  for (int t = 0; t < back.frames(); ++t) {
    EXPECT_LT((back.pose(t, 3).p - fine.pose(t, 3).p).norm(), 1e-12);
    EXPECT_LT(angleBetween(back.pose(t, 3).q, fine.pose(t, 3).q), 1e-9);
  }
  EXPECT_THROW(resample(fine, 0.0), std::exception);
}

TEST(Motion, AlignHemispheresFlipsSignOnly) {
  LinkTrajectory traj(3, 1.0 / 60.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  traj.pose(0, 0).q = q;
  traj.pose(1, 0).q.coeffs() = -q.coeffs();  // same rotation, other hemisphere
  traj.pose(2, 0).q = q;
  traj.alignHemispheres();
  EXPECT_GT(traj.pose(0, 0).q.dot(traj.pose(1, 0).q), 0.0);
  EXPECT_GT(traj.pose(1, 0).q.dot(traj.pose(2, 0).q), 0.0);
  EXPECT_LT(traj.pose(1, 0).q.angularDistance(q), 1e-12);
}

TEST(Motion, TrajectoryComIsMassWeighted) {
  const Rig rig = defaultRig();
  LinkTrajectory traj(1, 1.0 / 60.0);
  traj.setFrame(0, restPose(rig));
  EXPECT_LT((traj.com(rig, 0) - rig.restCom()).norm(), 1e-12);
}
