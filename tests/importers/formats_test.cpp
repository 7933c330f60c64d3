// Every motion file we have, through import, bone map and retarget: each maps to the
// expected preset (or is refused with the right code) and retargets with a small joint error.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

struct Case {
  const char* where;  // "shared" (the example motion files, POISE_DATA_DIR) or "models" (/usr/share/assimp/models)
  const char* file;
  const char* preset;  // expected bone map; nullptr: refused as not a humanoid
  const char* animation = "";
  double max_rms_mm = 20.0;
  double min_height = 1.2, max_height = 2.1;  // metres
};

std::string pathOf(const Case& c) {
  return std::string(std::string(c.where) == "shared" ? POISE_SHARED_DATA : POISE_TESTMODELS) + "/" + c.file;
}

class Formats : public ::testing::TestWithParam<Case> {};

TEST_P(Formats, ImportsMapsAndRetargets) {
  const Case& c = GetParam();
  const std::string path = pathOf(c);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << "; not present here";
  const SourceScene scene = readScene(path);
  if (!c.preset) {
    try {
      detectBoneMap(scene.skeleton, scene.is_joint);
      FAIL() << path << " was taken for a humanoid";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::NotHumanoid);
      EXPECT_NE(std::string(e.what()).find("not a humanoid"), std::string::npos) << e.what();
    }
    return;
  }
  const BoneMap map = detectBoneMap(scene.skeleton, scene.is_joint);
  EXPECT_EQ(map.name, c.preset);
  ImportOptions o;
  o.animation_name = c.animation;
  SourceClip clip = sampleClip(scene, o);
  const RetargetResult r = retarget(clip, map);
  std::printf("[table] %s | %s | %s | unit %s | %d frames | rms %.1f mm | max %.1f mm | height %.2f m\n", c.file,
              scene.format.c_str(), map.name.c_str(), clip.unit_name.c_str(), clip.frames, r.quality.rms_mm,
              r.quality.max_mm, r.rig.height);
  EXPECT_GT(r.rig.height, c.min_height);
  EXPECT_LT(r.rig.height, c.max_height);
  EXPECT_LT(r.quality.rms_mm, c.max_rms_mm);
}

INSTANTIATE_TEST_SUITE_P(
    AllFiles, Formats,
    ::testing::Values(Case{"shared", "cmu_02_01_walk_mb.bvh", "cmu_motionbuilder"},
                      Case{"shared", "cmu_02_03_runjog_daz.bvh", "daz_poser"},
                      Case{"shared", "cmu_131_01_start_walk_stop_max.bvh", "cmu_3dsmax"},
                      Case{"shared", "cmu_07_01_walk_isaacgym.fbx", "cmu_motionbuilder"},
                      Case{"shared", "CesiumMan.glb", "topology"},
                      // glTF is in metres: RobotExpressive is a 4 m robot whose feet are
                      // IK-driven from its root, not children of its shins.
                      Case{"shared", "RobotExpressive.glb", "blender_lr", "Idle", 20.0, 3.0, 5.0},
                      Case{"shared", "RobotExpressive.glb", "blender_lr", "Walking", 20.0, 3.0, 5.0},
                      Case{"shared", "RobotExpressive.glb", "blender_lr", "Running", 20.0, 3.0, 5.0},
                      Case{"models", "BVH/01_01.bvh", "cmu_motionbuilder"},
                      Case{"models", "BVH/01_03.bvh", "cmu_motionbuilder"},
                      // BVH/Boxing_Toes.bvh is refused (one motion line more than its Frames:);
                      // HostileInput.AssimpsBoxingToesHasOneLineMoreThanItsFrames maps it mended.
                      // Refused: a spider, two bone chains, a branching chain, no skeleton at all.
                      Case{"models", "FBX/spider.fbx", nullptr},
                      Case{"models", "FBX/animation_with_skeleton.fbx", nullptr},
                      Case{"models", "FBX/huesitos.fbx", nullptr},
                      Case{"models", "glTF2/simple_skin/simple_skin.gltf", nullptr},
                      Case{"models", "Collada/duck.dae", nullptr},
                      Case{"models", "FBX/embedded_ascii/box.FBX", nullptr}),  // ASCII FBX
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = std::string(info.param.file) + "_" + info.param.animation;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace

namespace {

// The default CMU skeleton renamed into another naming: `left` maps CMU left-side and
// centre names to the naming's; the right side follows by `right_of`.
SourceClip renamed(const std::vector<std::pair<std::string, std::string>>& left,
                   std::string (*right_of)(const std::string&)) {
  SourceClip clip = importClip(defaultClip());
  auto cmuRight = [](std::string n) {
    for (auto [a, b] : {std::pair<const char*, const char*>{"Left", "Right"}, {"LHip", "RHip"}, {"EndSite_L", "EndSite_R"}}) {
      const size_t at = n.find(a);
      if (at != std::string::npos) return n.replace(at, std::strlen(a), b);
    }
    return std::string();
  };
  for (auto& bone : clip.skeleton.bones) {
    std::string name = bone.name;
    for (const auto& [from, to] : left) {
      if (bone.name == from) name = to;
      else if (cmuRight(from) == bone.name && !cmuRight(from).empty()) name = right_of(to);
    }
    bone.name = name;
  }
  return clip;
}

std::string sub(std::string s, const std::string& a, const std::string& b) {
  const size_t at = s.rfind(a);
  return at == std::string::npos ? s : s.replace(at, a.size(), b);
}
std::string mixamoRight(const std::string& n) { return sub(n, "Left", "Right"); }
std::string unrealRight(const std::string& n) { return sub(n, "_l", "_r"); }
std::string dotRight(const std::string& n) { return sub(n, ".L", ".R"); }

void expectPreset(SourceClip clip, const std::string& preset) {
  const BoneMap map = detectBoneMap(clip.skeleton);
  EXPECT_EQ(map.name, preset);
  const RetargetResult r = retarget(clip, map);
  EXPECT_LT(r.quality.rms_mm, 20.0) << preset;
  EXPECT_GT(r.rig.height, 1.4) << preset;
}

}  // namespace

TEST(Presets, MixamoUnrealRigifyAndDotLRNamingsAreDetected) {
  expectPreset(renamed({{"Hips", "mixamorig:Hips"}, {"LowerBack", "mixamorig:Spine"}, {"Spine", "mixamorig:Spine1"},
                        {"Spine1", "mixamorig:Spine2"}, {"Neck", "mixamorig:NeckBase"}, {"Neck1", "mixamorig:Neck"},
                        {"Head", "mixamorig:Head"}, {"EndSite_Head", "mixamorig:HeadTop_End"},
                        {"LeftShoulder", "mixamorig:LeftShoulder"}, {"LeftArm", "mixamorig:LeftArm"},
                        {"LeftForeArm", "mixamorig:LeftForeArm"}, {"LeftHand", "mixamorig:LeftHand"},
                        {"EndSite_LFingers", "mixamorig:LeftHandMiddle4"}, {"LeftUpLeg", "mixamorig:LeftUpLeg"},
                        {"LeftLeg", "mixamorig:LeftLeg"}, {"LeftFoot", "mixamorig:LeftFoot"},
                        {"LeftToeBase", "mixamorig:LeftToeBase"}, {"EndSite_LeftToeBase", "mixamorig:LeftToe_End"}},
                       mixamoRight),
               "mixamo");
  expectPreset(renamed({{"Hips", "pelvis"}, {"LowerBack", "spine_01"}, {"Spine", "spine_02"}, {"Spine1", "spine_03"},
                        {"Neck1", "neck_01"}, {"Head", "head"}, {"LeftShoulder", "clavicle_l"}, {"LeftArm", "upperarm_l"},
                        {"LeftForeArm", "lowerarm_l"}, {"LeftHand", "hand_l"}, {"EndSite_LFingers", "middle_03_l"},
                        {"LeftUpLeg", "thigh_l"}, {"LeftLeg", "calf_l"}, {"LeftFoot", "foot_l"}, {"LeftToeBase", "ball_l"}},
                       unrealRight),
               "unreal_mannequin");
  expectPreset(renamed({{"Hips", "DEF-spine"}, {"LowerBack", "DEF-spine.001"}, {"Spine", "DEF-spine.002"},
                        {"Spine1", "DEF-spine.003"}, {"Neck1", "DEF-spine.004"}, {"Head", "DEF-spine.006"},
                        {"LeftShoulder", "DEF-shoulder.L"}, {"LeftArm", "DEF-upper_arm.L"},
                        {"LeftForeArm", "DEF-forearm.L"}, {"LeftHand", "DEF-hand.L"},
                        {"EndSite_LFingers", "DEF-f_middle.03.L"}, {"LeftUpLeg", "DEF-thigh.L"},
                        {"LeftLeg", "DEF-shin.L"}, {"LeftFoot", "DEF-foot.L"}, {"LeftToeBase", "DEF-toe.L"}},
                       dotRight),
               "blender_rigify");
  expectPreset(renamed({{"Hips", "Hips"}, {"LowerBack", "Abdomen"}, {"Spine", "SpineMid"}, {"Spine1", "Torso"},
                        {"Neck1", "Neck"}, {"Neck", "NeckBase"}, {"Head", "Head"}, {"EndSite_Head", "Head_end"},
                        {"LeftShoulder", "Shoulder.L"}, {"LeftArm", "UpperArm.L"}, {"LeftForeArm", "LowerArm.L"},
                        {"LeftHand", "Hand.L"}, {"LeftUpLeg", "UpperLeg.L"}, {"LeftLeg", "LowerLeg.L"},
                        {"LeftFoot", "Foot.L"}, {"EndSite_LeftToeBase", "Foot.L_end"}},
                       dotRight),
               "blender_lr");
}
