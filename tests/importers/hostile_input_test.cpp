// Hostile BVH and FBX input is refused before assimp reads it (bvh_guard.cpp, fbx_guard.cpp):
// each case gets ImportFailed and a message saying what is wrong and where, never a crash, a
// std::bad_alloc or a silent import. The corpus in tests/data/hostile is replayed file by file
// against its manifest; the tests below build their cases from the default clip.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <map>
#include <set>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "error_of.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {


// What importing `text` as `hint` from memory says; "" when it imports.
std::string refusal(const std::string& text, const std::string& hint = "bvh") {
  const auto [code, message] = errorOf([&] { readSceneFromMemory(text.data(), text.size(), hint); });
  if (message == "no poise::Error thrown") return "";
  EXPECT_EQ(code, ErrorCode::ImportFailed) << message;
  return message;
}

#define EXPECT_REFUSED(text, fragment)                                                       \
  do {                                                                                       \
    const std::string m_ = refusal(text);                                                    \
    EXPECT_NE(m_.find(fragment), std::string::npos) << "expected \"" << (fragment) << "\" in: " << m_; \
  } while (0)

const std::string& clip() {
  static const std::string text = readFile(defaultClip());
  return text;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The default clip's motion lines.
std::vector<std::string> motionLines() {
  std::vector<std::string> lines;
  size_t at = clip().find('\n', clip().find("Frame Time:")) + 1;
  while (at < clip().size()) {
    const size_t end = clip().find('\n', at);
    lines.push_back(clip().substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

// The default clip's hierarchy with `frames` declared and `lines` of motion data.
std::string withMotion(const std::string& frames, const std::vector<std::string>& lines,
                       const std::string& frame_time = ".0083333") {
  std::string out = clip().substr(0, clip().find("Frames:")) + "Frames: " + frames + "\nFrame Time: " + frame_time + "\n";
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

std::vector<std::string> firstLines(size_t n) {
  std::vector<std::string> all = motionLines();
  all.resize(n);
  return all;
}

// tests/data/hostile/expected.txt: name, hint, ErrorCode name ("OK": imports), fragment.
struct Expected {
  std::string hint, code, fragment;
};

std::map<std::string, Expected> manifest() {
  std::map<std::string, Expected> out;
  std::istringstream in(readFile(testData("hostile/expected.txt")));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    Expected e;
    fields >> name >> e.hint >> e.code;
    std::getline(fields >> std::ws, e.fragment);
    out[name] = e;
  }
  return out;
}

const char* codeName(ErrorCode c) {
  switch (c) {
    case ErrorCode::InvalidArgument: return "InvalidArgument";
    case ErrorCode::FileNotFound: return "FileNotFound";
    case ErrorCode::ImportFailed: return "ImportFailed";
    case ErrorCode::NotHumanoid: return "NotHumanoid";
    case ErrorCode::NoAnimation: return "NoAnimation";
    case ErrorCode::IoFailed: return "IoFailed";
    case ErrorCode::SolverFailed: return "SolverFailed";
    case ErrorCode::Cancelled: return "Cancelled";
    case ErrorCode::Unavailable: return "Unavailable";
    case ErrorCode::Internal: return "Internal";
  }
  return "?";
}

// A binary FBX 7400 of top-level records, each `name` holding `props` (already encoded).
std::string fbxWith(const std::vector<std::pair<std::string, std::string>>& records) {
  std::string out("Kaydara FBX Binary  \0\x1a\0", 23);
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  out += u32(7400);
  for (const auto& [name, props] : records) {
    const uint32_t end = static_cast<uint32_t>(out.size() + 13 + name.size() + props.size());
    out += u32(end) + u32(props.empty() ? 0 : 1) + u32(static_cast<uint32_t>(props.size())) +
           static_cast<char>(name.size()) + name + props;
  }
  return out + std::string(13 + 16, '\0');
}

std::string zlibArray(char type, uint32_t count, uint32_t stored) {
  std::string p(1, type);
  for (uint32_t v : {count, 1u, stored}) p.append(reinterpret_cast<const char*>(&v), 4);
  return p + std::string(stored, '\0');
}

}  // namespace

// Every file in tests/data/hostile, from memory and from its path, gets the code and message
// its manifest line says; a file without a line, or a line without a file, fails the test.
TEST(HostileCorpus, EveryFileGetsItsError) {
  const std::string dir = testData("hostile");
  const std::map<std::string, Expected> expected = manifest();
  ASSERT_GT(expected.size(), 50u);
  std::set<std::string> seen;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == "expected.txt" || name == "README.md" || name == ".gitattributes") continue;
    seen.insert(name);
    EXPECT_TRUE(expected.count(name)) << name << " is in tests/data/hostile but not in its expected.txt";
  }
  for (const auto& [name, e] : expected) {
    SCOPED_TRACE(name);
    if (!seen.count(name)) {
      ADD_FAILURE() << name << " is in expected.txt but not in the folder";
      continue;
    }
    const std::string path = dir + "/" + name;
    const std::string bytes = readFile(path);
    for (bool from_memory : {true, false}) {
      const auto [code, message] = errorOf([&] {
        if (from_memory)
          readSceneFromMemory(bytes.data(), bytes.size(), e.hint);
        else
          readScene(path);
      });
      const char* how = from_memory ? "from memory" : "from its path";
      // A buffer's hint must name a format Poise reads; a file is guarded by its signature.
      static const std::set<std::string> kHints = {"bvh", "fbx", "glb", "gltf", "dae", "zae"};
      if (from_memory && !kHints.count(e.hint)) {
        EXPECT_EQ(codeName(code), "InvalidArgument") << how << ": " << message;
        EXPECT_NE(message.find("not one Poise reads"), std::string::npos) << message;
        continue;
      }
      if (e.code == "OK") {
        EXPECT_EQ(message, "no poise::Error thrown") << how;
        continue;
      }
      EXPECT_EQ(codeName(code), e.code) << how << ": " << message;
      EXPECT_NE(message.find(e.fragment), std::string::npos) << how << ": expected \"" << e.fragment << "\" in: " << message;
      EXPECT_NE(message.find(from_memory ? "cannot read the buffer: " : "cannot read '" + path + "': "), std::string::npos)
          << message;
    }
  }
}

TEST(HostileInput, TheCrasherIsRefusedUnderAnyName) {
  const std::string crasher = readFile(testData("hostile/bvh_crash_172_bytes.bvh"));
  ASSERT_EQ(crasher.size(), 172u);
  for (const char* hint : {"bvh", "BVH"}) {
    const auto [code, message] = errorOf([&] { readSceneFromMemory(crasher.data(), crasher.size(), hint); });
    EXPECT_EQ(code, ErrorCode::ImportFailed) << hint;
    EXPECT_NE(message.find("line 4: joint 'Hips0' has no OFFSET"), std::string::npos) << hint << ": " << message;
  }
  // A buffer's hint must be a format Poise reads: the crasher under another hint is refused
  // before any reader sees it.
  for (const char* hint : {"txt", "", "mocap"})
    EXPECT_EQ(errorOf([&] { readSceneFromMemory(crasher.data(), crasher.size(), hint); }).first,
              ErrorCode::InvalidArgument) << hint;
  // A file that no reader claims by its name: assimp takes the BVH reader by signature, and
  // so does the guard.
  const std::string dir = std::string(POISE_TEST_OUT) + "/hostile_names";
  std::filesystem::create_directories(dir);
  for (const char* name : {"crash.txt", "crash", "crash.mocap"}) {
    const std::string path = dir + "/" + name;
    { std::ofstream(path, std::ios::binary) << crasher; }
    const auto [code, message] = errorOf([&] { readScene(path); });
    EXPECT_EQ(code, ErrorCode::ImportFailed) << name;
    EXPECT_NE(message.find("line 4: joint 'Hips0' has no OFFSET"), std::string::npos) << name << ": " << message;
  }
}

TEST(HostileInput, FrameTimeOutsideTheAcceptedRangeIsRefused) {
  for (const char* t : {"0", "-0.0083", "inf", "-inf", "nan", "1e300", "0.00009", "1.001", "1e39"}) {
    SCOPED_TRACE(t);
    EXPECT_REFUSED(withMotion("2", firstLines(2), t), "Frame Time '" + std::string(t) + "' is outside 0.0001 .. 1 s");
  }
  EXPECT_REFUSED(withMotion("2", firstLines(2), "0x10"), "Frame Time '0x10' is not a number");
  EXPECT_REFUSED(withMotion("2", firstLines(2), ""), "Frame Time '9.4790' is outside");  // the first value takes its place
  for (const char* t : {"0.0001", "1", "1.0", ".0083333", "0.033333", "8.3333e-3", "+0.01"}) {
    SCOPED_TRACE(t);
    EXPECT_EQ(refusal(withMotion("2", firstLines(2), t)), "");
  }
}

TEST(HostileInput, FrameCountsThatAreNotWholeOrAbsurdAreRefused) {
  EXPECT_REFUSED(withMotion("-1", firstLines(2)), "Frames: '-1' is not a whole number of frames");
  EXPECT_REFUSED(withMotion("2.0", firstLines(2)), "Frames: '2.0' is not a whole number");
  EXPECT_REFUSED(withMotion("two", firstLines(2)), "Frames: 'two' is not a whole number");
  EXPECT_REFUSED(withMotion("0", {}), "Frames: 0 (a clip needs at least one frame)");
  EXPECT_REFUSED(withMotion("100000000", firstLines(2)), "Frames: '100000000' is more than the 1000000 frames");
  EXPECT_REFUSED(withMotion("99999999999999999999999", firstLines(2)), "is more than the 1000000 frames");
  // Under the cap, the count is checked against the lines there are.
  EXPECT_REFUSED(withMotion("1000000", firstLines(2)), "the motion data ends after 2 of the 1000000 frames");
  EXPECT_EQ(refusal(withMotion("002", firstLines(2))), "");
}

TEST(HostileInput, AFrameCountThatDisagreesWithTheDataIsRefused) {
  const std::vector<std::string> lines = motionLines();
  ASSERT_EQ(lines.size(), 216u);
  EXPECT_REFUSED(withMotion("217", lines), "the motion data ends after 216 of the 217 frames");
  EXPECT_REFUSED(withMotion("215", lines), "line 403: more motion data than the 215 frames of Frames: (line 186)");
  // One value short, one too many, and the right total spread over the wrong lines.
  std::vector<std::string> short_line = firstLines(3);
  short_line[1] = short_line[1].substr(0, short_line[1].rfind(' '));
  EXPECT_REFUSED(withMotion("3", short_line), "line 189: frame 2 has 95 values, the hierarchy 96 channels");
  std::vector<std::string> long_line = firstLines(3);
  long_line[2] += " 1.5";
  EXPECT_REFUSED(withMotion("3", long_line), "frame 3 has more values than the 96 channels");
  std::vector<std::string> shifted = firstLines(2);
  const size_t cut = shifted[1].find(' ');
  shifted[0] += " " + shifted[1].substr(0, cut);
  shifted[1] = shifted[1].substr(cut + 1);
  EXPECT_REFUSED(withMotion("2", shifted), "frame 1 has more values than the 96 channels");
}

TEST(HostileInput, TheHierarchyMustBeComplete) {
  EXPECT_REFUSED(replaced(clip(), "OFFSET 1.36306 -1.79463 0.83929", ""), "line 13: joint 'LeftUpLeg' has no OFFSET");
  EXPECT_REFUSED(replaced(clip(), "CHANNELS 3 Zrotation Yrotation Xrotation\n", ""), "joint 'LHipJoint' has no CHANNELS");
  for (const char* bad : {"CHANNELS 2 Zrotation Yrotation", "CHANNELS 0", "CHANNELS 9 Zrotation Yrotation Xrotation"})
    EXPECT_REFUSED(replaced(clip(), "CHANNELS 3 Zrotation Yrotation Xrotation", bad), "a joint has 3 channels (rotations) or 6");
  EXPECT_REFUSED(replaced(clip(), "CHANNELS 3 Zrotation Yrotation Xrotation", "CHANNELS 3 Zrotation Yrotation Wrotation"),
                 "unknown channel 'Wrotation' in joint 'LHipJoint'");
  EXPECT_REFUSED(replaced(clip(), "Xposition Yposition Zposition Zrotation", "Xposition Yposition Yposition Zrotation"),
                 "channel 'Yposition' twice in joint 'Hips'");
  // The file cut inside the hierarchy, at every token boundary of its first lines.
  const std::string head = clip().substr(0, clip().find("MOTION"));
  for (size_t cut = 1; cut < 400; ++cut)
    if (std::isspace(static_cast<unsigned char>(head[cut]))) {
      const std::string m = refusal(head.substr(0, cut));
      EXPECT_NE(m.find("malformed BVH: line "), std::string::npos) << cut << ": " << m;
    }
  EXPECT_REFUSED(head, "expected MOTION after the hierarchy, found the end of the file");
}

TEST(HostileInput, NestingIsCappedAt128) {
  auto nested = [](int joints) {
    std::string s = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    for (int i = 1; i < joints; ++i) s += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    for (int i = 0; i < joints; ++i) s += "}\n";
    s += "MOTION\nFrames: 1\nFrame Time: 0.01\n";
    for (int i = 0; i < 3 * joints; ++i) s += "0 ";
    return s + "\n";
  };
  EXPECT_EQ(refusal(nested(128)), "");
  EXPECT_REFUSED(nested(129), "joint 'j128' is nested 129 deep, more than 128");
  EXPECT_REFUSED(nested(100000), "is nested 129 deep");
}

TEST(HostileInput, NonNumericAndNonFiniteValuesNameTheirChannel) {
  std::vector<std::string> lines = firstLines(2);
  const std::string good = lines[1];
  for (const auto& [value, what] : std::vector<std::pair<std::string, std::string>>{
           {"nan", "non-finite"}, {"-nan", "non-finite"}, {"inf", "non-finite"}, {"-Infinity", "non-finite"},
           {"1.#QNAN", "non-finite"}, {"1e40", "out of range"}, {"x", "not a number"}, {"1,5", "not a number"},
           {"0x1p3", "not a number"}, {"1e", "not a number"}, {"--1", "not a number"}, {".", "not a number"}}) {
    lines[1] = value + good.substr(good.find(' '));
    EXPECT_REFUSED(withMotion("2", lines), "line 189: frame 2, value 1 (Hips Xposition) is " + what + ": '" + value + "'");
  }
  for (const char* ok : {"1.", ".5", "-.5", "+2", "1e5", "1E-05", "-0", "00012.5000"}) {
    lines[1] = ok + good.substr(good.find(' '));
    EXPECT_EQ(refusal(withMotion("2", lines)), "") << ok;
  }
}

TEST(HostileInput, CrlfTabsAndTrailingBlankLinesAreAccepted) {
  std::string crlf;
  for (char c : withMotion("3", firstLines(3))) crlf += c == '\n' ? std::string("\r\n") : c == ' ' ? std::string(" \t") : std::string(1, c);
  EXPECT_EQ(refusal(crlf + "\r\n \t\r\n\n"), "");
  const SourceScene scene = readSceneFromMemory(crlf.data(), crlf.size(), "bvh");
  EXPECT_EQ(scene.skeleton.bones.size(), readScene(defaultClip()).skeleton.bones.size());
  EXPECT_REFUSED(crlf + "\r\n0 0 0\r\n", "more motion data than the 3 frames");
}

// The BVH files we have, and assimp's own, still import; Boxing_Toes.bvh declares 3069 frames
// and holds 3070 lines, and is refused like any other file whose count disagrees.
TEST(HostileInput, RealBvhFilesStillImport) {
  std::vector<std::string> files = {defaultClip(), testData("cmu_01_01_one_frame.bvh")};
  for (const char* f : {"cmu_02_01_walk_mb.bvh", "cmu_02_03_runjog_daz.bvh", "cmu_131_01_start_walk_stop_max.bvh"})
    files.push_back(std::string(POISE_SHARED_DATA) + "/" + f);
  for (const char* f : {"BVH/01_01.bvh", "BVH/01_03.bvh"}) files.push_back(std::string(POISE_TESTMODELS) + "/" + f);
  for (const std::string& f : files) {
    if (!std::filesystem::exists(f)) continue;
    const SourceScene scene = readScene(f);
    EXPECT_EQ(scene.animations.size(), 1u) << f;
  }
  const auto [code, message] = errorOf([] { readScene(testData("cmu_01_01_nan_key.bvh")); });
  EXPECT_EQ(code, ErrorCode::ImportFailed);
  EXPECT_NE(message.find("line 189: frame 2, value 5 (Hips Yrotation) is non-finite: 'nan'"), std::string::npos) << message;
}

TEST(HostileInput, AssimpsBoxingToesHasOneLineMoreThanItsFrames) {
  const std::string path = std::string(POISE_TESTMODELS) + "/BVH/Boxing_Toes.bvh";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs " << path << " (Debian package assimp-testmodels)";
  const auto [code, message] = errorOf([&] { readScene(path); });
  EXPECT_EQ(code, ErrorCode::ImportFailed);
  EXPECT_NE(message.find("line 3199: more motion data than the 3069 frames of Frames: (line 128)"), std::string::npos) << message;
  // With its count mended it maps: by its names (LeftCollar, LeftHip, LeftKnee, ...) to the
  // same bones as the topology fallback, which mapped it before names were read.
  const std::string mended = replaced(readFile(path), "Frames:    3069", "Frames:    3070");
  const SourceScene scene = readSceneFromMemory(mended.data(), mended.size(), "bvh");
  const BoneMap map = detectBoneMap(scene.skeleton, scene.is_joint);
  EXPECT_EQ(map.name, "names");
  const BoneMap shape = topologyBoneMap(scene.skeleton, scene.is_joint);
  for (int l = 0; l < kLinkCount; ++l) {
    EXPECT_EQ(map.links[l].joint, shape.links[l].joint) << linkName(l);
    EXPECT_EQ(map.links[l].driver, shape.links[l].driver) << linkName(l);
    EXPECT_EQ(map.links[l].end, shape.links[l].end) << linkName(l);
    EXPECT_EQ(map.links[l].joint_toward, shape.links[l].joint_toward) << linkName(l);
  }
  SourceClip clip = sampleClip(scene);
  EXPECT_LT(retarget(clip, map).quality.rms_mm, 20.0);
}

TEST(HostileInput, RealFbxFilesStillImport) {
  std::vector<std::string> files = {std::string(POISE_SHARED_DATA) + "/cmu_07_01_walk_isaacgym.fbx"};
  for (const char* f : {"animation_with_skeleton.fbx", "box.fbx", "box_orphant_embedded_texture.fbx",
                        "close_to_identity_transforms.fbx", "cubes_nonames.fbx", "cubes_with_mirroring_and_pivot.fbx",
                        "cubes_with_names.fbx", "cubes_with_outofrange_float.fbx", "global_settings.fbx", "huesitos.fbx",
                        "maxPbrMaterial_metalRough.fbx", "maxPbrMaterial_specGloss.fbx", "phong_cube.fbx", "spider.fbx",
                        "boxWithCompressedCTypeArray.FBX", "boxWithUncompressedCTypeArray.FBX", "embedded_ascii/box.FBX",
                        "embedded_ascii/box_embedded_texture_fragmented.fbx"})
    files.push_back(std::string(POISE_TESTMODELS) + "/FBX/" + f);
  int seen = 0;
  for (const std::string& f : files) {
    if (!std::filesystem::exists(f)) continue;
    ++seen;
    EXPECT_NO_THROW(readScene(f)) << f;
  }
  if (seen == 0) GTEST_SKIP() << "no FBX file here";
  // transparentTest.fbx had its NUL bytes turned into spaces somewhere on its way: refused.
  const std::string broken = std::string(POISE_TESTMODELS) + "/FBX/transparentTest.fbx";
  if (std::filesystem::exists(broken)) {
    const auto [code, message] = errorOf([&] { readScene(broken); });
    EXPECT_EQ(code, ErrorCode::ImportFailed);
    EXPECT_NE(message.find("the header is not 'Kaydara FBX Binary  \\0\\x1a\\0'"), std::string::npos) << message;
  }
}

// The FBX: a zlib array claiming 0x7FFFFFFF elements took assimp 20 s and 4.2 GB.
TEST(HostileInput, AHugeFbxArrayIsRefusedAtOnce) {
  const std::string bytes = readFile(testData("hostile/fbx_zlib_array_0x7fffffff.fbx"));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(refusal(bytes, "fbx").find("more than deflate's 1032:1"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(HostileInput, FbxArraysArePastTheCapInAll) {
  // Two arrays of 300 MiB of doubles, each within deflate's ratio, 600 MiB together.
  const uint32_t count = (300u << 20) / 8, stored = (300u << 20) / 1000;
  const std::string two = fbxWith({{"A", zlibArray('d', count, stored)}, {"B", zlibArray('d', count, stored)}});
  EXPECT_NE(refusal(two, "fbx").find("(B): a 'd' array of 39321600 elements (314572800 bytes) takes the arrays past 512 MiB in all"),
            std::string::npos)
      << refusal(two, "fbx");
  const std::string one = fbxWith({{"A", zlibArray('d', count, stored)}});
  EXPECT_EQ(refusal(one, "fbx").find("malformed FBX"), std::string::npos) << "one is under the cap: assimp may read it";
}

TEST(HostileInput, FbxLengthFieldsAtEveryExtremeAreRefusedCleanly) {
  // Every 4 bytes of the control file, at every offset, in turn set to 0, 1, 0x7FFFFFFF,
  // 0xFFFFFFFF and off by one: the file imports, or the guard or assimp refuses it.
  const std::string control = readFile(testData("hostile/fbx_control.fbx"));
  int refused_by_guard = 0;
  for (size_t at = 23; at + 4 <= control.size(); ++at) {
    uint32_t was;
    std::memcpy(&was, control.data() + at, 4);
    for (uint32_t v : {0u, 1u, 0x7FFFFFFFu, 0xFFFFFFFFu, was + 1, was - 1}) {
      std::string b = control;
      std::memcpy(&b[at], &v, 4);
      const auto [code, message] = errorOf([&] { readSceneFromMemory(b.data(), b.size(), "fbx"); });
      if (message == "no poise::Error thrown") continue;
      EXPECT_EQ(code, ErrorCode::ImportFailed) << at << ": " << message;
      refused_by_guard += message.find("malformed FBX") != std::string::npos;
    }
  }
  EXPECT_GT(refused_by_guard, 50);
}
