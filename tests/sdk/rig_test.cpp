#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <set>

#include "poise/error.hpp"
#include "poise/motion.hpp"
#include "poise/rig.hpp"

using namespace poise;

namespace {
Rig standardRig(double height, double mass) {
  return buildRig(landmarksFromSegments(SegmentLengths::standard(height)), mass);
}
}  // namespace

TEST(Rig, HasTwentyNamedLinksInATreeWith63Dof) {
  const Rig rig = defaultRig();
  ASSERT_EQ(rig.links.size(), 20u);
  ASSERT_EQ(rig.joints.size(), 19u);
  EXPECT_EQ(rig.dof(), 63);
  std::set<std::string> names;
  for (int l = 0; l < kLinkCount; ++l) {
    names.insert(rig.links[l].name);
    EXPECT_EQ(findLink(rig.links[l].name), l);
    if (l == kPelvis) {
      EXPECT_EQ(rig.links[l].parent, -1);
    } else {
      EXPECT_GE(rig.links[l].parent, 0);
      EXPECT_LT(rig.links[l].parent, l) << "parents precede children";
      EXPECT_EQ(rig.joints[l - 1].child, l);
      EXPECT_EQ(rig.joints[l - 1].parent, rig.links[l].parent);
    }
  }
  EXPECT_EQ(names.size(), 20u);
  EXPECT_EQ(rig.links[kFootL].parent, kShinL);
  EXPECT_EQ(rig.links[kClavicleR].parent, kChest);
  EXPECT_EQ(rig.links[kThighR].parent, kPelvis);
  EXPECT_EQ(findLink("no_such_link"), -1);
}

TEST(Rig, MassesSumToTotalForAnyBody) {
  for (double mass : {45.0, 70.0, 110.0}) {
    const Rig rig = standardRig(1.6, mass);
    double sum = 0.0;
    for (const RigLink& l : rig.links) {
      EXPECT_GT(l.mass, 0.0);
      sum += l.mass;
    }
    EXPECT_NEAR(sum, mass, 1e-9 * mass);
  }
  const Rig rig = defaultRig();
  // de Leva: thigh 14.16 %, head+neck 6.94 %.
  EXPECT_NEAR(rig.links[kThighL].mass / rig.total_mass, 0.1416, 1e-4);
  EXPECT_NEAR((rig.links[kHead].mass + rig.links[kNeck].mass) / rig.total_mass, 0.0694, 1e-4);
  EXPECT_DOUBLE_EQ(rig.links[kThighL].mass, rig.links[kThighR].mass);
}

TEST(Rig, InertiaTensorsAreSymmetricPositiveDefinite) {
  const Rig rig = defaultRig();
  for (const RigLink& l : rig.links) {
    EXPECT_LT((l.inertia - l.inertia.transpose()).norm(), 1e-15) << l.name;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(l.inertia);
    const Eigen::Vector3d ev = es.eigenvalues();
    EXPECT_GT(ev.minCoeff(), 0.0) << l.name;
    // Principal moments of a real solid obey the triangle inequality.
    EXPECT_LE(ev[2], ev[0] + ev[1] + 1e-12) << l.name;
  }
}

TEST(Rig, InertiaMatchesTheSolidShape) {
  const Rig rig = defaultRig();
  const RigLink& pelvis = rig.links[kPelvis];  // a box aligned with the world at rest
  const Eigen::Vector3d s = pelvis.shape.size;
  const Eigen::Matrix3d Rs = pelvis.shape.orientation.toRotationMatrix();
  const Eigen::Matrix3d local = Rs.transpose() * pelvis.inertia * Rs;
  EXPECT_NEAR(local(0, 0), pelvis.mass * (s.y() * s.y() + s.z() * s.z()) / 12.0, 1e-12);
  EXPECT_NEAR(local(1, 1), pelvis.mass * (s.x() * s.x() + s.z() * s.z()) / 12.0, 1e-12);
  // A long capsule's axial moment is much smaller than its transverse ones.
  const RigLink& thigh = rig.links[kThighL];
  const Eigen::Matrix3d Rt = thigh.shape.orientation.toRotationMatrix();
  const Eigen::Matrix3d tl = Rt.transpose() * thigh.inertia * Rt;
  EXPECT_LT(tl(0, 0), 0.3 * tl(1, 1));
  EXPECT_NEAR(tl(1, 1), tl(2, 2), 1e-12);
}

TEST(Rig, StandingComHeightIsUsualFractionOfStature) {
  for (double h : {1.55, 1.75, 1.95}) {
    const Rig rig = standardRig(h, 70.0);
    EXPECT_NEAR(rig.height, h, 1e-9);
    const double frac = rig.restCom().y() / rig.height;
    EXPECT_GT(frac, 0.53) << h;
    EXPECT_LT(frac, 0.57) << h;
    EXPECT_NEAR(rig.restCom().x(), 0.0, 1e-9) << "left-right symmetric";
  }
}

TEST(Rig, JointAnchorsMeetInTheRestPose) {
  const Rig rig = defaultRig();
  const RigPose rest = restPose(rig);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector3d a = jointPositionFromChild(rig, rest, j);
    const Eigen::Vector3d b = jointPositionFromParent(rig, rest, j);
    EXPECT_LT((a - b).norm(), 1e-12);
    EXPECT_LT((a - rig.joints[j].rest_position).norm(), 1e-12);
  }
}

TEST(Rig, FourContactCornersPerFootOnTheSole) {
  const Rig rig = defaultRig();
  ASSERT_EQ(rig.contacts.size(), 8u);
  int left = 0, right = 0;
  for (const ContactPoint& c : rig.contacts) {
    const Eigen::Vector3d w = rig.links[c.link].rest_com + c.body_point;
    EXPECT_NEAR(w.y(), 0.0, 1e-9) << c.name << " sits on the ground at rest";
    (c.link == kFootL ? left : right)++;
  }
  EXPECT_EQ(left, 4);
  EXPECT_EQ(right, 4);
  // Front corners are ahead (+Z) of rear ones; outer corners of the left foot are at +X.
  auto corner = [&](const std::string& name) {
    for (const ContactPoint& c : rig.contacts)
      if (c.name == name) return Eigen::Vector3d(rig.links[c.link].rest_com + c.body_point);
    ADD_FAILURE() << name;
    return Eigen::Vector3d::Zero().eval();
  };
  EXPECT_GT(corner("foot_l.front_outer").z(), corner("foot_l.rear_outer").z() + 0.15);
  EXPECT_GT(corner("foot_l.front_outer").x(), corner("foot_l.front_inner").x());
  EXPECT_LT(corner("foot_r.front_outer").x(), corner("foot_r.front_inner").x());
  // The foot box is about 15% of stature long.
  EXPECT_NEAR(rig.links[kFootL].shape.size.x() / rig.height, 0.152, 0.01);
}

TEST(Rig, RefusesDegenerateInput) {
  RigLandmarks lm = landmarksFromSegments(SegmentLengths::standard(1.75));
  EXPECT_THROW(buildRig(lm, 0.0), Error);
  EXPECT_THROW(buildRig(lm, std::nan("")), Error);
  RigLandmarks bad = lm;
  bad.joint[kShinL].x() = std::nan("");
  EXPECT_THROW(buildRig(bad, 70.0), Error);
  RigLandmarks upside_down = lm;
  for (auto& p : upside_down.joint) p.y() = -p.y();
  upside_down.head_top.y() = -upside_down.head_top.y();
  EXPECT_THROW(buildRig(upside_down, 70.0), Error);
  RigLandmarks merged_hips = lm;
  merged_hips.joint[kThighR] = merged_hips.joint[kThighL];
  EXPECT_THROW(buildRig(merged_hips, 70.0), Error);
}
