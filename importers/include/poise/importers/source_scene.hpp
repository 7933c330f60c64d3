// A file as read, before any animation is sampled: its node tree (with assimp's FBX pivot
// helpers folded away), every animation's keys, and the meshes, materials and textures the
// glTF exporter writes back. Holds no assimp types: only assimp_import.cpp sees assimp.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "poise/source_clip.hpp"

namespace poise {

enum class KeyInterpolation { Linear, Step, CubicSpline };

// Keys of one node in one animation, times in seconds. Cubic-spline channels carry the glTF
// in/out tangents (per second) beside each value.
struct NodeChannel {
  int node = -1;  // index into SourceScene::raw_nodes
  KeyInterpolation position_interpolation = KeyInterpolation::Linear;
  KeyInterpolation rotation_interpolation = KeyInterpolation::Linear;
  KeyInterpolation scale_interpolation = KeyInterpolation::Linear;
  std::vector<double> position_times, rotation_times, scale_times;
  std::vector<Eigen::Vector3d> positions, scales;
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> position_in, position_out, scale_in, scale_out;  // cubic only
  std::vector<Eigen::Vector4d> rotation_in, rotation_out;                       // x y z w, cubic only
};

// Morph target weights of some meshes in one animation (glTF "weights" channels): one value
// per target per key, row-major by key. `meshes` index SourceScene::meshes (the primitives of
// the node the channel animates).
struct MorphChannel {
  std::vector<int> meshes;
  int targets = 0;
  std::vector<double> times;    // seconds
  std::vector<double> weights;  // times.size() x targets
};

struct SourceAnimation {
  std::string name;
  double duration = 0.0;  // seconds
  std::vector<NodeChannel> channels;
  std::vector<MorphChannel> morph_channels;
};

// One blend shape of a mesh: offsets added to the base vertices at weight 1.
struct MorphTarget {
  std::string name;
  std::vector<Eigen::Vector3f> position_deltas;  // one per vertex
  std::vector<Eigen::Vector3f> normal_deltas;    // one per vertex, or empty
};

// One triangle list with one material; skinned when `joints` is not empty.
struct SourceMesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions, normals;
  std::vector<Eigen::Vector2f> uvs;
  std::vector<uint32_t> indices;
  std::vector<int> joints;                       // skeleton bone of each skin joint
  std::vector<Eigen::Matrix4d> inverse_bind;     // per skin joint
  std::vector<std::array<uint16_t, 4>> vertex_joints;  // indices into `joints`
  std::vector<std::array<float, 4>> vertex_weights;    // as in the file (may not sum to 1)
  int material = -1;
  std::vector<MorphTarget> morph_targets;
  std::vector<double> morph_weights;  // the weights at rest, one per target
};

struct SourceMaterial {
  std::string name;
  Eigen::Vector4d base_color = Eigen::Vector4d::Ones();
  double metallic = 0.0, roughness = 1.0;
  int texture = -1;  // index into SourceScene::textures
  bool double_sided = false;
};

struct SourceTexture {
  std::string mime_type;  // "image/png" or "image/jpeg"
  std::vector<uint8_t> bytes;
};

// SourceScene::source_path of a scene read from a buffer: it names no file.
inline constexpr const char* kMemorySourcePath = "<memory>";

struct SourceScene {
  std::string source_path;
  std::string format;     // "bvh", "fbx", "gltf", "collada", ...
  // assimp's node tree, parents first, helpers included; channels refer to these.
  std::vector<SourceBone> raw_nodes;
  // The skeleton: raw nodes minus `$AssimpFbx$` helpers. raw_chain[b] lists the raw nodes
  // whose local transforms multiply into bone b's (outermost helper first, b's own last).
  SourceSkeleton skeleton;
  std::vector<std::vector<int>> raw_chain;
  std::vector<char> is_joint;            // per bone: a skin joint or animated
  std::vector<std::vector<int>> bone_meshes;  // per bone: indices into `meshes` it carries
  std::vector<SourceAnimation> animations;
  std::vector<SourceMesh> meshes;
  std::vector<SourceMaterial> materials;
  std::vector<SourceTexture> textures;
  // Metres per file unit when the file says so (glTF: 1; FBX: UnitScaleFactor / 100); 0 when
  // the file has no unit (BVH) and the height decides.
  double declared_unit = 0.0;
  std::string declared_unit_name;
};

// Throws poise::Error: FileNotFound, ImportFailed.
SourceScene readScene(const std::string& path);
SourceScene readSceneFromMemory(const void* data, size_t size, const std::string& format_hint);

}  // namespace poise
