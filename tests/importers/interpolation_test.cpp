// glTF sampler interpolation, which assimp 5.2 drops: STEP holds each key, CUBICSPLINE
// follows the Hermite spline through the file's tangents (glTF 2.0 Appendix C).
#include <gtest/gtest.h>

#include <cstring>

#include "poise/importers/import.hpp"

using namespace poise;

namespace {

// A one-node .glb whose translation has two keys (t = 0 and 1 s) with `interpolation`.
// For CUBICSPLINE the output holds in-tangent, value, out-tangent per key.
std::string toBase64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t v = static_cast<uint8_t>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<uint8_t>(in[i + 1]) << 8;
    if (i + 2 < in.size()) v |= static_cast<uint8_t>(in[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? t[v & 63] : '=';
  }
  return out;
}

// As a .gltf (text) with its buffer in a base64 data URI when `text`, else as a .glb.
std::string oneNodeGltf(const std::string& interpolation, bool text) {
  const bool cubic = interpolation == "CUBICSPLINE";
  std::vector<float> times = {0.0f, 1.0f};
  std::vector<float> values = cubic ? std::vector<float>{0, 0, 0, 0, 0, 0, 2, 0, 0,    // key 0: in, value, out
                                                         0, 0, 0, 1, 0, 0, 0, 0, 0}   // key 1: in, value, out
                                    : std::vector<float>{0, 0, 0, 1, 0, 0};
  std::string bin(reinterpret_cast<const char*>(times.data()), times.size() * 4);
  const size_t values_at = bin.size();
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * 4);
  const std::string json =
      "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"name\":\"N\"}],"
      "\"buffers\":[{\"byteLength\":" + std::to_string(bin.size()) +
      (text ? ",\"uri\":\"data:application/octet-stream;base64," + toBase64(bin) + "\"" : std::string()) + "}],"
      "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":8},{\"buffer\":0,\"byteOffset\":" +
      std::to_string(values_at) + ",\"byteLength\":" + std::to_string(values.size() * 4) + "}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":2,\"type\":\"SCALAR\",\"min\":[0],\"max\":[1]},"
      "{\"bufferView\":1,\"componentType\":5126,\"count\":" + std::to_string(values.size() / 3) + ",\"type\":\"VEC3\"}],"
      "\"animations\":[{\"name\":\"A\",\"samplers\":[{\"input\":0,\"output\":1,\"interpolation\":\"" + interpolation +
      "\"}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"translation\"}}]}]}";
  if (text) return json;
  std::string j = json;
  while (j.size() % 4) j += ' ';
  std::string out = "glTF";
  auto u32 = [&out](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<uint32_t>(12 + 8 + j.size() + 8 + bin.size()));
  u32(static_cast<uint32_t>(j.size()));
  u32(0x4E4F534Au);
  out += j;
  u32(static_cast<uint32_t>(bin.size()));
  u32(0x004E4942u);
  out += bin;
  return out;
}

double xAt(const SourceClip& clip, double t) {
  const int node = clip.skeleton.find("N");
  return clip.at(static_cast<int>(std::lround(t * clip.rate)), node).translation.x();
}

SourceClip sampled(const std::string& interpolation, bool text = false) {
  const std::string file = oneNodeGltf(interpolation, text);
  ImportOptions o;
  o.sample_rate = 4.0;  // frames at 0, 0.25, 0.5, 0.75, 1
  return importClipFromMemory(file.data(), file.size(), text ? "gltf" : "glb", o);
}

}  // namespace

TEST(Interpolation, LinearStepAndCubicSplineAsTheFileSays) {
  const SourceClip linear = sampled("LINEAR");
  ASSERT_EQ(linear.frames, 5);
  EXPECT_NEAR(xAt(linear, 0.5), 0.5, 1e-6);
  const SourceClip step = sampled("STEP");
  EXPECT_NEAR(xAt(step, 0.25), 0.0, 1e-9);
  EXPECT_NEAR(xAt(step, 0.75), 0.0, 1e-9) << "STEP holds the key until the next one";
  EXPECT_NEAR(xAt(step, 1.0), 1.0, 1e-9);
  for (bool text : {false, true}) {
  const SourceClip cubic = sampled("CUBICSPLINE", text);
  // p(s) = (2s^3-3s^2+1) p0 + (s^3-2s^2+s) dt m0 + (-2s^3+3s^2) p1 + (s^3-s^2) dt m1,
  // with p0 = 0, out-tangent m0 = 2, p1 = 1, in-tangent m1 = 0, dt = 1.
  for (double s : {0.25, 0.5, 0.75}) {
    const double expected = (s * s * s - 2 * s * s + s) * 2.0 + (-2 * s * s * s + 3 * s * s);
    EXPECT_NEAR(xAt(cubic, s), expected, 1e-6) << "s = " << s;
  }
  EXPECT_NEAR(xAt(cubic, 1.0), 1.0, 1e-6);
  }
  const SourceClip step_text = sampled("STEP", true);
  EXPECT_NEAR(xAt(step_text, 0.75), 0.0, 1e-9) << ".gltf with a data URI";
}

// assimp's FBX pivot helpers ("<bone>_$AssimpFbx$_<kind>") are folded into the bone below
// them: the skeleton loses the helper, the bone's transform gains it. Made here by writing
// the default clip with a helper above LeftLeg (assimp leaves these in some FBX files; the
// folding does not depend on the format).
#include "poise/importers/gltf_export.hpp"
#include "test_paths.hpp"

TEST(PivotHelpers, AreFoldedIntoTheirBone) {
  const SourceClip clip = importClip(defaultClip());
  SourceClip with;
  with.rate = clip.rate;
  with.frames = clip.frames;
  with.unit_scale = 1.0;
  std::vector<int> new_index(clip.skeleton.bones.size());
  const int leg = clip.skeleton.find("LeftLeg");
  for (size_t b = 0; b < clip.skeleton.bones.size(); ++b) {
    SourceBone bone = clip.skeleton.bones[b];
    if (bone.parent >= 0) bone.parent = new_index[bone.parent];
    if (static_cast<int>(b) == leg) {
      SourceBone helper;
      helper.name = "LeftLeg_$AssimpFbx$_Translation";
      helper.parent = bone.parent;
      helper.rest.translation = bone.rest.translation;
      with.skeleton.bones.push_back(helper);
      bone.parent = static_cast<int>(with.skeleton.bones.size()) - 1;
      bone.rest.translation.setZero();
    }
    with.skeleton.bones.push_back(bone);
    new_index[b] = static_cast<int>(with.skeleton.bones.size()) - 1;
  }
  const size_t nb = with.skeleton.bones.size();
  std::vector<BoneTransform> locals(static_cast<size_t>(clip.frames) * nb);
  for (int f = 0; f < clip.frames; ++f)
    for (size_t b = 0; b < clip.skeleton.bones.size(); ++b) {
      BoneTransform l = clip.at(f, static_cast<int>(b));
      if (static_cast<int>(b) == leg) {
        locals[f * nb + new_index[b] - 1] = with.skeleton.bones[new_index[b] - 1].rest;
        l.translation.setZero();
      }
      locals[f * nb + new_index[b]] = l;
    }
  const std::string glb = gltfBinary(nullptr, with, locals, clip.frames, 1.0 / clip.rate);
  const SourceScene scene = readSceneFromMemory(glb.data(), glb.size(), "glb");
  bool helper_in_raw = false;
  for (const SourceBone& b : scene.raw_nodes) helper_in_raw = helper_in_raw || b.name.find("$AssimpFbx$") != std::string::npos;
  EXPECT_TRUE(helper_in_raw);
  for (const SourceBone& b : scene.skeleton.bones) EXPECT_EQ(b.name.find("$AssimpFbx$"), std::string::npos) << b.name;
  SourceClip back = sampleClip(scene);
  const int back_leg = back.skeleton.find("LeftLeg");
  ASSERT_GE(back_leg, 0);
  EXPECT_EQ(back.skeleton.bones[back_leg].parent, back.skeleton.find("LeftUpLeg"));
  for (int f : {0, 50, 107}) {
    const Eigen::Vector3d a = back.worldAt(f)[back_leg].translation();
    const Eigen::Vector3d b = clip.worldAt(f)[leg].translation();
    EXPECT_LT((a - b).norm(), 1e-4) << "frame " << f;
  }
}
