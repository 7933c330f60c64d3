// Bad input never crashes and never loses data: each case gets a specific error code and a
// message that says what is wrong.
#include <filesystem>
#include <gtest/gtest.h>

#include <random>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "error_of.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

// The default clip with its motion cut to `frames` frames and, optionally, one value replaced.
std::string bvhWith(int frames, const std::string& first_value = "") {
  const std::string text = readFile(defaultClip());
  const size_t header_end = text.find("Frames:");
  std::string out = text.substr(0, header_end) + "Frames: " + std::to_string(frames) + "\nFrame Time: .0083333\n";
  size_t at = text.find('\n', text.find("Frame Time:")) + 1;
  for (int f = 0; f < frames; ++f) {
    const size_t end = text.find('\n', at);
    std::string line = text.substr(at, end - at);
    if (f == 0 && !first_value.empty()) line = first_value + line.substr(line.find(' '));
    out += line + "\n";
    at = end + 1;
  }
  return out;
}

std::string out(const std::string& name) {
  const std::string d = std::string(POISE_TEST_OUT) + "/bad_input";
  std::filesystem::create_directories(d);
  return d + "/" + name;
}

}  // namespace

TEST(BadInput, TruncatedFilesOfEveryFormatFailCleanly) {
  std::vector<std::string> files = {defaultClip()};
  for (const char* f : {"CesiumMan.glb", "RobotExpressive.glb", "cmu_07_01_walk_isaacgym.fbx"}) {
    const std::string p = std::string(POISE_SHARED_DATA) + "/" + f;
    if (std::filesystem::exists(p)) files.push_back(p);
  }
  for (const std::string& f : files) {
    const std::string bytes = readFile(f);
    const std::string ext = std::filesystem::path(f).extension().string().substr(1);
    for (double cut : {0.02, 0.5, 0.97}) {
      const std::string part = bytes.substr(0, static_cast<size_t>(bytes.size() * cut));
      try {
        const SourceScene s = readSceneFromMemory(part.data(), part.size(), ext);
        // assimp sometimes reads a prefix; what it gives must still be handled without a crash.
        try {
          SourceClip c = sampleClip(s);
          retarget(c, detectBoneMap(s.skeleton, s.is_joint));
        } catch (const Error& e) {
          EXPECT_NE(e.code(), ErrorCode::Internal) << f << ": " << e.what();
        }
      } catch (const Error& e) {
        EXPECT_TRUE(e.code() == ErrorCode::ImportFailed || e.code() == ErrorCode::InvalidArgument) << f << ": " << e.what();
      }
    }
  }
}

TEST(BadInput, RandomBytesAreAnImportFailure) {
  std::mt19937 rng(7);
  for (const char* hint : {"bvh", "fbx", "glb", "gltf", "dae"}) {
    std::string bytes(4096, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
    const auto [code, message] = errorOf([&] { readSceneFromMemory(bytes.data(), bytes.size(), hint); });
    EXPECT_EQ(code, ErrorCode::ImportFailed) << hint << ": " << message;
    EXPECT_NE(message.find("cannot read"), std::string::npos) << message;
  }
}

TEST(BadInput, NaNAndHugeKeysAreRefusedWithTheBoneNamed) {
  for (const char* value : {"nan", "1e30", "-1e12"}) {
    const std::string text = bvhWith(10, value);
    const auto [code, message] = errorOf([&] { importClipFromMemory(text.data(), text.size(), "bvh"); });
    EXPECT_EQ(code, ErrorCode::ImportFailed) << value << ": " << message;
    EXPECT_NE(message.find("Hips"), std::string::npos) << message;
  }
}

TEST(BadInput, OneFrameClipRetargetsExportsAndRoundTrips) {
  const std::string text = bvhWith(1);
  const SourceScene scene = readSceneFromMemory(text.data(), text.size(), "bvh");
  SourceClip clip = sampleClip(scene);
  ASSERT_EQ(clip.frames, 1);
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  EXPECT_EQ(r.reference.frames(), 1);
  const std::string path = out("one_frame.glb");
  exportGltf(path, &scene, clip, r, r.reference);
  SourceClip back = importClip(path);
  EXPECT_EQ(back.frames, 1);
  const RetargetResult rb = retarget(back, detectBoneMap(back.skeleton));
  EXPECT_LT((rb.reference.pose(0, kHandL).p - r.reference.pose(0, kHandL).p).norm(), 1e-4);
}

TEST(BadInput, AFileWithoutAnimationSaysSo) {
  // The default skeleton written standing still: no channel moves, so no animation is written.
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  std::vector<BoneTransform> rest;
  for (const SourceBone& b : clip.skeleton.bones) rest.push_back(b.rest);
  clip.unit_scale = 0.05;
  const std::string glb = gltfBinary(nullptr, clip, rest, 1, 1.0 / 60.0);
  const SourceScene still = readSceneFromMemory(glb.data(), glb.size(), "glb");
  EXPECT_EQ(still.animations.size(), 0u);
  EXPECT_EQ(detectBoneMap(still.skeleton, still.is_joint).name, "cmu_motionbuilder") << "the skeleton is still there";
  const auto [code, message] = errorOf([&] { sampleClip(still); });
  EXPECT_EQ(code, ErrorCode::NoAnimation);
  EXPECT_NE(message.find("no animation"), std::string::npos) << message;
}

TEST(BadInput, AFileWithoutSkeletonIsNotAHumanoid) {
  const std::string box = std::string(POISE_TESTMODELS) + "/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";
  if (!std::filesystem::exists(box)) GTEST_SKIP() << "needs " << box << " (Debian package assimp-testmodels)";
  const SourceScene scene = readScene(box);
  const auto [code, message] = errorOf([&] { detectBoneMap(scene.skeleton, scene.is_joint); });
  EXPECT_EQ(code, ErrorCode::NotHumanoid);
  EXPECT_NE(message.find("not a humanoid"), std::string::npos) << message;
}

TEST(BadInput, ExportNeverOverwritesTheInputAndReportsBadPaths) {
  const std::string copy = out("input_copy.bvh");
  std::filesystem::copy_file(defaultClip(), copy, std::filesystem::copy_options::overwrite_existing);
  const std::string before = readFile(copy);
  const SourceScene scene = readScene(copy);
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  auto [code, message] = errorOf([&] { exportGltf(copy, &scene, clip, r, r.reference); });
  EXPECT_EQ(code, ErrorCode::IoFailed);
  EXPECT_NE(message.find("input"), std::string::npos) << message;
  EXPECT_EQ(readFile(copy), before) << "the input is untouched";
  // The same file by another name is still the input.
  const std::string alias = out("./input_copy.bvh");
  EXPECT_EQ(errorOf([&] { exportGltf(alias, &scene, clip, r, r.reference); }).first, ErrorCode::IoFailed);
  EXPECT_EQ(errorOf([&] { exportGltf("/no/such/dir/out.glb", &scene, clip, r, r.reference); }).first, ErrorCode::IoFailed);
  EXPECT_EQ(errorOf([&] { exportGltf("", &scene, clip, r, r.reference); }).first, ErrorCode::InvalidArgument);
  // A folder, and a path below a regular file, cannot be written either (root ignores
  // permission bits, so these stand for an unwritable place).
  std::filesystem::create_directories(out("folder.glb"));
  EXPECT_EQ(errorOf([&] { exportGltf(out("folder.glb"), &scene, clip, r, r.reference); }).first, ErrorCode::IoFailed);
  // glTF binary under another format's name is refused and nothing is written.
  for (const char* name : {"x.fbx", "x.bvh", "x.gltf", "x"}) {
    std::filesystem::remove(out(name));
    EXPECT_EQ(errorOf([&] { exportGltf(out(name), &scene, clip, r, r.reference); }).first, ErrorCode::InvalidArgument)
        << name;
    EXPECT_FALSE(std::filesystem::exists(out(name))) << name;
  }
  EXPECT_EQ(errorOf([&] { exportGltf(copy + "/x.glb", &scene, clip, r, r.reference); }).first, ErrorCode::IoFailed);
}

TEST(BadInput, BrokenBoneMapsNameTheProblem) {
  EXPECT_EQ(errorOf([] { boneMapFromJson("{\"links\": {\"pelvis\": 3}}"); }).first, ErrorCode::InvalidArgument);
  EXPECT_NE(errorOf([] { boneMapFromJson("{\"links\": {\"tail\": \"T\"}}"); }).second.find("tail"), std::string::npos);
  EXPECT_NE(errorOf([] { boneMapFromJson("{\"links\": {\"pelvis\": \"Hips\"}}"); }).second.find("spine_lower"),
            std::string::npos) << "lists the links missing";
  EXPECT_NE(errorOf([] { boneMapFromJson("[1, 2"); }).second.find("malformed JSON"), std::string::npos);
  EXPECT_NE(errorOf([] { boneMapFromJson("{\"preset\": \"nope\"}"); }).second.find("mixamo"), std::string::npos);
  EXPECT_EQ(errorOf([] { boneMapFromJson(std::string(100000, '[')); }).first, ErrorCode::InvalidArgument)
      << "deep nesting is refused, not a stack overflow";
  EXPECT_EQ(errorOf([] { loadBoneMapFile("/no/such/map.json"); }).first, ErrorCode::FileNotFound);
  // A map from a file round-trips through its own JSON.
  const BoneMap& preset = boneMapPresets().front();
  const BoneMap back = boneMapFromJson(boneMapToJson(preset));
  for (int l = 0; l < kLinkCount; ++l) EXPECT_EQ(back.links[l].joint, preset.links[l].joint);
  EXPECT_EQ(back.name, preset.name);
}

// assimp's own broken test files: every one refused with a status, none taking the process
// down (OutOfMemory.off aborted it inside assimp before its reader was switched off).
TEST(BadInput, AssimpsInvalidTestModelsAreRefused) {
  const std::vector<std::string> files = {
      "invalid/OutOfMemory.off", "invalid/empty.obj", "invalid/malformed.obj", "invalid/readme.txt",
      "glTF2/RecursiveNodes/RecursiveNodes.gltf", "glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
      "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", "glTF2/MissingBin/BoxTextured.gltf",
      "glTF2/SchemaFailures/sceneWrongType.gltf", "glTF2/wrongTypes/badArray.gltf", "glTF2/wrongTypes/badUint.gltf",
      "glTF2/IncorrectVertexArrays/Cube.gltf", "glTF2/TestNoRootNode/NoScene.gltf",
      "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"};
  int seen = 0;
  for (const std::string& f : files) {
    const std::string path = std::string(POISE_TESTMODELS) + "/" + f;
    if (!std::filesystem::exists(path)) continue;
    ++seen;
    const auto [code, message] = errorOf([&] {
      const SourceScene s = readScene(path);
      SourceClip c = sampleClip(s);
      retarget(c, detectBoneMap(s.skeleton, s.is_joint));
    });
    EXPECT_TRUE(code == ErrorCode::ImportFailed || code == ErrorCode::NotHumanoid || code == ErrorCode::NoAnimation)
        << f << ": " << message;
    EXPECT_FALSE(message.empty()) << f;
  }
  if (seen == 0) GTEST_SKIP() << "needs " << POISE_TESTMODELS << " (Debian package assimp-testmodels)";
}
