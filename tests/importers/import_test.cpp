#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "poise/error.hpp"
#include "poise/importers/import.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {
ErrorCode codeOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no poise::Error thrown";
  return ErrorCode::Internal;
}
}  // namespace

TEST(Import, BvhSampledAt60Hz) {
  const SourceClip clip = importClip(defaultClip());
  // 216 frames at 120 Hz span 215/120 s; sampled at 60 Hz that is 108 frames.
  EXPECT_EQ(clip.frames, 108);
  EXPECT_DOUBLE_EQ(clip.rate, 60.0);
  EXPECT_GE(clip.skeleton.find("Hips"), 0);
  EXPECT_GE(clip.skeleton.find("LeftToeBase"), 0);
  EXPECT_GE(clip.skeleton.find("EndSite_Head"), 0) << "assimp names BVH end sites EndSite_<parent>";
  EXPECT_EQ(clip.local.size(), clip.skeleton.bones.size() * 108);
  for (size_t b = 0; b < clip.skeleton.bones.size(); ++b) {
    const int p = clip.skeleton.bones[b].parent;
    EXPECT_LT(p, static_cast<int>(b)) << "parents precede children";
  }
}

TEST(Import, SamplingAt60TakesEveryOther120HzFrame) {
  ImportOptions fine_opts;
  fine_opts.sample_rate = 120.0;
  const SourceClip fine = importClip(defaultClip(), fine_opts);
  const SourceClip coarse = importClip(defaultClip());
  ASSERT_EQ(fine.frames, 216);
  const int hips = coarse.skeleton.find("Hips"), knee = coarse.skeleton.find("LeftLeg");
  for (int k = 0; k < coarse.frames; ++k) {
    EXPECT_LT((coarse.at(k, hips).translation - fine.at(2 * k, hips).translation).norm(), 1e-9);
    EXPECT_LT(coarse.at(k, knee).rotation.angularDistance(fine.at(2 * k, knee).rotation), 1e-6);
  }
  // The first frame's root position is the file's own: 9.3722-ish -> cut starts at frame 120.
  const std::string text = readFile(defaultClip());
  const size_t motion = text.find("Frame Time:");
  std::istringstream first(text.substr(text.find('\n', motion) + 1));
  double x, y, z;
  first >> x >> y >> z;
  EXPECT_NEAR(fine.at(0, hips).translation.x(), x, 1e-4);
  EXPECT_NEAR(fine.at(0, hips).translation.y(), y, 1e-4);
  EXPECT_NEAR(fine.at(0, hips).translation.z(), z, 1e-4);
}

TEST(Import, FromMemoryMatchesFromFile) {
  const std::string bytes = readFile(defaultClip());
  const SourceClip a = importClipFromMemory(bytes.data(), bytes.size(), "bvh");
  const SourceClip b = importClip(defaultClip());
  ASSERT_EQ(a.frames, b.frames);
  ASSERT_EQ(a.skeleton.bones.size(), b.skeleton.bones.size());
  EXPECT_LT((a.at(50, 0).translation - b.at(50, 0).translation).norm(), 1e-12);
}

TEST(Import, ErrorsAreSpecific) {
  EXPECT_EQ(codeOf([] { importClip(testData("no-such-file.bvh")); }), ErrorCode::FileNotFound);
  EXPECT_EQ(codeOf([] { importClip(""); }), ErrorCode::FileNotFound);
  EXPECT_EQ(codeOf([] { importClip(POISE_TEST_DATA); }), ErrorCode::FileNotFound) << "a folder";
  const std::string garbage = "HIERARCHY\nROOT Hips\n{\n OFFSET 1 2\n";
  EXPECT_EQ(codeOf([&] { importClipFromMemory(garbage.data(), garbage.size(), "bvh"); }), ErrorCode::ImportFailed);
  const std::string bytes = readFile(defaultClip());
  const std::string truncated = bytes.substr(0, bytes.size() / 2);
  EXPECT_EQ(codeOf([&] { importClipFromMemory(truncated.data(), truncated.size(), "bvh"); }), ErrorCode::ImportFailed);
  ImportOptions by_name;
  by_name.animation_name = "NoSuchTake";
  EXPECT_EQ(codeOf([&] { importClip(defaultClip(), by_name); }), ErrorCode::NoAnimation);
  ImportOptions by_index;
  by_index.animation_index = 3;
  EXPECT_EQ(codeOf([&] { importClip(defaultClip(), by_index); }), ErrorCode::NoAnimation);
  ImportOptions bad_rate;
  bad_rate.sample_rate = std::nan("");
  EXPECT_EQ(codeOf([&] { importClip(defaultClip(), bad_rate); }), ErrorCode::InvalidArgument);
  EXPECT_EQ(codeOf([] { importClipFromMemory(nullptr, 0, "bvh"); }), ErrorCode::InvalidArgument);
}

TEST(Import, RealCmuWalkFromSharedData) {
  POISE_REQUIRE_SHARED("cmu_02_01_walk_mb.bvh", path);
  const SourceClip clip = importClip(path);
  // 344 frames at 120 Hz -> 172 at 60 Hz.
  EXPECT_EQ(clip.frames, 172);
  EXPECT_GE(clip.skeleton.find("LeftUpLeg"), 0);
}
