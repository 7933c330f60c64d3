// FBX and BVH out, chosen by the output's extension: the default clip retargeted, written,
// read back through Poise's importer and retargeted again comes back as the same reference
// (0.1 mm, 0.01 degrees, as the glTF export), and every source joint lands where it was, frame
// by frame. Also: the extension check, and what each writer puts in the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <iterator>
#include <sstream>

#include "error_of.hpp"
#include "poise/error.hpp"
#include "poise/output_file.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/bvh_export.hpp"
#include "poise/importers/fbx_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/motion_export.hpp"
#include "poise/importers/retarget.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

std::string outPath(const std::string& name) {
  const std::string d = std::string(POISE_TEST_OUT) + "/export_formats";
  std::filesystem::create_directories(d);
  return d + "/" + name;
}

double degrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::Quaterniond(a).angularDistance(Eigen::Quaterniond(b)) * 180.0 / M_PI;
}

struct RoundTrip {
  double link_mm = 0, link_deg = 0;    // the re-retargeted reference against the first
  double joint_mm = 0, joint_deg = 0;  // every source joint's world position and rotation (from rest)
  size_t joints = 0;
};

// What every writer is given: the reference at the clip's rate through the export stage
// (metres baked into the joints, root motion on the hips).
ExportSkeleton stageOf(const SourceScene& scene, const SourceClip& clip, const RetargetResult& r) {
  ExportMotion m;
  m.clip = &clip;
  m.retarget = &r;
  const ExportAnimation a = exportAnimation(&scene, m, 0.0);
  return exportSkeleton(clip, a.locals, a.frames, a.dt, skeletonOptionsFor(clip, r));
}

RoundTrip roundTrip(const std::string& ext, SourceScene* back_out = nullptr, const std::string& path = defaultClip(),
                    const std::string& animation = "") {
  const SourceScene scene = readScene(path);
  const BoneMap map = detectBoneMap(scene.skeleton, scene.is_joint);
  ImportOptions o;
  o.animation_name = animation;
  SourceClip clip = sampleClip(scene, o);
  const RetargetResult r = retarget(clip, map);
  const std::string out =
      outPath(std::filesystem::path(path).stem().string() + (animation.empty() ? "" : "_" + animation) + ext);
  exportMotion(out, &scene, clip, r, r.reference);

  const SourceScene back = readScene(out);
  const BoneMap back_map = detectBoneMap(back.skeleton, back.is_joint);
  EXPECT_EQ(back_map.name, map.name);
  EXPECT_EQ(back.animations.size(), 1u);
  SourceClip back_clip = sampleClip(back);
  const RetargetResult rb = retarget(back_clip, back_map);
  EXPECT_EQ(rb.reference.frames(), r.reference.frames());
  RoundTrip rt;
  for (int t = 0; t < std::min(r.reference.frames(), rb.reference.frames()); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      rt.link_mm = std::max(rt.link_mm, 1000.0 * (rb.reference.pose(t, l).p - r.reference.pose(t, l).p).norm());
      rt.link_deg = std::max(rt.link_deg, rb.reference.pose(t, l).q.angularDistance(r.reference.pose(t, l).q) * 180.0 / M_PI);
    }
  // The source joints, both sides in rig space (metres, Y up): what the export stage wrote
  // against what came back, rotations relative to each side's rest (BVH's rest is world-aligned).
  const ExportSkeleton w = stageOf(scene, clip, r);
  const auto rest_a = w.restWorld();
  const auto rest_b = back_clip.restWorld();
  for (int t = 0; t < std::min(w.frames, back_clip.frames); ++t) {
    const auto a = w.worldAt(t);
    const auto b = back_clip.worldAt(t);
    for (size_t i = 0; i < clip.skeleton.bones.size(); ++i) {
      const size_t k = static_cast<size_t>(w.written_of_source[i]);
      // A name met twice (glTF allows it) is written once as is and then suffixed.
      if (clip.skeleton.find(clip.skeleton.bones[i].name) != static_cast<int>(i)) continue;
      const int j = back_clip.skeleton.find(clip.skeleton.bones[i].name);
      if (j < 0) {
        ADD_FAILURE() << "bone " << clip.skeleton.bones[i].name << " did not come back";
        continue;
      }
      rt.joint_mm = std::max(rt.joint_mm, 1000.0 * (a[k].translation() - b[j].translation()).norm());
      rt.joint_deg = std::max(rt.joint_deg, degrees(a[k].rotation() * rest_a[k].rotation().transpose(),
                                                    b[j].rotation() * rest_b[j].rotation().transpose()));
      ++rt.joints;
    }
  }
  std::printf("[export %s] ground offset %.5f -> %.5f m, unit %.6f -> %.6f\n", ext.c_str(), r.ground_offset,
              rb.ground_offset, clip.unit_scale, back_clip.unit_scale);
  std::printf("[export %s %s] %d frames | reference %.5f mm %.6f deg | %zu joint poses %.5f mm %.6f deg\n", ext.c_str(),
              out.c_str(), r.reference.frames(), rt.link_mm, rt.link_deg, rt.joints, rt.joint_mm, rt.joint_deg);
  if (back_out) *back_out = back;
  return rt;
}

}  // namespace

TEST(ExportFormats, BvhReimportsToTheSameMotion) {
  const RoundTrip rt = roundTrip(".bvh");
  EXPECT_GT(rt.joints, 0u);
  EXPECT_LT(rt.link_mm, 0.1);
  EXPECT_LT(rt.link_deg, 0.01);
  EXPECT_LT(rt.joint_mm, 0.1);
  EXPECT_LT(rt.joint_deg, 0.01);
}

TEST(ExportFormats, FbxReimportsToTheSameMotion) {
  SourceScene back;
  const RoundTrip rt = roundTrip(".fbx", &back);
  EXPECT_GT(rt.joints, 0u);
  EXPECT_LT(rt.link_mm, 0.1);
  EXPECT_LT(rt.link_deg, 0.01);
  EXPECT_LT(rt.joint_mm, 0.1);
  EXPECT_LT(rt.joint_deg, 0.01);
  // A bone-only source gets the placeholder skin that makes its bones LimbNodes: one
  // triangle bound to the root, every other bone in its skin without weights.
  ASSERT_EQ(back.meshes.size(), 1u);
  EXPECT_EQ(back.meshes[0].name, kFbxPlaceholderMesh);
  EXPECT_EQ(back.meshes[0].positions.size(), 3u);
  // No key reduction: every bone keyed at every frame (rotations as float Euler angles,
  // docs/export.md), and the stack's length is the clip's, not whole seconds.
  ASSERT_EQ(back.animations.size(), 1u);
  EXPECT_NEAR(back.animations[0].duration, 107.0 / 60.0, 1e-6);
  size_t full = 0;
  for (const NodeChannel& c : back.animations[0].channels)
    full += c.rotation_times.size() == 108u && c.position_times.size() == 108u;
  EXPECT_EQ(full, 38u) << "a channel per source bone, 108 keys each";
}

// The example files (skipped without them): skinned meshes with textures, duplicate node
// names, 120 Hz mocap, the CMU FBX conversion.
class ExportFormatsShared : public ::testing::TestWithParam<std::tuple<const char*, const char*, const char*>> {};

TEST_P(ExportFormatsShared, ReimportsToTheSameMotion) {
  const auto [file, animation, ext] = GetParam();
  const std::string path = std::string(POISE_SHARED_DATA) + "/" + file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << "; not present here";
  const RoundTrip rt = roundTrip(ext, nullptr, path, animation);
  EXPECT_LT(rt.link_mm, 0.1);
  EXPECT_LT(rt.link_deg, 0.01);
  EXPECT_LT(rt.joint_mm, 0.1);
  EXPECT_LT(rt.joint_deg, 0.01);
}

INSTANTIATE_TEST_SUITE_P(
    Examples, ExportFormatsShared,
    ::testing::Combine(::testing::Values("CesiumMan.glb", "cmu_02_01_walk_mb.bvh", "cmu_07_01_walk_isaacgym.fbx"),
                       ::testing::Values(""), ::testing::Values(".fbx", ".bvh", ".glb")),
    [](const auto& info) {
      std::string n = std::string(std::get<0>(info.param)) + std::get<2>(info.param);
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(ExportFormats, RobotExpressiveWithDuplicateNamesToFbx) {
  const std::string path = std::string(POISE_SHARED_DATA) + "/RobotExpressive.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << "; not present here";
  SourceScene back;
  const RoundTrip rt = roundTrip(".fbx", &back, path, "Walking");
  EXPECT_LT(rt.link_mm, 0.1);
  EXPECT_LT(rt.link_deg, 0.01);
  EXPECT_LT(rt.joint_mm, 0.1);
  EXPECT_LT(rt.joint_deg, 0.01);
  size_t skinned = 0;
  for (const SourceMesh& m : back.meshes) skinned += !m.joints.empty();
  EXPECT_EQ(back.meshes.size(), 19u) << "every mesh comes back";
  EXPECT_EQ(skinned, 4u);
}

TEST(ExportFormats, TheExtensionPicksTheFormatAndAnyOtherIsRefused) {
  EXPECT_EQ(motionFormatOf("a/b.glb"), MotionFormat::Glb);
  EXPECT_EQ(motionFormatOf("a/b.FBX"), MotionFormat::Fbx);
  EXPECT_EQ(motionFormatOf("b.Bvh"), MotionFormat::Bvh);
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  for (const char* name : {"x.gltf", "x.obj", "x", "x.fbx.txt", "dir.fbx/x"}) {
    const std::string path = outPath(name);
    std::filesystem::remove(path);
    const auto [code, message] = errorOf([&] { exportMotion(path, &scene, clip, r, r.reference); });
    EXPECT_EQ(code, ErrorCode::InvalidArgument) << name;
    EXPECT_NE(message.find(".glb, .fbx or .bvh"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(path)) << name;
  }
  // Each file holds what its name says; none is written over the input.
  exportMotion(outPath("Upper.GLB"), &scene, clip, r, r.reference);
  exportMotion(outPath("Upper.FBX"), &scene, clip, r, r.reference);
  exportMotion(outPath("Upper.BVH"), &scene, clip, r, r.reference);
  EXPECT_EQ(readFile(outPath("Upper.GLB")).substr(0, 4), "glTF");
  EXPECT_EQ(readFile(outPath("Upper.FBX")).substr(0, 18), "Kaydara FBX Binary");
  EXPECT_EQ(readFile(outPath("Upper.BVH")).substr(0, 9), "HIERARCHY");
  const std::string copy = outPath("input_copy.bvh");
  std::filesystem::copy_file(defaultClip(), copy, std::filesystem::copy_options::overwrite_existing);
  const SourceScene own = readScene(copy);
  SourceClip own_clip = sampleClip(own);
  const std::string before = readFile(copy);
  EXPECT_EQ(errorOf([&] { exportMotion(copy, &own, own_clip, r, r.reference); }).first, ErrorCode::IoFailed);
  EXPECT_EQ(readFile(copy), before);
}

// BVH's Euler angles: continuous across frames, and the ZXY product reproduces every rotation,
// including at the gimbal lock (X = 90 degrees) and past it.
TEST(ExportFormats, BvhAnglesAreContinuousAndExactThroughTheGimbalLock) {
  WrittenMotion m;
  m.skeleton.bones = {SourceBone{"Hips", -1, {}}, SourceBone{"Knee", 0, {}}};
  m.skeleton.bones[1].rest.translation = Eigen::Vector3d(0, -0.5, 0);
  m.dt = 1.0 / 30.0;
  m.frames = 91;
  for (int f = 0; f < m.frames; ++f) {
    BoneTransform hips, knee;
    hips.rotation = Eigen::AngleAxisd(f * 4.0 * M_PI / 180.0, Eigen::Vector3d::UnitY());  // turns 360 degrees
    knee.translation = Eigen::Vector3d(0, -0.5, 0);
    // Flexes 0..180 degrees about X (its ZXY middle angle, locked at frame 45), twisted about Y.
    knee.rotation = Eigen::AngleAxisd(f * 2.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
    m.locals.push_back(hips);
    m.locals.push_back(knee);
  }
  const std::string text = bvhText(m);
  const SourceScene back = readSceneFromMemory(text.data(), text.size(), "bvh");
  ImportOptions o;
  o.sample_rate = 30.0;
  const SourceClip clip = sampleClip(back, o);
  ASSERT_EQ(clip.frames, m.frames);
  const int knee = clip.skeleton.find("Knee");
  ASSERT_GE(knee, 0);
  double worst = 0.0;
  for (int f = 0; f < m.frames; ++f) {
    const Eigen::Quaterniond want = m.locals[f * 2].rotation * m.locals[f * 2 + 1].rotation;
    const Eigen::Quaterniond got(clip.worldAt(f)[knee].rotation());
    worst = std::max(worst, got.angularDistance(want) * 180.0 / M_PI);
  }
  EXPECT_LT(worst, 1e-4) << "degrees";
  // Continuity: no value jumps by more than 30 degrees between frames (the motion moves 4).
  std::istringstream lines(text.substr(text.find("Frame Time:")));
  std::string line;
  std::getline(lines, line);
  std::vector<double> prev;
  double jump = 0.0;
  while (std::getline(lines, line)) {
    std::istringstream v(line);
    std::vector<double> row{std::istream_iterator<double>(v), std::istream_iterator<double>()};
    if (!prev.empty())
      for (size_t i = 3; i < row.size(); ++i) jump = std::max(jump, std::abs(row[i] - prev[i]));
    prev = row;
  }
  EXPECT_LT(jump, 30.0);
}

// A known loss of assimp 5.2.5's FBX exporter (docs/export.md): a skin's bind pose
// (its clusters' TransformLink) is written from the bones' rest transforms, not from the
// source's inverse bind matrices, so a file whose bind pose is not its rest pose (CesiumMan)
// comes back bound at the rest pose. This test holds that, so a fix shows.
// A scaled node above the joints (the CMU FBX's 100 on its "07_01" node) with the joints'
// translations in metres: written as they are, they are a hundredth of their length, and
// assimp's FBX reader drops translations that small. The writer carries the scale into the
// children's translations instead: every joint comes back where it was, at rest too.
TEST(ExportFormats, FbxKeepsJointsBelowAScaledNode) {
  WrittenMotion w;
  w.frames = 2;
  w.dt = 1.0 / 30.0;
  const char* names[] = {"scaled", "hips", "finger", "tip"};
  for (int b = 0; b < 4; ++b) {
    SourceBone bone;
    bone.name = names[b];
    bone.parent = b - 1;
    w.skeleton.bones.push_back(bone);
  }
  w.skeleton.bones[0].rest.scale = Eigen::Vector3d::Constant(100.0);
  w.skeleton.bones[1].rest.translation = Eigen::Vector3d(0.0, 0.009, 0.0);    // 0.9 m
  w.skeleton.bones[2].rest.translation = Eigen::Vector3d(0.0, 0.0003, 0.0);   // 30 mm
  w.skeleton.bones[3].rest.translation = Eigen::Vector3d(0.0002, 0.0, 0.0);   // 20 mm
  for (int f = 0; f < w.frames; ++f)
    for (int b = 0; b < 4; ++b) {
      BoneTransform l = w.skeleton.bones[b].rest;
      if (b == 2) l.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * f, Eigen::Vector3d::UnitZ()));
      w.locals.push_back(l);
    }
  const std::string out = outPath("scaled_node.fbx");
  writeOutputFile(out, fbxBinary(nullptr, w), {}, "the FBX export");
  const SourceScene back = readScene(out);
  ImportOptions io;
  io.sample_rate = 1.0 / w.dt;
  const SourceClip bc = sampleClip(back, io);
  ASSERT_EQ(bc.frames, w.frames);
  // The rest pose (what a retarget calibrates against) and every frame; -1: the rest.
  double worst = 0.0;
  for (int f = -1; f < w.frames; ++f) {
    const auto got = f < 0 ? bc.restWorld() : bc.worldAt(f);
    Eigen::Affine3d want = Eigen::Affine3d::Identity();
    for (int b = 0; b < 4; ++b) {
      want = want * (f < 0 ? w.skeleton.bones[b].rest : w.locals[static_cast<size_t>(f) * 4 + b]).matrix();
      const int j = bc.skeleton.find(names[b]);
      ASSERT_GE(j, 0) << names[b];
      worst = std::max(worst, (want.translation() - got[j].translation()).norm());
    }
  }
  std::printf("[export fbx scaled node] joints within %.5f mm\n", 1000.0 * worst);
  EXPECT_LT(worst, 1e-4);
}

TEST(ExportFormats, FbxSkinIsBoundAtTheRestPose) {
  const std::string path = std::string(POISE_SHARED_DATA) + "/CesiumMan.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << "; not present here";
  const SourceScene scene = readScene(path);
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  const std::string out = outPath("CesiumMan_bind.fbx");
  exportMotion(out, &scene, clip, r, r.reference);
  const SourceScene back = readScene(out);
  SourceClip back_clip = sampleClip(back);
  back_clip.to_rig_space = Eigen::Affine3d::Identity();
  const auto rest = back_clip.restWorld();
  ASSERT_EQ(back.meshes.size(), 1u);
  const SourceMesh& m = back.meshes[0];
  ASSERT_FALSE(m.joints.empty());
  // The source's inverse bind matrices as the file should hold them: its up rotation is baked
  // into the roots, so they take its inverse on the right.
  Eigen::Matrix4d unturn = Eigen::Matrix4d::Identity();
  unturn.topLeftCorner<3, 3>() = clip.to_rig_space.rotation().transpose();
  double from_rest = 0.0, from_source = 0.0;
  for (size_t j = 0; j < m.joints.size(); ++j) {
    from_rest = std::max(from_rest, (m.inverse_bind[j] - rest[m.joints[j]].matrix().inverse()).cwiseAbs().maxCoeff());
    const int s = scene.skeleton.find(back.skeleton.bones[m.joints[j]].name);
    for (size_t k = 0; k < scene.meshes[0].joints.size(); ++k)
      if (scene.meshes[0].joints[k] == s)
        from_source = std::max(from_source, (m.inverse_bind[j] - scene.meshes[0].inverse_bind[k] * unturn).cwiseAbs().maxCoeff());
  }
  std::printf("[export fbx skin] inverse bind matrices: %.2e from the rest pose's, %.3f from the source's\n", from_rest,
              from_source);
  EXPECT_LT(from_rest, 1e-4);
  EXPECT_GT(from_source, 0.1) << "the source's bind pose came through: update docs/export.md";
}

// FBX and BVH get the motion glTF gets: the export stage's units and root motion and the
// export's frame rate. Every source joint read back sits where the stage put it.
TEST(ExportFormats, UnitsRootMotionAndFrameRateAreTheStagesAsForGltf) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  struct Case { const char* ext; bool keep_units; RootMotion root; double fps; };
  for (const Case c : {Case{".fbx", true, RootMotion::Hips, 0.0}, Case{".fbx", false, RootMotion::RootBone, 30.0},
                       Case{".bvh", true, RootMotion::Hips, 30.0}, Case{".bvh", false, RootMotion::RootBone, 0.0}}) {
    GltfExportOptions o;
    o.skeleton.keep_units = c.keep_units;
    o.skeleton.root_motion = c.root;
    o.frame_rate = c.fps;
    const std::string out = outPath(std::string("stage_") + (c.keep_units ? "kept" : "baked") + "_" +
                                    rootMotionName(c.root) + "_" + std::to_string(int(c.fps)) + c.ext);
    exportMotion(out, &scene, clip, r, r.reference, 0, o);
    ExportMotion m;
    m.clip = &clip;
    m.retarget = &r;
    const ExportAnimation a = exportAnimation(&scene, m, c.fps);
    const ExportSkeleton es = exportSkeleton(clip, a.locals, a.frames, a.dt, skeletonOptionsFor(clip, r, o.skeleton));
    const SourceScene back = readScene(out);
    ImportOptions io;
    io.sample_rate = 1.0 / a.dt;
    SourceClip bc = sampleClip(back, io);
    retarget(bc, detectBoneMap(back.skeleton, back.is_joint));  // reads the file's units
    EXPECT_EQ(bc.frames, a.frames) << out;
    EXPECT_EQ(a.frames, c.fps == 30.0 ? 54 : 108) << out;
    EXPECT_EQ(back.skeleton.find("root") >= 0, c.root == RootMotion::RootBone) << out;
    double worst = 0.0;
    for (int t = 0; t < std::min(bc.frames, a.frames); t += 5) {
      const auto want = es.worldAt(t);
      const auto got = bc.worldAt(t);
      for (size_t i = 0; i < clip.skeleton.bones.size(); ++i) {
        const int j = bc.skeleton.find(clip.skeleton.bones[i].name);
        ASSERT_GE(j, 0) << clip.skeleton.bones[i].name;
        worst = std::max(worst, (want[es.written_of_source[i]].translation() - got[j].translation()).norm());
      }
    }
    std::printf("[export stage %s] %d frames at %.0f Hz, joints within %.5f mm of the stage\n", out.c_str(), bc.frames,
                1.0 / a.dt, 1000.0 * worst);
    EXPECT_LT(worst, 1e-4) << out;
  }
}
