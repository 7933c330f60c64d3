// The import worker's wire format: real files survive encode -> decode field by field, bit
// for bit, and bytes that are cut short, flipped or inconsistent are refused.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include "poise/error.hpp"
#include "poise/importers/source_scene.hpp"
#include "scene_wire.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

// Bitwise, so that -0.0, NaN payloads and the last float digit all count.
template <class T>
bool sameBits(const T& a, const T& b) {
  static_assert(std::is_trivially_copyable_v<T>);
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <class T>
::testing::AssertionResult sameMatrices(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << what << ": " << a.size() << " vs " << b.size() << " items";
  for (size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].data(), b[i].data(), sizeof(typename T::Scalar) * a[i].size()) != 0)
      return ::testing::AssertionFailure() << what << "[" << i << "] differs";
  return ::testing::AssertionSuccess();
}

template <class T>
::testing::AssertionResult samePlain(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << what << ": " << a.size() << " vs " << b.size() << " items";
  if (!a.empty() && std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) != 0)
    return ::testing::AssertionFailure() << what << " differs";
  return ::testing::AssertionSuccess();
}

void expectSameTransform(const BoneTransform& a, const BoneTransform& b, const std::string& what) {
  EXPECT_TRUE(sameMatrices<Eigen::Vector3d>({a.translation}, {b.translation}, what + ".translation"));
  EXPECT_TRUE(sameMatrices<Eigen::Vector4d>({a.rotation.coeffs()}, {b.rotation.coeffs()}, what + ".rotation"));
  EXPECT_TRUE(sameMatrices<Eigen::Vector3d>({a.scale}, {b.scale}, what + ".scale"));
}

void expectSameBones(const std::vector<SourceBone>& a, const std::vector<SourceBone>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string w = what + "[" + std::to_string(i) + "]";
    EXPECT_EQ(a[i].name, b[i].name) << w;
    EXPECT_EQ(a[i].parent, b[i].parent) << w;
    expectSameTransform(a[i].rest, b[i].rest, w);
  }
}

std::vector<Eigen::Vector4d> coeffsOf(const std::vector<Eigen::Quaterniond>& q) {
  std::vector<Eigen::Vector4d> out;
  for (const auto& x : q) out.push_back(x.coeffs());
  return out;
}

// Every field of SourceScene (source_scene.hpp, source_clip.hpp).
void expectSameScene(const SourceScene& a, const SourceScene& b) {
  EXPECT_EQ(a.source_path, b.source_path);
  EXPECT_EQ(a.format, b.format);
  expectSameBones(a.raw_nodes, b.raw_nodes, "raw_nodes");
  expectSameBones(a.skeleton.bones, b.skeleton.bones, "skeleton.bones");
  EXPECT_EQ(a.raw_chain, b.raw_chain);
  EXPECT_EQ(a.is_joint, b.is_joint);
  EXPECT_EQ(a.bone_meshes, b.bone_meshes);
  ASSERT_EQ(a.animations.size(), b.animations.size());
  for (size_t i = 0; i < a.animations.size(); ++i) {
    const SourceAnimation &x = a.animations[i], &y = b.animations[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_TRUE(sameBits(x.duration, y.duration));
    ASSERT_EQ(x.channels.size(), y.channels.size());
    for (size_t c = 0; c < x.channels.size(); ++c) {
      const NodeChannel &p = x.channels[c], &q = y.channels[c];
      const std::string w = "animation " + std::to_string(i) + " channel " + std::to_string(c) + " ";
      EXPECT_EQ(p.node, q.node) << w;
      EXPECT_EQ(p.position_interpolation, q.position_interpolation) << w;
      EXPECT_EQ(p.rotation_interpolation, q.rotation_interpolation) << w;
      EXPECT_EQ(p.scale_interpolation, q.scale_interpolation) << w;
      EXPECT_TRUE(samePlain(p.position_times, q.position_times, w + "position_times"));
      EXPECT_TRUE(samePlain(p.rotation_times, q.rotation_times, w + "rotation_times"));
      EXPECT_TRUE(samePlain(p.scale_times, q.scale_times, w + "scale_times"));
      EXPECT_TRUE(sameMatrices(p.positions, q.positions, w + "positions"));
      EXPECT_TRUE(sameMatrices(p.scales, q.scales, w + "scales"));
      EXPECT_TRUE(sameMatrices(coeffsOf(p.rotations), coeffsOf(q.rotations), w + "rotations"));
      EXPECT_TRUE(sameMatrices(p.position_in, q.position_in, w + "position_in"));
      EXPECT_TRUE(sameMatrices(p.position_out, q.position_out, w + "position_out"));
      EXPECT_TRUE(sameMatrices(p.scale_in, q.scale_in, w + "scale_in"));
      EXPECT_TRUE(sameMatrices(p.scale_out, q.scale_out, w + "scale_out"));
      EXPECT_TRUE(sameMatrices(p.rotation_in, q.rotation_in, w + "rotation_in"));
      EXPECT_TRUE(sameMatrices(p.rotation_out, q.rotation_out, w + "rotation_out"));
    }
    ASSERT_EQ(x.morph_channels.size(), y.morph_channels.size());
    for (size_t c = 0; c < x.morph_channels.size(); ++c) {
      const MorphChannel &p = x.morph_channels[c], &q = y.morph_channels[c];
      const std::string w = "animation " + std::to_string(i) + " morph channel " + std::to_string(c) + " ";
      EXPECT_EQ(p.meshes, q.meshes) << w;
      EXPECT_EQ(p.targets, q.targets) << w;
      EXPECT_TRUE(samePlain(p.times, q.times, w + "times"));
      EXPECT_TRUE(samePlain(p.weights, q.weights, w + "weights"));
    }
  }
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    const SourceMesh &x = a.meshes[i], &y = b.meshes[i];
    const std::string w = "mesh " + std::to_string(i) + " ";
    EXPECT_EQ(x.name, y.name);
    EXPECT_TRUE(sameMatrices(x.positions, y.positions, w + "positions"));
    EXPECT_TRUE(sameMatrices(x.normals, y.normals, w + "normals"));
    EXPECT_TRUE(sameMatrices(x.uvs, y.uvs, w + "uvs"));
    EXPECT_EQ(x.indices, y.indices) << w;
    EXPECT_EQ(x.joints, y.joints) << w;
    EXPECT_TRUE(sameMatrices(x.inverse_bind, y.inverse_bind, w + "inverse_bind"));
    EXPECT_TRUE(samePlain(x.vertex_joints, y.vertex_joints, w + "vertex_joints"));
    EXPECT_TRUE(samePlain(x.vertex_weights, y.vertex_weights, w + "vertex_weights"));
    EXPECT_EQ(x.material, y.material) << w;
    ASSERT_EQ(x.morph_targets.size(), y.morph_targets.size()) << w;
    for (size_t t = 0; t < x.morph_targets.size(); ++t) {
      EXPECT_EQ(x.morph_targets[t].name, y.morph_targets[t].name) << w;
      EXPECT_TRUE(sameMatrices(x.morph_targets[t].position_deltas, y.morph_targets[t].position_deltas, w + "morph deltas"));
      EXPECT_TRUE(sameMatrices(x.morph_targets[t].normal_deltas, y.morph_targets[t].normal_deltas, w + "morph normals"));
    }
    EXPECT_TRUE(samePlain(x.morph_weights, y.morph_weights, w + "morph_weights"));
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (size_t i = 0; i < a.materials.size(); ++i) {
    const SourceMaterial &x = a.materials[i], &y = b.materials[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_TRUE(sameMatrices<Eigen::Vector4d>({x.base_color}, {y.base_color}, "base_color"));
    EXPECT_TRUE(sameBits(x.metallic, y.metallic));
    EXPECT_TRUE(sameBits(x.roughness, y.roughness));
    EXPECT_EQ(x.texture, y.texture);
    EXPECT_EQ(x.double_sided, y.double_sided);
  }
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t i = 0; i < a.textures.size(); ++i) {
    EXPECT_EQ(a.textures[i].mime_type, b.textures[i].mime_type);
    EXPECT_EQ(a.textures[i].bytes, b.textures[i].bytes);
  }
  EXPECT_TRUE(sameBits(a.declared_unit, b.declared_unit));
  EXPECT_EQ(a.declared_unit_name, b.declared_unit_name);
}

std::string malformedWhy(const std::function<void()>& f) {
  try {
    f();
  } catch (const MalformedWire& e) {
    EXPECT_EQ(e.code(), ErrorCode::ImportFailed);
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not MalformedWire: ") + e.what();
  }
  return "accepted";
}

// decode(encode(s)) == s, and every cut of the bytes is refused as malformed.
void roundTrip(const std::string& path, bool expect_meshes) {
  const SourceScene scene = readScene(path);
  if (expect_meshes) {
    EXPECT_FALSE(scene.meshes.empty());
  }
  const std::string bytes = encodeScene(scene);
  expectSameScene(scene, decodeScene(bytes));
  // Cuts at every length up to 4 KiB, then every 997th: none decodes.
  for (size_t n = 0; n < bytes.size(); n += n < 4096 ? 1 : 997) {
    const std::string why = malformedWhy([&] { decodeScene(std::string_view(bytes).substr(0, n)); });
    ASSERT_NE(why.find("malformed"), std::string::npos) << path << " cut to " << n << " of " << bytes.size() << ": " << why;
  }
  EXPECT_NE(malformedWhy([&] { decodeScene(bytes + "x"); }).find("malformed"), std::string::npos);
}

}  // namespace

TEST(SceneWire, BvhRoundTrips) { roundTrip(defaultClip(), false); }

TEST(SceneWire, GlbSkeletonRoundTrips) { roundTrip(testData("cmu_skeleton_no_animation.glb"), false); }

TEST(SceneWire, CesiumManRoundTrips) {
  POISE_REQUIRE_SHARED("CesiumMan.glb", path);
  roundTrip(path, true);
}

TEST(SceneWire, RobotExpressiveRoundTrips) {
  POISE_REQUIRE_SHARED("RobotExpressive.glb", path);
  const SourceScene scene = readScene(path);
  EXPECT_GT(scene.animations.size(), 5u);
  EXPECT_FALSE(scene.materials.empty());
  // The face's three blend shapes (Angry, Surprised, Sad) and every clip's weight channel.
  size_t morphed = 0;
  for (const SourceMesh& m : scene.meshes) morphed += m.morph_targets.size() == 3;
  EXPECT_EQ(morphed, 3u);
  for (const SourceAnimation& a : scene.animations) EXPECT_EQ(a.morph_channels.size(), 1u) << a.name;
  roundTrip(path, true);
}

TEST(SceneWire, FbxRoundTrips) {
  POISE_REQUIRE_SHARED("cmu_07_01_walk_isaacgym.fbx", path);
  roundTrip(path, false);
}

// Channels with STEP and cubic-spline interpolation and their tangents, a texture, a material
// and a skinned mesh, none of which the files above need to have.
TEST(SceneWire, EveryFieldRoundTrips) {
  SourceScene s = readScene(defaultClip());
  ASSERT_FALSE(s.animations.empty());
  ASSERT_FALSE(s.animations[0].channels.empty());
  NodeChannel& c = s.animations[0].channels[0];
  c.position_interpolation = KeyInterpolation::CubicSpline;
  c.rotation_interpolation = KeyInterpolation::CubicSpline;
  c.scale_interpolation = KeyInterpolation::Step;
  for (size_t k = 0; k < c.positions.size(); ++k) {
    c.position_in.push_back(Eigen::Vector3d(k, -0.0, 1e-300));
    c.position_out.push_back(Eigen::Vector3d(-double(k), 2.5, 3));
  }
  for (size_t k = 0; k < c.rotations.size(); ++k) {
    c.rotation_in.push_back(Eigen::Vector4d(1, 2, 3, k));
    c.rotation_out.push_back(Eigen::Vector4d(k, 3, 2, 1));
  }
  c.scale_times = {0.0, 0.5};
  c.scales = {Eigen::Vector3d::Ones(), Eigen::Vector3d(2, 2, 2)};
  c.scale_in = c.scales;
  c.scale_out = c.scales;
  SourceMesh m;
  m.name = "skin";
  m.positions = {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0)};
  m.normals = {Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ()};
  m.uvs = {Eigen::Vector2f(0, 0), Eigen::Vector2f(1, 0), Eigen::Vector2f(0, 1)};
  m.indices = {0, 1, 2};
  m.joints = {0, 1};
  m.inverse_bind = {Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Random()};
  m.vertex_joints = {{0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}};
  m.vertex_weights = {{0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
  m.material = 0;
  m.morph_targets = {{"smile", {Eigen::Vector3f(0, 0.1f, 0), Eigen::Vector3f(0, -0.0f, 0), Eigen::Vector3f(1e-30f, 0, 0)}, {}},
                     {"frown", std::vector<Eigen::Vector3f>(3, Eigen::Vector3f(0, 0, 1)),
                      std::vector<Eigen::Vector3f>(3, Eigen::Vector3f(0.5f, 0, 0))}};
  m.morph_weights = {0.25, 0.0};
  s.meshes.push_back(m);
  MorphChannel mc;
  mc.meshes = {static_cast<int>(s.meshes.size()) - 1};
  mc.targets = 2;
  mc.times = {0.0, 0.5};
  mc.weights = {0.0, 1.0, 0.75, -0.0};
  s.animations[0].morph_channels.push_back(mc);
  s.bone_meshes[1].push_back(0);
  s.materials.push_back({"mat", Eigen::Vector4d(0.1, 0.2, 0.3, 0.4), 0.25, 0.75, 0, true});
  s.textures.push_back({"image/png", {0x89, 'P', 'N', 'G', 0, 255}});
  s.declared_unit = 0.01;
  s.declared_unit_name = "cm";
  const std::string bytes = encodeScene(s);
  expectSameScene(s, decodeScene(bytes));
}

TEST(SceneWire, ErrorsComeBackWithTheirCodeAndText) {
  for (ErrorCode code : {ErrorCode::FileNotFound, ErrorCode::ImportFailed, ErrorCode::InvalidArgument,
                         ErrorCode::NoAnimation, ErrorCode::Internal}) {
    const std::string text = "cannot read 'x.fbx': reason " + std::to_string(static_cast<int>(code));
    try {
      decodeScene(encodeError(code, text));
      ADD_FAILURE() << "an error message decoded as a scene";
    } catch (const MalformedWire& e) {
      ADD_FAILURE() << e.what();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code);
      EXPECT_EQ(std::string(e.what()), text);
    }
  }
}

// Any one byte changed anywhere is refused: the header's fields or the payload's digest.
TEST(SceneWire, AFlippedByteIsRefused) {
  const std::string bytes = encodeScene(readScene(testData("cmu_skeleton_no_animation.glb")));
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::string garbled = bytes;
    garbled[i] = static_cast<char>(garbled[i] ^ 0x01);
    const std::string why = malformedWhy([&] { decodeScene(garbled); });
    ASSERT_NE(why.find("malformed"), std::string::npos) << "byte " << i << ": " << why;
  }
  const std::string error = encodeError(ErrorCode::ImportFailed, "text");
  for (size_t i = 0; i < error.size(); ++i) {
    std::string garbled = error;
    garbled[i] = static_cast<char>(garbled[i] ^ 0x80);
    ASSERT_NE(malformedWhy([&] { decodeScene(garbled); }).find("malformed"), std::string::npos) << "byte " << i;
  }
}

// A well-formed message whose indices would have the parent read out of bounds.
TEST(SceneWire, InconsistentIndicesAreRefused) {
  const SourceScene good = readScene(defaultClip());
  std::vector<std::function<void(SourceScene&)>> breaks = {
      [](SourceScene& s) { s.raw_nodes[0].parent = 5; },
      [](SourceScene& s) { s.skeleton.bones[3].parent = 3; },
      [](SourceScene& s) { s.raw_chain[2] = {100000}; },
      [](SourceScene& s) { s.is_joint.pop_back(); },
      [](SourceScene& s) { s.bone_meshes[0] = {0}; },
      [](SourceScene& s) { s.animations[0].channels[0].node = -1; },
      [](SourceScene& s) {
        SourceMesh m;
        m.positions.resize(3);
        m.indices = {0, 1, 3};
        s.meshes.push_back(m);
      },
      [](SourceScene& s) {
        SourceMesh m;
        m.positions.resize(1);
        m.joints = {0};
        m.inverse_bind.resize(1);
        m.vertex_joints = {{1, 0, 0, 0}};
        m.vertex_weights.resize(1);
        s.meshes.push_back(m);
      },
      [](SourceScene& s) {  // a morph target with fewer offsets than vertices
        SourceMesh m;
        m.positions.resize(3);
        m.morph_targets = {{"a", std::vector<Eigen::Vector3f>(2), {}}};
        m.morph_weights = {0.0};
        s.meshes.push_back(m);
      },
      [](SourceScene& s) {  // a weight channel of a mesh that is not there
        MorphChannel c;
        c.meshes = {7};
        c.targets = 1;
        c.times = {0.0};
        c.weights = {1.0};
        s.animations[0].morph_channels.push_back(c);
      },
  };
  for (size_t i = 0; i < breaks.size(); ++i) {
    SourceScene s = good;
    breaks[i](s);
    const std::string why = malformedWhy([&] { decodeScene(encodeScene(s)); });
    EXPECT_NE(why.find("malformed"), std::string::npos) << "break " << i << ": " << why;
  }
}

TEST(SceneWire, HeaderClaimsAreChecked) {
  const std::string bytes = encodeScene(readScene(defaultClip()));
  EXPECT_EQ(wireMessageSize(bytes), bytes.size());
  std::string other_version = bytes;
  other_version[8] = 3;
  EXPECT_NE(malformedWhy([&] { wireMessageSize(other_version); }).find("version 3"), std::string::npos);
  std::string huge = bytes;
  huge[23] = 0x7f;  // payload size's top byte
  EXPECT_NE(malformedWhy([&] { wireMessageSize(huge); }).find("payload"), std::string::npos);
  EXPECT_NE(malformedWhy([&] { wireMessageSize("PoiseWir"); }).find("truncated"), std::string::npos);
  EXPECT_NE(malformedWhy([&] { decodeScene("this is not a reply, but it is long enough to have a header"); })
                .find("no magic"),
            std::string::npos);
}
