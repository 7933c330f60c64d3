// Frame rates and several animations per file: the source's own rate is found from its keys,
// an export at that rate gives the source's keys back, a motion is resampled to another rate,
// and every animation of a file (names, morph target weights, material, texture) goes into
// one .glb that the Khronos validator passes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "gltf_validator.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

std::string outDir() {
  const std::string d = std::string(POISE_TEST_OUT) + "/animations";
  std::filesystem::create_directories(d);
  return d;
}


// Every animation of a file, each sampled at the solve's 60 Hz and retargeted, exported at
// its own source rate into one file.
std::vector<ExportAnimation> everyAnimation(const SourceScene& scene, std::vector<SourceClip>& clips,
                                            std::vector<RetargetResult>& retargets) {
  const BoneMap map = detectBoneMap(scene.skeleton, scene.is_joint);
  clips.clear();
  retargets.clear();
  clips.reserve(scene.animations.size());
  retargets.reserve(scene.animations.size());
  std::vector<ExportAnimation> out;
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    ImportOptions o;
    o.animation_index = static_cast<int>(a);
    clips.push_back(sampleClip(scene, o));
    retargets.push_back(retarget(clips.back(), map));
    ExportMotion m;
    m.clip = &clips.back();
    m.retarget = &retargets.back();
    m.animation_index = static_cast<int>(a);
    m.name = scene.animations[a].name;
    out.push_back(exportAnimation(&scene, m, sourceFrameRate(scene.animations[a])));
  }
  return out;
}

}  // namespace

TEST(SourceRate, IsTheFilesOwnKeySpacing) {
  const SourceScene bvh = readScene(defaultClip());
  ASSERT_EQ(bvh.animations.size(), 1u);
  EXPECT_EQ(sourceFrameRate(bvh.animations[0]), 120.0) << "Frame Time .0083333";
  EXPECT_EQ(framesAt(bvh.animations[0], 120.0), 216);
  const SourceScene glb = readScene(testData("multi_anim_morph.glb"));
  ASSERT_EQ(glb.animations.size(), 3u);
  const double rates[3] = {30.0, 24.0, 25.0};
  const int frames[3] = {31, 13, 21};
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(sourceFrameRate(glb.animations[a]), rates[a]) << glb.animations[a].name << " (float key times)";
    EXPECT_EQ(framesAt(glb.animations[a], rates[a]), frames[a]) << glb.animations[a].name;
  }
  // No channel with two keys: no rate.
  SourceAnimation still;
  NodeChannel c;
  c.node = 0;
  c.rotation_times = {0.0};
  c.rotations = {Eigen::Quaterniond::Identity()};
  still.channels.push_back(c);
  EXPECT_EQ(sourceFrameRate(still), 0.0);
  // Hand-set poses are no sampling: keys on no common grid, or a grid under 12 Hz.
  SourceAnimation poses = still;
  poses.channels[0].rotation_times = {0.0, 0.1, 0.35, 0.45, 1.2};
  poses.channels[0].rotations.assign(5, Eigen::Quaterniond::Identity());
  EXPECT_EQ(sourceFrameRate(poses), 0.0) << "intervals 0.1, 0.25, 0.1, 0.75";
  poses.channels[0].rotation_times = {0.0, 0.5, 1.0, 1.5, 2.0};
  EXPECT_EQ(sourceFrameRate(poses), 0.0) << "2 Hz";
  poses.channels[0].rotation_times = {0.0, 0.1, 0.2, 0.3, 0.6};
  EXPECT_EQ(sourceFrameRate(poses), 0.0) << "10 Hz";
  poses.channels[0].rotation_times = {0.0, 1 / 15.0, 2 / 15.0, 3 / 15.0, 0.5};
  EXPECT_EQ(sourceFrameRate(poses), 15.0) << "three of four intervals on a 15 Hz grid";
}

// BVH at 120 Hz in, solved at 60 Hz, the reference exported at the source's rate: the same
// frame count and frame time come back, and every joint where the source had it (0.1 mm).
TEST(SourceRate, ReferenceExportedAtTheSourceRateGivesBackTheSourceKeys) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);  // 60 Hz, the solve's rate
  ASSERT_EQ(clip.rate, 60.0);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  ExportMotion m;
  m.clip = &clip;
  m.retarget = &r;
  m.animation_index = 0;
  m.name = "Motion";
  const ExportAnimation a = exportAnimation(&scene, m, sourceFrameRate(scene.animations[0]));
  EXPECT_EQ(a.frames, 216);
  EXPECT_DOUBLE_EQ(a.dt, 1.0 / 120.0);
  const std::string out = outDir() + "/jump_source_rate.glb";
  exportGltfAnimations(out, &scene, clip, {a});

  const SourceScene back = readScene(out);
  ASSERT_EQ(back.animations.size(), 1u);
  EXPECT_EQ(sourceFrameRate(back.animations[0]), 120.0);
  EXPECT_EQ(framesAt(back.animations[0], 120.0), 216);
  ImportOptions at120;
  at120.sample_rate = 120.0;
  SourceClip source = sampleClip(scene, at120);
  source.to_rig_space = clip.to_rig_space;  // the source in metres, Y up, as the export's units root puts it
  const SourceClip again = sampleClip(back, at120);
  ASSERT_EQ(again.frames, 216);
  double worst_mm = 0.0;
  for (int t = 0; t < 216; ++t) {
    const auto a_world = source.worldAt(t), b_world = again.worldAt(t);
    for (size_t b = 0; b < source.skeleton.bones.size(); ++b) {
      const int in_back = again.skeleton.find(source.skeleton.bones[b].name);
      ASSERT_GE(in_back, 0) << source.skeleton.bones[b].name;
      worst_mm = std::max(worst_mm, 1000.0 * (a_world[b].translation() - b_world[in_back].translation()).norm());
    }
  }
  std::printf("[rate] 120 Hz source exported at its rate: %d frames, worst joint %.4f mm\n", again.frames, worst_mm);
  EXPECT_LT(worst_mm, 0.1);
}

// Another motion than the reference (a cleanup's) is resampled in time: at 120 Hz its every
// other frame is a 60 Hz frame and the frames between are interpolated; a rate outside
// (0, 1000] is refused.
TEST(SourceRate, AMotionIsResampledToTheExportRate) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  LinkTrajectory motion = r.reference;  // not the reference object: resampled, not retargeted again
  ExportMotion m;
  m.clip = &clip;
  m.retarget = &r;
  m.motion = &motion;
  m.animation_index = 0;
  const ExportAnimation at120 = exportAnimation(&scene, m, 120.0);
  EXPECT_EQ(at120.frames, 2 * (clip.frames - 1) + 1);
  const ExportAnimation at60 = exportAnimation(&scene, m, 0.0);
  ASSERT_EQ(at60.frames, clip.frames);
  const size_t nb = clip.skeleton.bones.size();
  const int hips = clip.skeleton.find("Hips");
  double same = 0.0, between = 0.0;
  for (int t = 0; t + 1 < clip.frames; ++t) {
    same = std::max(same, (at120.locals[2 * t * nb + hips].translation - at60.locals[t * nb + hips].translation).norm());
    const Eigen::Vector3d mid = 0.5 * (at60.locals[t * nb + hips].translation + at60.locals[(t + 1) * nb + hips].translation);
    between = std::max(between, (at120.locals[(2 * t + 1) * nb + hips].translation - mid).norm());
  }
  EXPECT_LT(same, 1e-9);
  EXPECT_LT(between, 0.05) << "file units (CMU, 5.6 cm): interpolated between its neighbours";
  EXPECT_THROW(exportAnimation(&scene, m, 1001.0), Error);
  EXPECT_THROW(exportAnimation(&scene, m, -1.0), Error);
}

// The committed three-animation file (tests/data/README.md): every animation comes back under
// its name at its own rate, the face's two morph targets with their names, each animation's
// weights as in the source, the material and its texture; the validator finds no error.
TEST(MultiAnimation, EveryAnimationWithMorphWeightsMaterialAndTexture) {
  const SourceScene scene = readScene(testData("multi_anim_morph.glb"));
  std::vector<SourceClip> clips;
  std::vector<RetargetResult> retargets;
  const std::vector<ExportAnimation> anims = everyAnimation(scene, clips, retargets);
  ASSERT_EQ(anims.size(), 3u);
  const std::string out = outDir() + "/multi_anim_morph.glb";
  exportGltfAnimations(out, &scene, clips[0], anims);

  const SourceScene back = readScene(out);
  ASSERT_EQ(back.animations.size(), 3u);
  for (size_t a = 0; a < 3; ++a) {
    const SourceAnimation &x = scene.animations[a], &y = back.animations[a];
    EXPECT_EQ(y.name, x.name);
    EXPECT_EQ(sourceFrameRate(y), sourceFrameRate(x)) << x.name;
    EXPECT_EQ(framesAt(y, sourceFrameRate(y)), framesAt(x, sourceFrameRate(x))) << x.name;
    ASSERT_EQ(y.morph_channels.size(), 1u) << x.name;
    ASSERT_EQ(y.morph_channels[0].targets, 2);
    // The weights at every source key time, as in the source.
    double worst = 0.0;
    std::vector<double> wx(2), wy(2);
    for (double t : x.morph_channels[0].times) {
      sampleMorphWeights(x.morph_channels[0], t, wx.data());
      sampleMorphWeights(y.morph_channels[0], t, wy.data());
      worst = std::max({worst, std::abs(wx[0] - wy[0]), std::abs(wx[1] - wy[1])});
    }
    EXPECT_LT(worst, 1e-6) << x.name;
  }
  ASSERT_EQ(back.meshes.size(), 1u);
  ASSERT_EQ(back.meshes[0].morph_targets.size(), 2u);
  EXPECT_EQ(back.meshes[0].morph_targets[0].name, "Smile");
  EXPECT_EQ(back.meshes[0].morph_targets[1].name, "Blink");
  double delta = 0.0;
  for (size_t v = 0; v < scene.meshes[0].positions.size(); ++v)
    for (int t = 0; t < 2; ++t)
      delta = std::max(delta, double((back.meshes[0].morph_targets[t].position_deltas[v] -
                                      scene.meshes[0].morph_targets[t].position_deltas[v]).norm()));
  EXPECT_LT(delta, 1e-7);
  ASSERT_GE(back.materials.size(), 1u);
  EXPECT_EQ(back.materials[0].name, "FaceMaterial");
  ASSERT_GE(back.materials[0].texture, 0);
  EXPECT_EQ(back.textures[back.materials[0].texture].bytes, scene.textures[scene.materials[0].texture].bytes)
      << "the PNG itself";
  std::string line;
  const int errors = validatorErrors(out, line);
  std::printf("[multi] %s\n", line.c_str());
  if (errors < 0) GTEST_SKIP() << "glTF-Validator not run: " << line;
  EXPECT_EQ(errors, 0) << line;
}

// RobotExpressive: 14 animations in, 14 out, each with its face weights.
TEST(MultiAnimation, RobotExpressiveKeepsAllFourteen) {
  POISE_REQUIRE_SHARED("RobotExpressive.glb", path);
  const SourceScene scene = readScene(path);
  ASSERT_EQ(scene.animations.size(), 14u);
  std::vector<SourceClip> clips;
  std::vector<RetargetResult> retargets;
  const std::vector<ExportAnimation> anims = everyAnimation(scene, clips, retargets);
  const std::string out = outDir() + "/RobotExpressive_all.glb";
  exportGltfAnimations(out, &scene, clips[0], anims);
  const SourceScene back = readScene(out);
  ASSERT_EQ(back.animations.size(), 14u);
  for (size_t a = 0; a < 14; ++a) {
    EXPECT_EQ(back.animations[a].name, scene.animations[a].name);
    EXPECT_EQ(back.animations[a].morph_channels.size(), 1u) << scene.animations[a].name;
    EXPECT_EQ(framesAt(back.animations[a], 24.0), framesAt(scene.animations[a], 24.0)) << scene.animations[a].name;
  }
  size_t morphed = 0;
  for (const SourceMesh& m : back.meshes) morphed += m.morph_targets.size() == 3;
  EXPECT_EQ(morphed, 3u) << "the face's three primitives, each with Angry, Surprised, Sad";
  std::string line;
  const int errors = validatorErrors(out, line);
  std::printf("[multi] %s\n", line.c_str());
  if (errors < 0) GTEST_SKIP() << "glTF-Validator not run: " << line;
  EXPECT_EQ(errors, 0) << line;
}

TEST(MultiAnimation, RefusesNothingToWriteAndMismatchedPoses) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  EXPECT_THROW(gltfBinary(&scene, clip, std::vector<ExportAnimation>{}), Error);
  ExportAnimation bad;
  bad.frames = 2;
  bad.dt = 1.0 / 60.0;
  bad.locals.resize(3);
  EXPECT_THROW(gltfBinary(&scene, clip, {bad}), Error);
}
