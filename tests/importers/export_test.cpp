// glTF export on the source skeleton: every humanoid file we have is retargeted, written as
// .glb, validated with the Khronos glTF-Validator (when Node.js and the validator are set
// up), and re-imported through Poise to the same motion (0.1 mm, 0.01 degrees).
#include <gtest/gtest.h>

#include <algorithm>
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

struct Case {
  const char* where;
  const char* file;
  const char* animation = "";
  bool meshes = false;  // the source has a skinned mesh that must come back
};

std::string pathOf(const Case& c) {
  const std::string w = c.where;
  return (w == "shared" ? std::string(POISE_SHARED_DATA) : w == "tests" ? std::string(POISE_TEST_DATA) : std::string(POISE_TESTMODELS)) +
         "/" + c.file;
}

std::string outDir() {
  const std::string d = std::string(POISE_TEST_OUT) + "/export";
  std::filesystem::create_directories(d);
  return d;
}


class Export : public ::testing::TestWithParam<Case> {};

TEST_P(Export, WritesValidGlbThatReimportsToTheSameMotion) {
  const Case& c = GetParam();
  const std::string path = pathOf(c);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << "; not present here";
  const SourceScene scene = readScene(path);
  const BoneMap map = detectBoneMap(scene.skeleton, scene.is_joint);
  ImportOptions o;
  o.animation_name = c.animation;
  SourceClip clip = sampleClip(scene, o);
  const RetargetResult r = retarget(clip, map);

  std::string name = std::filesystem::path(c.file).stem().string() + (c.animation[0] ? std::string("_") + c.animation : "");
  const std::string out = outDir() + "/" + name + ".glb";
  exportGltf(out, &scene, clip, r, r.reference);

  // Re-import: same skeleton names, same bone map, same motion.
  const SourceScene back = readScene(out);
  // The units are in the joints: no "poise_units" node; a plain "poise_root" only over a
  // skeleton with several roots (a skin's joints need a common root).
  EXPECT_LT(back.skeleton.find("poise_units"), 0);
  const size_t roots = std::count_if(scene.skeleton.bones.begin(), scene.skeleton.bones.end(),
                                     [](const SourceBone& b) { return b.parent < 0; });
  EXPECT_EQ(back.skeleton.bones.size(), scene.skeleton.bones.size() + (roots > 1 ? 1 : 0));
  ASSERT_EQ(back.animations.size(), 1u);
  if (c.meshes) {
    EXPECT_EQ(back.meshes.size(), scene.meshes.size());
    size_t skinned = 0;
    for (const SourceMesh& m : back.meshes) skinned += !m.joints.empty();
    EXPECT_GT(skinned, 0u);
    for (const SourceMesh& m : back.meshes)
      for (const auto& w : m.vertex_weights) ASSERT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-5) << "weights renormalized";
    // Materials and embedded textures come along (CesiumMan has one JPEG/PNG texture).
    ASSERT_GE(back.materials.size(), scene.materials.size()) << "(assimp may add its default material)";
    for (size_t i = 0; i < scene.materials.size(); ++i)
      EXPECT_LT((back.materials[i].base_color - scene.materials[i].base_color).norm(), 1e-6) << "material " << i;
    size_t textures = 0, back_textures = 0;
    for (const SourceTexture& t : scene.textures) textures += !t.bytes.empty();
    for (const SourceTexture& t : back.textures) back_textures += !t.bytes.empty();
    EXPECT_EQ(back_textures, textures);
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
      ASSERT_EQ(back.meshes[i].uvs.size(), scene.meshes[i].uvs.size()) << "texture coordinates of mesh " << i;
      if (!scene.meshes[i].uvs.empty()) {
        EXPECT_LT((back.meshes[i].uvs[0] - scene.meshes[i].uvs[0]).norm(), 1e-6);
      }
    }
  }
  const BoneMap back_map = detectBoneMap(back.skeleton, back.is_joint);
  EXPECT_EQ(back_map.name, map.name);
  SourceClip back_clip = sampleClip(back);
  const RetargetResult rb = retarget(back_clip, back_map);
  ASSERT_EQ(rb.reference.frames(), r.reference.frames());
  double pos_mm = 0.0, rot_deg = 0.0;
  for (int t = 0; t < r.reference.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      pos_mm = std::max(pos_mm, 1000.0 * (rb.reference.pose(t, l).p - r.reference.pose(t, l).p).norm());
      rot_deg = std::max(rot_deg, rb.reference.pose(t, l).q.angularDistance(r.reference.pose(t, l).q) * 180.0 / M_PI);
    }
  std::string line;
  const int errors = validatorErrors(out, line);
  std::printf("[export] %s | %d frames | round trip %.4f mm %.5f deg | validator %s\n", name.c_str(),
              r.reference.frames(), pos_mm, rot_deg, errors < 0 ? ("skipped: " + line).c_str() : line.c_str());
  EXPECT_LT(pos_mm, 0.1);
  EXPECT_LT(rot_deg, 0.01);
  if (errors < 0) GTEST_SKIP() << "glTF-Validator not run: " << line;
  EXPECT_EQ(errors, 0) << line;
}

INSTANTIATE_TEST_SUITE_P(
    AllHumanoids, Export,
    ::testing::Values(Case{"tests", "cmu_01_01_jump.bvh"}, Case{"shared", "cmu_02_01_walk_mb.bvh"},
                      Case{"shared", "cmu_02_03_runjog_daz.bvh"}, Case{"shared", "cmu_131_01_start_walk_stop_max.bvh"},
                      Case{"shared", "cmu_07_01_walk_isaacgym.fbx"}, Case{"shared", "CesiumMan.glb", "", true},
                      Case{"shared", "RobotExpressive.glb", "Idle", true},
                      Case{"shared", "RobotExpressive.glb", "Walking", true},
                      Case{"shared", "RobotExpressive.glb", "Running", true},
                      // BVH/Boxing_Toes.bvh is refused: one motion line more than its Frames:.
                      Case{"models", "BVH/01_01.bvh"}, Case{"models", "BVH/01_03.bvh"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = std::string(info.param.file) + "_" + info.param.animation;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace

// Every root-motion mode, with the units baked or kept, passes the validator and re-imports
// with the source's bones (plus "root" for root-bone, plus "poise_units" when kept), to the
// same rig motion except in place.
TEST(Export, EveryRootMotionAndUnitsModeIsValid) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  for (RootMotion mode : {RootMotion::Hips, RootMotion::RootBone, RootMotion::InPlace})
    for (bool keep : {false, true}) {
      GltfExportOptions o;
      o.skeleton.root_motion = mode;
      o.skeleton.keep_units = keep;
      const std::string out = outDir() + "/modes_" + rootMotionName(mode) + (keep ? "_kept" : "") + ".glb";
      exportGltf(out, &scene, clip, r, r.reference, 0, o);
      const SourceScene back = readScene(out);
      EXPECT_EQ(back.skeleton.bones.size(), scene.skeleton.bones.size() + (mode == RootMotion::RootBone) + keep) << out;
      EXPECT_EQ(back.skeleton.find("root") >= 0, mode == RootMotion::RootBone) << out;
      EXPECT_EQ(back.skeleton.find("poise_units") >= 0, keep) << out;
      if (mode != RootMotion::InPlace) {
        // The same motion: the root bone only re-parents, kept units only move the scale.
        SourceClip back_clip = sampleClip(back);
        const RetargetResult rb = retarget(back_clip, detectBoneMap(back.skeleton, back.is_joint));
        ASSERT_EQ(rb.reference.frames(), r.reference.frames());
        double pos_mm = 0.0;
        for (int t = 0; t < r.reference.frames(); ++t)
          for (int l = 0; l < kLinkCount; ++l)
            pos_mm = std::max(pos_mm, 1000.0 * (rb.reference.pose(t, l).p - r.reference.pose(t, l).p).norm());
        EXPECT_LT(pos_mm, 0.1) << out;
      }
      std::string line;
      const int errors = validatorErrors(out, line);
      std::printf("[modes] %s: validator %s\n", out.c_str(), errors < 0 ? ("skipped: " + line).c_str() : line.c_str());
      if (errors >= 0) {
        EXPECT_EQ(errors, 0) << line;
      }
    }
}

TEST(Export, RigSkeletonForDebuggingIsValidAndFollowsTheLinks) {
  SourceClip clip = importClip(defaultClip());
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  const std::string out = outDir() + "/rig_cmu_01_01_jump.glb";
  exportRigGltf(out, InputFiles(clip.source_path), r.rig, r.reference);
  const SourceScene back = readScene(out);
  EXPECT_EQ(back.meshes.size(), static_cast<size_t>(kLinkCount)) << "a box per link";
  SourceClip rig_clip = sampleClip(back);
  ASSERT_EQ(rig_clip.frames, r.reference.frames());
  const int hand = rig_clip.skeleton.find("hand_l");
  ASSERT_GE(hand, 0);
  for (int t : {0, 40, 107})
    EXPECT_LT((rig_clip.worldAt(t)[hand].translation() - r.reference.pose(t, kHandL).p).norm(), 1e-4);
  std::string line;
  const int errors = validatorErrors(out, line);
  if (errors < 0) GTEST_SKIP() << "glTF-Validator not run: " << line;
  EXPECT_EQ(errors, 0) << line;
}

// The exported character skins to the same vertices as the source, frame by frame: joints
// remapped, inverse bind matrices kept, weights renormalized (compared with the source's
// weights renormalized the same way; the sample files' own weights do not sum to 1).
TEST(Export, SkinnedMeshPlaysAsTheSameCharacter) {
  for (const char* file : {"CesiumMan.glb", "RobotExpressive.glb"}) {
    const std::string path = std::string(POISE_SHARED_DATA) + "/" + file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << "; not present here";
    const SourceScene scene = readScene(path);
    ImportOptions o;
    o.animation_name = std::string(file) == "RobotExpressive.glb" ? "Walking" : "";
    SourceClip clip = sampleClip(scene, o);
    const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
    const std::string out = outDir() + "/skin_" + file;
    exportGltf(out, &scene, clip, r, r.reference);
    const SourceScene back = readScene(out);
    SourceClip back_clip = sampleClip(back);
    ASSERT_EQ(back.meshes.size(), scene.meshes.size());
    // Skinned vertex in rig space (metres, Y up): sum_k w_k * world(joint_k) * ibm_k * v.
    auto skin = [](const SourceMesh& m, const std::vector<Eigen::Affine3d>& world, size_t v) {
      const auto& w = m.vertex_weights[v];
      const double sum = w[0] + w[1] + w[2] + w[3];
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < 4; ++k) {
        if (w[k] <= 0.0f) continue;
        const int j = m.vertex_joints[v][k];
        const Eigen::Affine3d& joint = world[m.joints[j]];
        p += (w[k] / sum) * (joint * (Eigen::Affine3d(m.inverse_bind[j]) * m.positions[v].cast<double>()));
      }
      return p;
    };
    double worst = 0.0;
    size_t checked = 0;
    for (int t : {0, clip.frames / 2, clip.frames - 1}) {
      // Both in rig space: the source through its clip's to_rig_space, the export through
      // its units root node. Each mesh's joints index its own skeleton.
      const auto src = clip.worldAt(t);
      const auto dst = back_clip.worldAt(t);
      for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
        const SourceMesh& a = scene.meshes[mi];
        const SourceMesh& b = back.meshes[mi];
        if (a.joints.empty()) continue;
        ASSERT_EQ(a.positions.size(), b.positions.size());
        for (size_t v = 0; v < a.positions.size(); v += 7, ++checked) {
          const Eigen::Vector3d pa = skin(a, src, v);
          const Eigen::Vector3d pb = skin(b, dst, v);
          worst = std::max(worst, (pa - pb).norm());
        }
      }
    }
    std::printf("[skin] %s: %zu skinned vertex samples, worst distance %.3g mm\n", file, checked, 1000.0 * worst);
    EXPECT_GT(checked, 100u);
    EXPECT_LT(worst, 1e-4) << file;
  }
}

// The export takes any link trajectory of the rig (later: the cleaned result), not only the
// reference it came from: an edited motion (forearm bent 17 degrees more, pelvis 5 cm to the
// side) re-imports as exactly that motion.
TEST(Export, AnEditedLinkTrajectoryComesBackAsEdited) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const BoneMap map = detectBoneMap(scene.skeleton, scene.is_joint);
  const RetargetResult r = retarget(clip, map);
  LinkTrajectory edited(r.reference.frames(), r.reference.dt());
  for (int t = 0; t < edited.frames(); ++t) {
    JointPose jp = jointPoseFromLinks(r.rig, r.reference.frame(t));
    jp.rotation[kForearmL - 1] = jp.rotation[kForearmL - 1] * Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
    jp.root_position.x() += 0.05;
    edited.setFrame(t, forwardKinematics(r.rig, jp));
  }
  const std::string out = outDir() + "/edited_cmu_01_01_jump.glb";
  exportGltf(out, &scene, clip, r, edited);
  SourceClip back = importClip(out);
  const RetargetResult rb = retarget(back, detectBoneMap(back.skeleton));
  ASSERT_EQ(rb.reference.frames(), edited.frames());
  double pos_mm = 0.0, rot_deg = 0.0, moved_mm = 0.0;
  for (int t = 0; t < edited.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      pos_mm = std::max(pos_mm, 1000.0 * (rb.reference.pose(t, l).p - edited.pose(t, l).p).norm());
      rot_deg = std::max(rot_deg, rb.reference.pose(t, l).q.angularDistance(edited.pose(t, l).q) * 180.0 / M_PI);
      moved_mm = std::max(moved_mm, 1000.0 * (edited.pose(t, l).p - r.reference.pose(t, l).p).norm());
    }
  EXPECT_GT(moved_mm, 50.0) << "the edit is real";
  EXPECT_LT(pos_mm, 0.1);
  EXPECT_LT(rot_deg, 0.01);
}

// A motion re-grounded by +10 cm (as a cleanup of a range may do) goes back to the source's
// coordinates when the shift is passed along.
TEST(Export, GroundShiftOfTheMotionIsTakenOut) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  LinkTrajectory raised = r.reference;
  for (int t = 0; t < raised.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) raised.pose(t, l).p.y() += 0.1;
  GltfExportOptions o;
  o.ground_shift = 0.1;
  const std::string out = outDir() + "/raised_cmu_01_01_jump.glb";
  exportGltf(out, &scene, clip, r, raised, 0, o);
  SourceClip back = importClip(out);
  const auto a = back.worldAt(30), b = clip.worldAt(30);
  const int hips = clip.skeleton.find("Hips");
  EXPECT_LT((a[back.skeleton.find("Hips")].translation() - b[hips].translation()).norm(), 1e-6)
      << "the root where the source had it";
}
