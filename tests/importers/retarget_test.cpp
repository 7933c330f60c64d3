#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "poise/cleanup.hpp"
#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

// The default clip with every length multiplied by `factor` (OFFSETs and root positions).
std::string scaledBvh(double factor) {
  std::istringstream in(readFile(defaultClip()));
  std::ostringstream out;
  std::string line;
  bool motion = false;
  int header_lines = 0;
  while (std::getline(in, line)) {
    if (line.rfind("MOTION", 0) == 0) motion = true;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (!motion && word == "OFFSET") {
      double x, y, z;
      ls >> x >> y >> z;
      out << "OFFSET " << x * factor << " " << y * factor << " " << z * factor << "\n";
    } else if (motion && header_lines < 3) {
      ++header_lines;
      out << line << "\n";
    } else if (motion) {
      std::istringstream vs(line);
      std::vector<double> v;
      double d;
      while (vs >> d) v.push_back(d);
      for (size_t i = 0; i < v.size(); ++i) out << (i < 3 ? v[i] * factor : v[i]) << (i + 1 < v.size() ? " " : "\n");
    } else {
      out << line << "\n";
    }
  }
  return out.str();
}

struct Loaded {
  SourceClip clip;
  RetargetResult result;
};

Loaded loadDefault() {
  Loaded l;
  l.clip = importClip(defaultClip());
  l.result = retarget(l.clip, detectBoneMap(l.clip.skeleton));
  return l;
}

double lowestCorner(const Rig& rig, const LinkTrajectory& traj, int t) {
  double lowest = 1e300;
  for (const ContactPoint& c : rig.contacts) {
    const LinkPose& p = traj.pose(t, c.link);
    lowest = std::min(lowest, (p.p + p.q * c.body_point).y());
  }
  return lowest;
}

}  // namespace

TEST(BoneMap, DetectsCmuMotionBuilderNaming) {
  const SourceClip clip = importClip(defaultClip());
  const BoneMap map = detectBoneMap(clip.skeleton);
  EXPECT_EQ(map.name, "cmu_motionbuilder");
  EXPECT_TRUE(boneNamesMatch("mixamorig:LeftArm", "leftarm"));
  EXPECT_FALSE(boneNamesMatch("LeftArm", "LeftForeArm"));
}

TEST(BoneMap, RefusesANonHumanoidWithTheMissingBones) {
  SourceSkeleton spider;
  spider.bones.push_back({"Body", -1, {}});
  for (int i = 0; i < 8; ++i) spider.bones.push_back({"Leg" + std::to_string(i), 0, {}});
  try {
    detectBoneMap(spider);
    FAIL() << "a spider was taken for a humanoid";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotHumanoid);
    EXPECT_NE(std::string(e.what()).find("not a humanoid"), std::string::npos) << e.what();
  }
  // A CMU skeleton with one bone renamed no longer fits a preset; its shape still maps it,
  // with the renamed bone on the right link.
  SourceClip clip = importClip(defaultClip());
  for (auto& b : clip.skeleton.bones)
    if (b.name == "LeftForeArm") b.name = "Elbow";
  const BoneMap map = detectBoneMap(clip.skeleton);
  EXPECT_EQ(map.name, "topology");
  EXPECT_EQ(map.links[kForearmL].joint, "Elbow");
  EXPECT_EQ(map.links[kThighL].joint, "LeftUpLeg");
  EXPECT_EQ(map.links[kThighR].joint, "RightUpLeg");
  EXPECT_EQ(map.links[kHandR].joint, "RightHand");
  EXPECT_EQ(map.links[kClavicleL].joint, "LeftShoulder");
  EXPECT_EQ(map.links[kNeck].joint, "Neck1");
  EXPECT_EQ(map.links[kHead].joint, "Head");
  EXPECT_EQ(map.links[kChest].joint, "Spine1");
  EXPECT_EQ(map.links[kSpineLower].joint, "LowerBack");
}

TEST(Retarget, DefaultClipIsACmuJumpInMetres) {
  const Loaded l = loadDefault();
  EXPECT_EQ(l.clip.unit_name, "cmu");
  EXPECT_NEAR(l.clip.unit_scale, 0.0254 / 0.45, 1e-12);
  EXPECT_GT(l.result.rig.height, 1.4);
  EXPECT_LT(l.result.rig.height, 1.95);
  EXPECT_EQ(l.result.reference.frames(), 108);
  EXPECT_DOUBLE_EQ(l.result.reference.dt(), 1.0 / 60.0);
  // It is a jump: the pelvis rises well above its standing height, then comes back.
  const double standing = l.result.reference.pose(0, kPelvis).p.y();
  double peak = standing;
  for (int t = 0; t < l.result.reference.frames(); ++t) peak = std::max(peak, l.result.reference.pose(t, kPelvis).p.y());
  EXPECT_GT(peak - standing, 0.15);
  EXPECT_NEAR(l.result.reference.pose(107, kPelvis).p.y(), standing, 0.05);
  // ... and it travels forward (the CMU subject jumps along +Z here) by a few tens of cm.
  const Eigen::Vector3d travel = l.result.reference.pose(107, kPelvis).p - l.result.reference.pose(0, kPelvis).p;
  EXPECT_GT(std::hypot(travel.x(), travel.z()), 0.3);
}

TEST(Retarget, ReferenceHasNoJointGapsAndFollowsTheSource) {
  const Loaded l = loadDefault();
  const Rig& rig = l.result.rig;
  for (int t = 0; t < l.result.reference.frames(); ++t) {
    const RigPose pose = l.result.reference.frame(t);
    for (int j = 0; j < kJointCount; ++j)
      ASSERT_LT((jointPositionFromChild(rig, pose, j) - jointPositionFromParent(rig, pose, j)).norm(), 1e-9);
    if (t > 0) {
      for (int k = 0; k < kLinkCount; ++k)
        EXPECT_GE(l.result.reference.pose(t - 1, k).q.dot(pose[k].q), 0.0) << "same hemisphere";
    }
  }
  // Rig joints stand within a few centimetres of the source joints they represent.
  EXPECT_LT(l.result.quality.rms_mm, 15.0);
  EXPECT_LT(l.result.quality.max_mm, 60.0);
  EXPECT_GT(l.result.quality.max_mm, 0.0) << "merged bones (CMU Neck) cannot be followed exactly";
  ASSERT_EQ(l.result.quality.frame_max_mm.size(), 108u);
  const auto& unused = l.result.unmapped_bones;
  for (const char* merged : {"LHipJoint", "Neck", "LeftToeBase"})
    EXPECT_NE(std::find(unused.begin(), unused.end(), merged), unused.end()) << merged;
}

TEST(Retarget, GroundCalibrationPutsTheLowestCornerOnTheFloor) {
  const Loaded l = loadDefault();
  double lowest = 1e300;
  for (int t = 0; t < l.result.reference.frames(); ++t)
    lowest = std::min(lowest, lowestCorner(l.result.rig, l.result.reference, t));
  EXPECT_NEAR(lowest, 0.0, 1e-9);
  // Standing at the start, both feet are near the floor (within 3 cm).
  EXPECT_LT(lowestCorner(l.result.rig, l.result.reference, 0), 0.03);
}

TEST(Retarget, SolesAreLevelWhenStanding) {
  // CMU's zero pose has the legs splayed ~20 degrees, so a foot box built level in that pose
  // would roll by as much when the subject stands; the sole frame comes from a stance frame.
  const Loaded l = loadDefault();
  for (int t : {0, 10, 100}) {
    for (int foot : {kFootL, kFootR}) {
      double lo = 1e300, hi = -1e300;
      for (const ContactPoint& c : l.result.rig.contacts) {
        if (c.link != foot) continue;
        const LinkPose& p = l.result.reference.pose(t, foot);
        const double y = (p.p + p.q * c.body_point).y();
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
      EXPECT_LT(hi - lo, 0.015) << "frame " << t << " foot " << linkName(foot);
    }
  }
}

TEST(Retarget, UnitIsDetectedFromHeight) {
  // The same skeleton written in centimetres gives the same rig.
  const std::string cm = scaledBvh(0.0254 / 0.45 * 100.0);
  SourceClip clip = importClipFromMemory(cm.data(), cm.size(), "bvh");
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  EXPECT_EQ(clip.unit_name, "cm");
  const Loaded ref = loadDefault();
  EXPECT_NEAR(r.rig.height, ref.result.rig.height, 1e-3);
  EXPECT_LT((r.reference.pose(60, kHandL).p - ref.result.reference.pose(60, kHandL).p).norm(), 1e-3);
  // A given unit overrides detection.
  RetargetOptions given;
  given.unit_scale = 0.01;
  SourceClip again = importClipFromMemory(cm.data(), cm.size(), "bvh");
  retarget(again, detectBoneMap(again.skeleton), given);
  EXPECT_EQ(again.unit_name, "given");
}

TEST(Retarget, MassScalesTheRig) {
  SourceClip clip = importClip(defaultClip());
  RetargetOptions heavy;
  heavy.total_mass = 95.0;
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton), heavy);
  double sum = 0.0;
  for (const RigLink& link : r.rig.links) sum += link.mass;
  EXPECT_NEAR(sum, 95.0, 1e-9);
}

TEST(Retarget, RealCmuWalkFromSharedData) {
  POISE_REQUIRE_SHARED("cmu_02_01_walk_mb.bvh", path);
  SourceClip clip = importClip(path);
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  EXPECT_EQ(clip.unit_name, "cmu");
  EXPECT_LT(r.quality.rms_mm, 15.0);
  // ~1.2 m/s over 172 frames (2.85 s): a few metres of travel.
  const Eigen::Vector3d travel = r.reference.pose(171, kPelvis).p - r.reference.pose(0, kPelvis).p;
  EXPECT_GT(std::hypot(travel.x(), travel.z()), 2.0);
}

TEST(Retarget, DazPoserJogFromSharedData) {
  POISE_REQUIRE_SHARED("cmu_02_03_runjog_daz.bvh", path);
  SourceClip clip = importClip(path);
  const BoneMap map = detectBoneMap(clip.skeleton);
  EXPECT_EQ(map.name, "daz_poser");
  const RetargetResult r = retarget(clip, map);
  EXPECT_EQ(clip.unit_name, "cm");
  EXPECT_GT(r.rig.height, 1.5);
  EXPECT_LT(r.rig.height, 1.95);
  // Two source spine bones for three rig links: the middle joint sits between them.
  const Eigen::Vector3d a = r.rig.joints[kSpineLower - 1].rest_position, b = r.rig.joints[kSpineUpper - 1].rest_position,
                        c = r.rig.joints[kChest - 1].rest_position;
  EXPECT_NEAR((b - a).norm(), (c - b).norm(), 1e-9);
  // ~2.5 m/s jog: over 87 frames (1.43 s) a few metres.
  const Eigen::Vector3d travel = r.reference.pose(86, kPelvis).p - r.reference.pose(0, kPelvis).p;
  EXPECT_GT(std::hypot(travel.x(), travel.z()), 2.5);
}

TEST(Retarget, CyclicOffsetOfAWalkCycleIsAStride) {
  POISE_REQUIRE_SHARED("cmu_02_01_walk_mb.bvh", path);
  SourceClip clip = importClip(path);
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  // One gait cycle from 60 Hz frame 51, 67 frames long, plus the next cycle's first frame.
  LinkTrajectory cycle(68, r.reference.dt());
  for (int t = 0; t < 68; ++t) cycle.setFrame(t, r.reference.frame(51 + t));
  const CyclicOffset off = cyclicOffsetFromReference(cycle);
  // A straight walk at ~1.2 m/s: one 1.12 s cycle is a stride of ~1.3 m, with little turning.
  EXPECT_GT(off.translation.norm(), 1.0);
  EXPECT_LT(off.translation.norm(), 1.7);
  EXPECT_LT(std::abs(off.yaw), 0.2);
  EXPECT_DOUBLE_EQ(off.translation.y(), 0.0);
}
