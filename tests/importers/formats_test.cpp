// Every motion file we have, through import, bone map and retarget: each maps to the
// expected preset (or is refused with the right code) and retargets with a small joint error.
#include <gtest/gtest.h>

#include <cstdio>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

struct Case {
  const char* where;  // "shared" (../shared/data) or "models" (/usr/share/assimp/models)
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
                      Case{"models", "BVH/Boxing_Toes.bvh", "topology"},
                      Case{"models", "FBX/spider.fbx", nullptr}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = std::string(info.param.file) + "_" + info.param.animation;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
