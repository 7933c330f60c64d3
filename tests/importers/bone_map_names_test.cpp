// Bone maps read from names (bone_map_names.cpp): synonyms, side markers, prefixes, and the
// skeleton's shape where names leave a choice; the IK-foot game character end to end; stature
// mass and warnings (retarget.cpp).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <map>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/importers/retarget_report.hpp"
#include "poise/json_value.hpp"
#include "poise/importers/source_scene.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

// One humanoid in a T pose (metres, Y up, facing +Z, left = +X), named as `n` says.
struct Naming {
  std::string root;  // optional bone under everything
  std::string pelvis;
  std::vector<std::string> spine;
  std::string neck, head, head_end;
  // clavicle (optional), upper arm, forearm, hand, thigh, shin, foot, toe (optional)
  std::array<std::array<std::string, 8>, 2> limb;
  bool feet_under_controls = false;  // Root -> FootControl -> Foot, as Blender game rigs do
  std::vector<std::string> extra_helpers;  // twist/IK bones named like limbs, under the pelvis
};

struct Builder {
  SourceSkeleton s;
  int add(const std::string& name, int parent, const Eigen::Vector3d& local) {
    SourceBone b;
    b.name = name;
    b.parent = parent;
    b.rest.translation = local;
    s.bones.push_back(b);
    return static_cast<int>(s.bones.size()) - 1;
  }
};

SourceSkeleton humanoid(const Naming& n) {
  Builder b;
  const int root = n.root.empty() ? -1 : b.add(n.root, -1, Eigen::Vector3d::Zero());
  const int pelvis = b.add(n.pelvis, root, {0, 0.95, 0});
  int at = pelvis;
  const double rise = 0.45 / static_cast<double>(n.spine.size());
  for (size_t i = 0; i < n.spine.size(); ++i) at = b.add(n.spine[i], at, {0, i == 0 ? 0.05 : rise, 0});
  const int chest = at;
  const int neck = n.neck.empty() ? chest : b.add(n.neck, chest, {0, 0.12, 0});
  const int head = b.add(n.head, neck, {0, 0.1, 0});
  if (!n.head_end.empty()) b.add(n.head_end, head, {0, 0.2, 0});
  for (int s = 0; s < 2; ++s) {
    const double x = s == 0 ? 1.0 : -1.0;
    const auto& l = n.limb[s];
    int arm = chest;
    if (!l[0].empty()) arm = b.add(l[0], chest, {0.02 * x, 0.05, 0});
    arm = b.add(l[1], arm, {0.16 * x, 0, 0});
    arm = b.add(l[2], arm, {0.28 * x, 0, 0});
    const int hand = b.add(l[3], arm, {0.25 * x, 0, 0});
    b.add(l[3] + "_finger", hand, {0.15 * x, 0, 0});
    const int thigh = b.add(l[4], pelvis, {0.09 * x, -0.05, 0});
    const int shin = b.add(l[5], thigh, {0, -0.42, 0});
    int foot;
    if (n.feet_under_controls) {
      const int control = b.add("FootControl" + std::string(s == 0 ? ".L" : ".R"), root, {0.09 * x, 0.08, 0});
      foot = b.add(l[6], control, {0, 0, 0});
    } else {
      foot = b.add(l[6], shin, {0, -0.40, 0});
    }
    if (!l[7].empty()) b.add(l[7], foot, {0, -0.05, 0.13});
  }
  for (const std::string& h : n.extra_helpers) b.add(h, pelvis, {0.1, -0.2, 0});
  return b.s;
}

std::string joint(const BoneMap& m, int link) { return m.links[link].joint; }

Naming unreal() {
  Naming n;
  n.root = "root";
  n.pelvis = "pelvis";
  n.spine = {"spine_01", "spine_02", "spine_03"};
  n.neck = "neck_01";
  n.head = "head";
  n.limb[0] = {"clavicle_l", "upperarm_l", "lowerarm_l", "hand_l", "thigh_l", "calf_l", "foot_l", "ball_l"};
  n.limb[1] = {"clavicle_r", "upperarm_r", "lowerarm_r", "hand_r", "thigh_r", "calf_r", "foot_r", "ball_r"};
  n.extra_helpers = {"thigh_twist_01_l", "calf_twist_01_l", "ik_foot_l"};
  return n;
}

// The map's joints for the limbs, as the same links' names on another map.
void expectSameLimbs(const BoneMap& a, const BoneMap& b, const SourceSkeleton& s) {
  const ResolvedBoneMap ra = resolveBoneMap(s, a), rb = resolveBoneMap(s, b);
  for (int l = kClavicleL; l < kLinkCount; ++l) EXPECT_EQ(ra.joint[l], rb.joint[l]) << linkName(l);
  for (int l : {kPelvis, kNeck, kHead, kChest}) EXPECT_EQ(ra.joint[l], rb.joint[l]) << linkName(l);
}

}  // namespace

TEST(BoneNames, WordsSidesPrefixesAndSynonyms) {
  struct Case {
    const char* name;
    BodyPart part;
    int side;
  };
  const Case cases[] = {
      {"mixamorig:LeftUpLeg", BodyPart::Thigh, 1}, {"mixamorig:RightLeg", BodyPart::Shin, 2},
      {"mixamorig:LeftShoulder", BodyPart::Clavicle, 1}, {"mixamorig:LeftForeArm", BodyPart::Forearm, 1},
      {"thigh_l", BodyPart::Thigh, 1}, {"calf_r", BodyPart::Shin, 2}, {"ball_l", BodyPart::Toe, 1},
      {"clavicle_l", BodyPart::Clavicle, 1}, {"lowerarm_l", BodyPart::Forearm, 1}, {"spine_02", BodyPart::Spine, 0},
      {"neck_01", BodyPart::Neck, 0}, {"pelvis", BodyPart::Pelvis, 0},
      {"DEF-upper_arm.L", BodyPart::UpperArm, 1}, {"DEF-shin.R", BodyPart::Shin, 2}, {"DEF-toe.L", BodyPart::Toe, 1},
      {"CC_Base_L_Thigh", BodyPart::Thigh, 1}, {"CC_Base_R_Upperarm", BodyPart::UpperArm, 2},
      {"CC_Base_Pelvis", BodyPart::Pelvis, 0}, {"CC_Base_Spine01", BodyPart::Spine, 0},
      {"Bip01 L Thigh", BodyPart::Thigh, 1}, {"Bip01 R Calf", BodyPart::Shin, 2}, {"Bip01 L Forearm", BodyPart::Forearm, 1},
      {"Bip01 Spine1", BodyPart::Spine, 0}, {"Bip01 L Toe0", BodyPart::Toe, 1},
      {"Collar.L", BodyPart::Clavicle, 1}, {"UpperArm.L", BodyPart::UpperArm, 1}, {"LowerLeg_R", BodyPart::Shin, 2},
      {"l_hand", BodyPart::Hand, 1}, {"L_Foot", BodyPart::Foot, 1}, {"left_shin", BodyPart::Shin, 1},
      {"lThigh", BodyPart::Thigh, 1}, {"rShldr", BodyPart::UpperArm, 2}, {"LeftKnee", BodyPart::Shin, 1},
      {"RightAnkle", BodyPart::Foot, 2}, {"LeftWrist", BodyPart::Hand, 1}, {"Hips", BodyPart::Pelvis, 0},
      {"rig:char:Neck", BodyPart::Neck, 0}, {"HEAD", BodyPart::Head, 0}, {"upleg.l", BodyPart::Thigh, 1},
  };
  for (const Case& c : cases) {
    const BoneNameReading r = readBoneName(c.name);
    EXPECT_GE(r.rankAs(c.part), 0) << c.name << " (read as '" << r.core << "')";
    EXPECT_EQ(r.side, c.side) << c.name;
    EXPECT_FALSE(r.helper) << c.name;
  }
  // "shoulder" reads first as a collar bone, then as an upper arm (3ds Max's CMU naming).
  EXPECT_LT(readBoneName("LeftShoulder").rankAs(BodyPart::Clavicle), readBoneName("LeftShoulder").rankAs(BodyPart::UpperArm));
  // Helpers and end markers are never limbs.
  for (const char* h : {"FootControl.L", "upperarm_twist_01_l", "ik_foot_l", "MCH-thigh_ik.L", "ORG-thigh.L",
                        "thigh_fk.L", "KneePole.R", "HeadTop_End", "EndSite_LeftToeBase", "Bip01 HeadNub"}) {
    const BoneNameReading r = readBoneName(h);
    EXPECT_TRUE(r.helper) << h;
    EXPECT_TRUE(r.parts.empty()) << h;
  }
  EXPECT_TRUE(readBoneName("HeadTop_End").end);
  EXPECT_FALSE(readBoneName("FootControl.L").end);
  // A side-less limb word and a sided trunk word say nothing.
  EXPECT_TRUE(readBoneName("Hand").parts.empty());
  EXPECT_TRUE(readBoneName("DEF-pelvis.L").parts.empty());
  EXPECT_TRUE(readBoneName("LeftHandIndex1").parts.empty());
}

TEST(BoneNames, UnrealMannequinMapsAsItsPreset) {
  const Naming n = unreal();
  const SourceSkeleton s = humanoid(n);
  EXPECT_EQ(detectBoneMap(s).name, "unreal_mannequin") << "the preset still comes first";
  const BoneMap m = namedBoneMap(s);
  EXPECT_EQ(m.name, "names");
  expectSameLimbs(m, detectBoneMap(s), s);
  EXPECT_EQ(joint(m, kSpineLower), "spine_01");
  EXPECT_EQ(joint(m, kSpineUpper), "spine_02");
  EXPECT_EQ(m.links[kFootL].end, "ball_l");
  EXPECT_EQ(m.links[kHandL].end, "hand_l_finger");
}

TEST(BoneNames, MixamoWithNamespaceMapsAsItsPreset) {
  Naming n;
  n.pelvis = "mixamorig:Hips";
  n.spine = {"mixamorig:Spine", "mixamorig:Spine1", "mixamorig:Spine2"};
  n.neck = "mixamorig:Neck";
  n.head = "mixamorig:Head";
  n.head_end = "mixamorig:HeadTop_End";
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? "mixamorig:Left" : "mixamorig:Right";
    n.limb[s] = {x + "Shoulder", x + "Arm", x + "ForeArm", x + "Hand", x + "UpLeg", x + "Leg", x + "Foot", x + "ToeBase"};
  }
  const SourceSkeleton s = humanoid(n);
  EXPECT_EQ(detectBoneMap(s).name, "mixamo");
  const BoneMap m = namedBoneMap(s);
  expectSameLimbs(m, detectBoneMap(s), s);
  EXPECT_EQ(m.links[kHead].end, "mixamorig:HeadTop_End");
  EXPECT_EQ(joint(m, kClavicleL), "mixamorig:LeftShoulder");
  EXPECT_EQ(joint(m, kUpperArmL), "mixamorig:LeftArm");
}

TEST(BoneNames, UnknownNamingsMapByNames) {
  // 3ds Max Biped: a nameless-part root bone (Bip01) above the pelvis, Nub end bones.
  Naming bip;
  bip.root = "Bip01";
  bip.pelvis = "Bip01 Pelvis";
  bip.spine = {"Bip01 Spine", "Bip01 Spine1", "Bip01 Spine2"};
  bip.neck = "Bip01 Neck";
  bip.head = "Bip01 Head";
  bip.head_end = "Bip01 HeadNub";
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? "Bip01 L " : "Bip01 R ";
    bip.limb[s] = {x + "Clavicle", x + "UpperArm", x + "Forearm", x + "Hand", x + "Thigh", x + "Calf", x + "Foot", x + "Toe0"};
  }
  // Character Creator 3: NeckTwist01 is the neck (a "twist" name), Hip above Pelvis and Waist.
  Naming cc;
  cc.root = "CC_Base_BoneRoot";
  cc.pelvis = "CC_Base_Hip";
  cc.spine = {"CC_Base_Waist", "CC_Base_Spine01", "CC_Base_Spine02"};
  cc.neck = "CC_Base_NeckTwist01";
  cc.head = "CC_Base_Head";
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? "CC_Base_L_" : "CC_Base_R_";
    cc.limb[s] = {x + "Clavicle", x + "Upperarm", x + "Forearm", x + "Hand", x + "Thigh", x + "Calf", x + "Foot", x + "ToeBase"};
  }
  cc.extra_helpers = {"CC_Base_L_ThighTwist01", "CC_Base_L_CalfTwist01"};
  // Rigify's deform bones: no pelvis, neck or head names (spine = the hips, spine.004 the neck,
  // spine.006 the head), thighs hanging from DEF-spine.
  Naming rig;
  rig.pelvis = "DEF-spine";
  rig.spine = {"DEF-spine.001", "DEF-spine.002", "DEF-spine.003"};
  rig.neck = "DEF-spine.004";
  rig.head = "DEF-spine.006";
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? ".L" : ".R";
    rig.limb[s] = {"DEF-shoulder" + x, "DEF-upper_arm" + x, "DEF-forearm" + x, "DEF-hand" + x,
                   "DEF-thigh" + x,    "DEF-shin" + x,      "DEF-foot" + x,    "DEF-toe" + x};
  }
  for (const Naming* n : {&bip, &cc, &rig}) {
    SourceSkeleton s = humanoid(*n);
    if (n == &rig) {  // rename so no preset applies: Rigify's preset would map it first
      for (auto& b : s.bones)
        if (b.name.rfind("DEF-", 0) == 0) b.name = "DEF_" + b.name.substr(4);
    }
    const BoneMap m = detectBoneMap(s);
    SCOPED_TRACE(n->pelvis);
    EXPECT_EQ(m.name, "names");
    auto named = [&](int link) {
      const int i = findBone(s, m.links[link].joint);
      return i >= 0 ? s.bones[i].name : std::string("(none)");
    };
    const std::string prefix = n == &rig ? "DEF_" : "";
    auto want = [&](const std::string& given) { return n == &rig ? prefix + given.substr(4) : given; };
    EXPECT_EQ(named(kPelvis), want(n->pelvis));
    EXPECT_EQ(named(kNeck), want(n->neck));
    EXPECT_EQ(named(kHead), want(n->head));
    EXPECT_EQ(named(kChest), want(n->spine.back()));
    EXPECT_EQ(named(kSpineLower), want(n->spine.front()));
    const int links[2][7] = {{kClavicleL, kUpperArmL, kForearmL, kHandL, kThighL, kShinL, kFootL},
                             {kClavicleR, kUpperArmR, kForearmR, kHandR, kThighR, kShinR, kFootR}};
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < 7; ++i) EXPECT_EQ(named(links[side][i]), want(n->limb[side][i])) << linkName(links[side][i]);
    EXPECT_EQ(m.links[kFootL].end, want(n->limb[0][7]));
    // The map retargets: a rig builds from it.
    SourceClip clip;
    clip.skeleton = s;
    clip.frames = 1;
    clip.rate = 30.0;
    for (const auto& bone : s.bones) clip.local.push_back(bone.rest);
    RetargetOptions o;
    o.unit_scale = 1.0;
    const RetargetResult r = retarget(clip, m, o);
    EXPECT_NEAR(r.rig.height, 1.75, 0.15);
    EXPECT_LT(r.quality.rms_mm, 1.0);
  }
}

TEST(BoneNames, CollarAndShoulderShareAnArm) {
  // CMU's 3ds Max naming: LeftCollar is the clavicle, LeftShoulder the upper arm.
  Naming n;
  n.pelvis = "Hips";
  n.spine = {"Waist", "Chest"};
  n.neck = "Neck";
  n.head = "Head";
  n.limb[0] = {"LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe"};
  n.limb[1] = {"RightCollar", "RightShoulder", "RightElbow", "RightWrist", "RightHip", "RightKnee", "RightAnkle", ""};
  const BoneMap m = namedBoneMap(humanoid(n));
  EXPECT_EQ(joint(m, kClavicleL), "LeftCollar");
  EXPECT_EQ(joint(m, kUpperArmL), "LeftShoulder");
  EXPECT_EQ(joint(m, kForearmR), "RightElbow");
  EXPECT_EQ(joint(m, kThighR), "RightHip");
  EXPECT_EQ(joint(m, kSpineLower), "Waist");
  EXPECT_EQ(m.links[kSpineUpper].joint_toward, "Chest") << "two spine bones: the middle joint between them";
  // No collar at all: the shoulder is the upper arm and the chest stands for the clavicle.
  n.limb[0][0] = n.limb[1][0] = "";
  n.limb[0][1] = "LeftShoulder";
  const BoneMap no_collar = namedBoneMap(humanoid(n));
  EXPECT_EQ(joint(no_collar, kUpperArmL), "LeftShoulder");
  EXPECT_EQ(joint(no_collar, kClavicleL), "Chest");
}

TEST(BoneNames, FeetUnderIkControlsAndDuplicatesGoByShape) {
  Naming n;
  n.root = "Root";
  n.pelvis = "Pelvis";
  n.spine = {"Spine1", "Spine2"};
  n.neck = "Neck";
  n.head = "Head";
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? ".L" : ".R";
    n.limb[s] = {"Collar" + x, "UpperArm" + x, "LowerArm" + x, "Hand" + x, "UpperLeg" + x, "LowerLeg" + x, "Foot" + x, "Toe" + x};
  }
  n.feet_under_controls = true;
  SourceSkeleton s = humanoid(n);
  EXPECT_THROW(topologyBoneMap(s), Error) << "by shape alone the feet are not on the legs";
  const BoneMap m = detectBoneMap(s);
  EXPECT_EQ(m.name, "names");
  EXPECT_EQ(joint(m, kFootL), "Foot.L");
  EXPECT_EQ(joint(m, kShinR), "LowerLeg.R");
  EXPECT_EQ(m.links[kFootL].end, "Toe.L");
  // A second, shallower "hand" bone elsewhere (a prop bone named like a hand): the one below
  // the forearm wins.
  Builder b{s};
  b.add("Hand.L", findBone(s, "Root"), {0.5, 1.0, 0});
  const BoneMap again = namedBoneMap(b.s);
  const int hand = findBone(b.s, again.links[kHandL].joint);
  EXPECT_EQ(b.s.bones[b.s.bones[hand].parent].name, "LowerArm.L");
}

TEST(BoneNames, NotAHumanoidSaysWhatIsMissing) {
  Naming n = unreal();
  n.limb[1][5] = "segment_r";  // no shin word
  try {
    namedBoneMap(humanoid(n));
    FAIL() << "mapped without a right shin";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotHumanoid);
    EXPECT_NE(std::string(e.what()).find("right shin"), std::string::npos) << e.what();
  }
}

TEST(BoneNames, IkFeetCharacterImportsMapsAndRetargets) {
  // tests/data/ik_feet_character.glb (make_ik_feet_character.py): feet under FootControl bones.
  SourceScene scene = readScene(testData("ik_feet_character.glb"));
  const BoneMap map = detectBoneMap(scene.skeleton, scene.is_joint);
  EXPECT_EQ(map.name, "names");
  EXPECT_EQ(map.links[kPelvis].joint, "Pelvis");
  EXPECT_EQ(map.links[kChest].joint, "Spine2");
  EXPECT_EQ(map.links[kClavicleL].joint, "Collar.L");
  EXPECT_EQ(map.links[kForearmR].joint, "LowerArm.R");
  EXPECT_EQ(map.links[kFootL].joint, "Foot.L");
  EXPECT_EQ(map.links[kFootL].end, "Toe_end.L");
  EXPECT_EQ(map.links[kHead].end, "Head_end");
  SourceClip clip = sampleClip(scene, ImportOptions{});
  const RetargetResult r = retarget(clip, map);
  // World transforms: the rig's ankles follow the control-driven feet within a few mm.
  EXPECT_LT(r.quality.rms_mm, 5.0);
  EXPECT_LT(r.quality.max_mm, 15.0);
  EXPECT_NEAR(r.rig.height, 1.72, 0.05);
  EXPECT_TRUE(r.mass_from_stature);
  EXPECT_NEAR(r.rig.total_mass, kBodyMassIndex * r.rig.height * r.rig.height, 1e-9);
  EXPECT_TRUE(r.warnings.empty());
  // It walks: 1.2 m/s over 2 s.
  const int last = r.reference.frames() - 1;
  const Eigen::Vector3d travel = r.reference.pose(last, kPelvis).p - r.reference.pose(0, kPelvis).p;
  EXPECT_NEAR(travel.norm(), 2.4, 0.15);
}

// The export writes the rig's motion back through the IK parenting: an edited motion (pelvis
// 5 cm aside, left forearm bent 0.3 rad more) re-imports, maps by names and retargets as
// edited; the feet, whose control bones keep their source motion, are put on the rig's ankles.
// (Re-retargeting a motion whose feet turn differently would calibrate other soles: the
// edit leaves the feet's orientation alone.)
TEST(BoneNames, IkFeetCharacterExportsThroughItsControlBones) {
  const SourceScene scene = readScene(testData("ik_feet_character.glb"));
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  LinkTrajectory edited(r.reference.frames(), r.reference.dt());
  for (int t = 0; t < edited.frames(); ++t) {
    JointPose jp = jointPoseFromLinks(r.rig, r.reference.frame(t));
    jp.rotation[kForearmL - 1] = jp.rotation[kForearmL - 1] * Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
    jp.root_position.x() += 0.05;
    edited.setFrame(t, forwardKinematics(r.rig, jp));
  }
  const std::string dir = std::string(POISE_TEST_OUT) + "/bone_map_names";
  std::filesystem::create_directories(dir);
  exportGltf(dir + "/ik_feet_edited.glb", &scene, clip, r, edited);
  SourceClip back = importClip(dir + "/ik_feet_edited.glb");
  const BoneMap back_map = detectBoneMap(back.skeleton);
  EXPECT_EQ(back_map.name, "names");
  const RetargetResult rb = retarget(back, back_map);
  ASSERT_EQ(rb.reference.frames(), edited.frames());
  double pos_mm = 0.0, moved_mm = 0.0;
  for (int t = 0; t < edited.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      pos_mm = std::max(pos_mm, 1000.0 * (rb.reference.pose(t, l).p - edited.pose(t, l).p).norm());
      moved_mm = std::max(moved_mm, 1000.0 * (edited.pose(t, l).p - r.reference.pose(t, l).p).norm());
    }
  EXPECT_GT(moved_mm, 50.0) << "the edit is real";
  EXPECT_LT(pos_mm, 0.5);
  // The reference is the rig's own kinematics from the pelvis: where the exported feet really
  // are shows in the joint distance, rig ankle to Foot bone.
  EXPECT_LT(rb.quality.max_mm, 1.0) << "the feet stayed behind on their control bones";
}

TEST(StatureMass, GivenMassWinsAndOddStaturesWarn) {
  SourceClip clip = importClip(defaultClip());
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  EXPECT_TRUE(r.mass_from_stature);
  EXPECT_NEAR(r.rig.total_mass, 24.0 * r.rig.height * r.rig.height, 1e-9);
  EXPECT_TRUE(r.warnings.empty());
  RetargetOptions given;
  given.total_mass = 70.0;
  SourceClip again = importClip(defaultClip());
  const RetargetResult g = retarget(again, detectBoneMap(again.skeleton), given);
  EXPECT_FALSE(g.mass_from_stature);
  EXPECT_DOUBLE_EQ(g.rig.total_mass, 70.0);
  EXPECT_NEAR(g.rig.height, r.rig.height, 1e-12);
  // The same skeleton read in the wrong unit: 3 m tall, with a warning naming the stature.
  for (double unit : {0.05644 * 1.9, 0.05644 * 0.5}) {
    RetargetOptions o;
    o.unit_scale = unit;
    SourceClip odd = importClip(defaultClip());
    const RetargetResult w = retarget(odd, detectBoneMap(odd.skeleton), o);
    ASSERT_EQ(w.warnings.size(), 1u) << w.rig.height;
    EXPECT_NE(w.warnings[0].find("stature"), std::string::npos) << w.warnings[0];
    EXPECT_NEAR(w.rig.total_mass, massFromStature(w.rig.height), 1e-9);
    // The clip's report carries it.
    const JsonValue report = JsonValue::parse(retargetReportJson(odd, w));
    ASSERT_EQ(report["source"]["warnings"].items().size(), 1u);
    EXPECT_EQ(report["source"]["warnings"][size_t{0}].string(), w.warnings[0]);
    EXPECT_TRUE(report["source"]["mass_from_stature"].boolean());
  }
}

TEST(StatureMass, PoorRetargetWarns) {
  // Arms mapped to the legs' bones: the rig cannot follow, and the clip says so.
  SourceClip clip = importClip(defaultClip());
  BoneMap bad = detectBoneMap(clip.skeleton);
  std::swap(bad.links[kHandL], bad.links[kHandR]);
  const RetargetResult r = retarget(clip, bad);
  EXPECT_GT(r.quality.rms_mm, kRetargetRmsWarningMm);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("RMS"), std::string::npos) << r.warnings.back();
}
