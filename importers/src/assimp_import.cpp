// The only place that includes assimp. Reads a file into a SourceScene: the node tree (FBX
// pivot helpers folded away), every animation's keys in seconds, and the meshes, materials
// and embedded textures. Sampling happens elsewhere (sample_clip.cpp), on our own types.
#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/anim.h>
#include <assimp/importerdesc.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <unordered_map>

#include "bvh_guard.hpp"
#include "fbx_guard.hpp"
#include "gltf_channels.hpp"
#include "format_sniff.hpp"
#include "gltf_guard.hpp"
#include "poise/error.hpp"
#include "poise/importers/source_scene.hpp"

namespace poise {

namespace {

constexpr const char* kPivotTag = "_$AssimpFbx$_";

Eigen::Vector3d toEigen(const aiVector3D& v) { return Eigen::Vector3d(v.x, v.y, v.z); }
Eigen::Quaterniond toEigen(const aiQuaternion& q) {
  Eigen::Quaterniond e(q.w, q.x, q.y, q.z);
  // A zero quaternion (broken file) stays zero so the finiteness check downstream refuses it.
  return e.norm() > 0.0 ? e.normalized() : e;
}

BoneTransform decompose(const aiMatrix4x4& m) {
  aiVector3D s, t;
  aiQuaternion r;
  m.Decompose(s, r, t);
  BoneTransform b;
  b.translation = toEigen(t);
  b.rotation = toEigen(r);
  b.scale = toEigen(s);
  return b;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string formatOf(const std::string& ext) {
  const std::string e = lower(ext);
  if (e == "glb" || e == "gltf") return "gltf";
  if (e == "dae" || e == "collada") return "collada";
  return e;
}

struct Builder {
  SourceScene scene;
  std::vector<const aiNode*> raw;  // parallel to scene.raw_nodes
  std::vector<int> bone_of_raw;    // skeleton bone a raw node folds into (-1: helper)
  std::unordered_map<std::string, std::vector<int>> raw_by_name;

  void collect(const aiNode* node, int parent, int bone_parent, std::vector<int> pending) {
    SourceBone rb;
    rb.name = node->mName.C_Str();
    rb.parent = parent;
    rb.rest = decompose(node->mTransformation);
    scene.raw_nodes.push_back(rb);
    raw.push_back(node);
    const int index = static_cast<int>(scene.raw_nodes.size()) - 1;
    raw_by_name[rb.name].push_back(index);
    pending.push_back(index);
    int my_bone = bone_parent;
    if (rb.name.find(kPivotTag) != std::string::npos) {
      bone_of_raw.push_back(-1);  // a helper: its transform goes to the next real node below
    } else {
      SourceBone bone;
      bone.name = rb.name;
      bone.parent = bone_parent;
      Eigen::Affine3d m = Eigen::Affine3d::Identity();
      for (int r : pending) m = m * scene.raw_nodes[r].rest.matrix();
      bone.rest = BoneTransform::fromMatrix(m);
      scene.skeleton.bones.push_back(bone);
      scene.raw_chain.push_back(pending);
      my_bone = static_cast<int>(scene.skeleton.bones.size()) - 1;
      bone_of_raw.push_back(my_bone);
      pending.clear();
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i) collect(node->mChildren[i], index, my_bone, pending);
  }


  // assimp names channels and bones by node name, and glTF files repeat names (a mesh node
  // called like the bone it hangs from): prefer the node that carries no mesh.
  int rawNamed(const std::string& name) const {
    auto it = raw_by_name.find(name);
    if (it == raw_by_name.end()) return -1;
    for (int r : it->second)
      if (raw[r]->mNumMeshes == 0) return r;
    return it->second.front();
  }
  int boneNamed(const std::string& name) const {
    const int r = rawNamed(name);
    return r < 0 ? -1 : bone_of_raw[r];  // -1 for a helper: never a skin joint
  }
  // The skeleton bone whose transform includes raw node r (a helper folds into a bone below).
  std::vector<int> ownerOfRaw() const {
    std::vector<int> owner(raw.size(), -1);
    for (size_t b = 0; b < scene.raw_chain.size(); ++b)
      for (int r : scene.raw_chain[b]) owner[r] = static_cast<int>(b);
    return owner;
  }
};

double snappedTicksPerSecond(double tps) {
  if (tps <= 0.0) return 25.0;  // assimp's documented default when a file gives none
  // assimp stores a BVH "Frame Time: .0083333" as 120.0005 ticks per second; snapping such
  // rounding to the intended integer rate keeps sampled frames on the file's own frames.
  const double r = std::round(tps);
  return (r > 0.0 && std::abs(tps - r) < 1e-4 * r) ? r : tps;
}

SourceAnimation readAnimation(const aiAnimation* anim, const Builder& b) {
  SourceAnimation out;
  out.name = anim->mName.C_Str();
  const double tps = snappedTicksPerSecond(anim->mTicksPerSecond);
  out.duration = anim->mDuration / tps;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    NodeChannel nc;
    nc.node = b.rawNamed(ch->mNodeName.C_Str());
    if (nc.node < 0) continue;  // a channel for a node the tree does not have
    for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) {
      nc.position_times.push_back(ch->mPositionKeys[k].mTime / tps);
      nc.positions.push_back(toEigen(ch->mPositionKeys[k].mValue));
    }
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
      nc.rotation_times.push_back(ch->mRotationKeys[k].mTime / tps);
      nc.rotations.push_back(toEigen(ch->mRotationKeys[k].mValue));
    }
    for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) {
      nc.scale_times.push_back(ch->mScalingKeys[k].mTime / tps);
      nc.scales.push_back(toEigen(ch->mScalingKeys[k].mValue));
    }
    out.channels.push_back(std::move(nc));
  }
  return out;
}

// Blend shapes of one mesh. assimp holds them as whole vertex arrays (base plus offset); the
// glTF writer wants the offsets back.
void readMorphTargets(const aiMesh* am, SourceMesh& mesh) {
  if (!am->mAnimMeshes) return;
  for (unsigned a = 0; a < am->mNumAnimMeshes; ++a) {
    const aiAnimMesh* an = am->mAnimMeshes[a];
    if (!an || !an->mVertices || an->mNumVertices != am->mNumVertices) return;  // all or none
  }
  for (unsigned a = 0; a < am->mNumAnimMeshes; ++a) {
    const aiAnimMesh* an = am->mAnimMeshes[a];
    MorphTarget t;
    t.name = an->mName.C_Str();
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D d = an->mVertices[v] - am->mVertices[v];
      t.position_deltas.emplace_back(d.x, d.y, d.z);
    }
    if (an->mNormals && am->mNormals)
      for (unsigned v = 0; v < am->mNumVertices; ++v) {
        const aiVector3D d = an->mNormals[v] - am->mNormals[v];
        t.normal_deltas.emplace_back(d.x, d.y, d.z);
      }
    mesh.morph_targets.push_back(std::move(t));
    mesh.morph_weights.push_back(std::isfinite(an->mWeight) ? an->mWeight : 0.0);
  }
  // A broken file's non-finite or huge offsets would be written on; the mesh keeps its base.
  for (const MorphTarget& t : mesh.morph_targets)
    for (const auto* list : {&t.position_deltas, &t.normal_deltas})
      for (const Eigen::Vector3f& d : *list)
        if (!d.allFinite() || d.cwiseAbs().maxCoeff() > 1e7f) {
          mesh.morph_targets.clear();
          mesh.morph_weights.clear();
          return;
        }
}

// Morph weight channels name the node whose mesh they drive; assimp made one aiMesh per
// glTF primitive, and the channel drives all of that node's meshes.
void readMorphChannels(const aiAnimation* anim, const Builder& b, const std::vector<int>& mesh_index,
                       SourceAnimation& out) {
  const double tps = snappedTicksPerSecond(anim->mTicksPerSecond);
  for (unsigned c = 0; c < anim->mNumMorphMeshChannels && anim->mMorphMeshChannels; ++c) {
    const aiMeshMorphAnim* ch = anim->mMorphMeshChannels[c];
    if (!ch || ch->mNumKeys == 0 || !ch->mKeys) continue;
    MorphChannel mc;
    auto it = b.raw_by_name.find(ch->mName.C_Str());
    if (it == b.raw_by_name.end()) continue;
    for (int r : it->second)
      for (unsigned k = 0; k < b.raw[r]->mNumMeshes; ++k) {
        const unsigned m = b.raw[r]->mMeshes[k];
        if (m < mesh_index.size() && mesh_index[m] >= 0 && !b.scene.meshes[mesh_index[m]].morph_targets.empty())
          mc.meshes.push_back(mesh_index[m]);
      }
    if (mc.meshes.empty()) continue;
    mc.targets = static_cast<int>(b.scene.meshes[mc.meshes[0]].morph_targets.size());
    bool same = true;
    for (int m : mc.meshes) same = same && static_cast<int>(b.scene.meshes[m].morph_targets.size()) == mc.targets;
    if (!same) continue;  // glTF needs one target count for all primitives of a mesh
    bool ordered = true;
    for (unsigned k = 0; k < ch->mNumKeys; ++k) {
      const aiMeshMorphKey& key = ch->mKeys[k];
      const double t = key.mTime / tps;
      ordered = ordered && std::isfinite(t) && (mc.times.empty() || t >= mc.times.back());
      mc.times.push_back(t);
      const size_t row = mc.weights.size();
      mc.weights.resize(row + mc.targets, 0.0);
      for (unsigned v = 0; v < key.mNumValuesAndWeights && key.mValues && key.mWeights; ++v)
        if (key.mValues[v] < static_cast<unsigned>(mc.targets) && std::isfinite(key.mWeights[v]))
          mc.weights[row + key.mValues[v]] = key.mWeights[v];
    }
    if (ordered) out.morph_channels.push_back(std::move(mc));  // else a broken file's: dropped
  }
}

std::vector<int> readMeshes(const aiScene* s, Builder& b) {
  SourceScene& scene = b.scene;
  scene.bone_meshes.assign(scene.skeleton.bones.size(), {});
  std::vector<int> mesh_index(s->mNumMeshes, -1);
  for (unsigned m = 0; m < s->mNumMeshes; ++m) {
    const aiMesh* am = s->mMeshes[m];
    if (am->mNumVertices == 0 || !am->mVertices) continue;
    SourceMesh mesh;
    mesh.name = am->mName.C_Str();
    mesh.material = static_cast<int>(am->mMaterialIndex);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      if (am->HasNormals()) {
        Eigen::Vector3f n(am->mNormals[v].x, am->mNormals[v].y, am->mNormals[v].z);
        mesh.normals.push_back(n.norm() > 0.0f ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::UnitY());
      }
      if (am->HasTextureCoords(0)) mesh.uvs.emplace_back(am->mTextureCoords[0][v].x, am->mTextureCoords[0][v].y);
    }
    // Polygons as fans (no aiProcess_Triangulate: it asserts on some broken meshes and takes
    // the process down); points and lines are dropped; bad indices drop their face.
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices < 3 || !face.mIndices) continue;
      bool in_range = true;
      for (unsigned k = 0; k < face.mNumIndices; ++k) in_range = in_range && face.mIndices[k] < am->mNumVertices;
      if (!in_range) continue;
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
        mesh.indices.insert(mesh.indices.end(), {face.mIndices[0], face.mIndices[k], face.mIndices[k + 1]});
    }
    if (mesh.indices.empty()) continue;
    readMorphTargets(am, mesh);
    if (am->HasBones()) {
      std::vector<std::vector<std::pair<float, uint16_t>>> influences(am->mNumVertices);
      for (unsigned j = 0; j < am->mNumBones; ++j) {
        const aiBone* bone = am->mBones[j];
        const int skel = b.boneNamed(bone->mName.C_Str());
        if (skel < 0) continue;
        const uint16_t local = static_cast<uint16_t>(mesh.joints.size());
        mesh.joints.push_back(skel);
        Eigen::Matrix4d ibm;
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) ibm(r, c) = bone->mOffsetMatrix[r][c];
        mesh.inverse_bind.push_back(ibm);
        scene.is_joint[skel] = 1;
        for (unsigned w = 0; w < bone->mNumWeights; ++w) {
          const aiVertexWeight& vw = bone->mWeights[w];
          if (vw.mVertexId < am->mNumVertices && vw.mWeight > 0.0f && std::isfinite(vw.mWeight))
            influences[vw.mVertexId].push_back({vw.mWeight, local});
        }
      }
      if (!mesh.joints.empty()) {
        for (auto& inf : influences) {
          std::sort(inf.begin(), inf.end(), [](auto& x, auto& y) { return x.first > y.first; });
          std::array<uint16_t, 4> jv{0, 0, 0, 0};
          std::array<float, 4> wv{0, 0, 0, 0};
          for (size_t k = 0; k < inf.size() && k < 4; ++k) {
            jv[k] = inf[k].second;
            wv[k] = inf[k].first;
          }
          mesh.vertex_joints.push_back(jv);
          mesh.vertex_weights.push_back(wv);
        }
      }
    }
    mesh_index[m] = static_cast<int>(scene.meshes.size());
    scene.meshes.push_back(std::move(mesh));
  }
  for (size_t r = 0; r < b.raw.size(); ++r) {
    const int bone = b.bone_of_raw[r];
    if (bone < 0) continue;
    for (unsigned k = 0; k < b.raw[r]->mNumMeshes; ++k) {
      const unsigned m = b.raw[r]->mMeshes[k];
      if (m < s->mNumMeshes && mesh_index[m] >= 0) scene.bone_meshes[bone].push_back(mesh_index[m]);
    }
  }
  return mesh_index;
}

void readMaterials(const aiScene* s, SourceScene& scene) {
  for (unsigned t = 0; t < s->mNumTextures; ++t) {
    const aiTexture* tex = s->mTextures[t];
    SourceTexture st;
    const std::string hint = lower(tex->achFormatHint);
    if (tex->mHeight == 0 && (hint == "png" || hint == "jpg" || hint == "jpeg")) {
      st.mime_type = hint == "png" ? "image/png" : "image/jpeg";
      const auto* bytes = reinterpret_cast<const uint8_t*>(tex->pcData);
      st.bytes.assign(bytes, bytes + tex->mWidth);
    }
    scene.textures.push_back(std::move(st));  // empty bytes: a format we do not write
  }
  for (unsigned m = 0; m < s->mNumMaterials; ++m) {
    const aiMaterial* am = s->mMaterials[m];
    SourceMaterial mat;
    aiString name;
    if (am->Get(AI_MATKEY_NAME, name) == AI_SUCCESS) mat.name = name.C_Str();
    aiColor4D c;
    if (am->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS || am->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
      mat.base_color = Eigen::Vector4d(c.r, c.g, c.b, c.a).cwiseMax(0.0).cwiseMin(1.0);
    float f;
    if (am->Get(AI_MATKEY_METALLIC_FACTOR, f) == AI_SUCCESS && std::isfinite(f)) mat.metallic = std::clamp<double>(f, 0, 1);
    if (am->Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == AI_SUCCESS && std::isfinite(f)) mat.roughness = std::clamp<double>(f, 0, 1);
    int two_sided = 0;
    if (am->Get(AI_MATKEY_TWOSIDED, two_sided) == AI_SUCCESS) mat.double_sided = two_sided != 0;
    aiString path;
    for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
      if (am->GetTexture(type, 0, &path) != AI_SUCCESS) continue;
      const aiTexture* tex = s->GetEmbeddedTexture(path.C_Str());
      for (unsigned t = 0; tex && t < s->mNumTextures; ++t)
        if (s->mTextures[t] == tex && !scene.textures[t].bytes.empty()) mat.texture = static_cast<int>(t);
      break;
    }
    scene.materials.push_back(mat);
  }
}

double metadataNumber(const aiScene* s, const char* key, double fallback) {
  if (!s->mMetaData) return fallback;
  float f;
  double d;
  if (s->mMetaData->Get(key, f)) return f;
  if (s->mMetaData->Get(key, d)) return d;
  return fallback;
}

SourceScene fromScene(const aiScene* s, const std::string& format, const std::string& gltf_bytes) {
  if (!s->mRootNode) throw Error(ErrorCode::ImportFailed, "the file has no node hierarchy");
  Builder b;
  b.scene.format = format;
  b.collect(s->mRootNode, -1, -1, {});
  SourceScene& scene = b.scene;
  scene.is_joint.assign(scene.skeleton.bones.size(), 0);
  const std::vector<int> owner = b.ownerOfRaw();
  for (unsigned a = 0; a < s->mNumAnimations; ++a) {
    scene.animations.push_back(readAnimation(s->mAnimations[a], b));
    for (const NodeChannel& ch : scene.animations.back().channels)
      if (owner[ch.node] >= 0) scene.is_joint[owner[ch.node]] = 1;
  }
  // BVH meshes are assimp's own stick figure of the skeleton, not the user's character.
  if (format != "bvh") {
    const std::vector<int> mesh_index = readMeshes(s, b);
    for (unsigned a = 0; a < s->mNumAnimations; ++a)
      readMorphChannels(s->mAnimations[a], b, mesh_index, scene.animations[a]);
    readMaterials(s, scene);
  } else {
    scene.bone_meshes.assign(scene.skeleton.bones.size(), {});
  }
  if (format == "gltf") {
    scene.declared_unit = 1.0;  // glTF 2.0 is in metres by definition
    scene.declared_unit_name = "m (glTF)";
    if (!gltf_bytes.empty())
      applyGltfInterpolation(gltf_bytes, scene, [&b](const std::string& n) { return b.rawNamed(n); });
  } else if (format == "fbx") {
    const double cm_per_unit = metadataNumber(s, "UnitScaleFactor", 0.0);
    if (cm_per_unit > 0.0 && std::isfinite(cm_per_unit)) {
      scene.declared_unit = cm_per_unit * 0.01;
      scene.declared_unit_name = "fbx UnitScaleFactor " + std::to_string(cm_per_unit).substr(0, 6);
    }
  }
  return std::move(b.scene);
}

// assimp carries some 40 readers; Poise takes animation formats only (FBX, glTF, BVH,
// COLLADA), and every other reader is attack surface: assimp 5.2's OFF reader aborts the
// process on its own test file invalid/OutOfMemory.off. The others are unregistered.
void keepAnimationReaders(Assimp::Importer& importer) {
  static const char* kKeep[] = {"fbx", "gltf", "glb", "bvh", "dae", "zae"};
  std::vector<Assimp::BaseImporter*> drop;
  for (size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* desc = importer.GetImporterInfo(i);
    std::istringstream exts(desc && desc->mFileExtensions ? desc->mFileExtensions : "");
    bool keep = false;
    for (std::string e; exts >> e;)
      for (const char* k : kKeep) keep = keep || lower(e) == k;
    if (!keep) drop.push_back(importer.GetImporter(i));
  }
  for (Assimp::BaseImporter* reader : drop)
    if (reader && importer.UnregisterLoader(reader) == AI_SUCCESS) delete reader;  // no longer the Importer's
}

void configure(Assimp::Importer& importer) {
  keepAnimationReaders(importer);
  // Removes most of assimp's $AssimpFbx$ pivot helper nodes (docs/ARCHITECTURE.md); the rest are
  // folded into their real node by Builder::collect.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
}

// No post-processing: readMeshes triangulates and keeps the 4 largest weights itself, so
// fewer of assimp's code paths see hostile input.
constexpr unsigned kFlags = 0;

std::string readError(const Assimp::Importer& importer) {
  std::string e = importer.GetErrorString();
  if (e.find("No suitable reader") != std::string::npos) e += " (Poise reads FBX, glTF/GLB, BVH and COLLADA)";
  return e;
}

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  return ext.empty() ? ext : ext.substr(1);
}

std::string readBytes(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  std::string out;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  std::fclose(f);
  return out;
}

// The guard for the reader assimp will pick: by extension, or, for an extension none of the
// kept readers claims, by the signatures they look for in the first 200 bytes (lower-cased,
// NULs dropped) in assimp's registry order: BVH, COLLADA, FBX, glTF.
void guard(const std::string& format, const std::string& bytes) {
  if (format == "gltf") return guardGltf(bytes);
  if (format == "bvh") return guardBvh(bytes);
  if (format == "fbx") return guardFbx(bytes);
  if (format == "collada" || format == "zae" || format == "xml") return;
  std::string head;
  for (size_t i = 0; i < bytes.size() && i < 200; ++i)
    if (bytes[i]) head += static_cast<char>(std::tolower(static_cast<unsigned char>(bytes[i])));
  if (head.find("hierarchy") != std::string::npos) return guardBvh(bytes);
  if (head.find("<collada") != std::string::npos) return;
  if (head.find("fbx") != std::string::npos || head.find(" \n\r\n ") != std::string::npos) return guardFbx(bytes);
  guardGltf(bytes);
}

}  // namespace

SourceScene readScene(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec))
    throw Error(ErrorCode::FileNotFound, "cannot open '" + path + "': no such file");
  const std::string format = formatOf(extensionOf(path));
  std::string bytes = readBytes(path);
  try {
    guard(format, bytes);
  } catch (const Error& e) {
    throw Error(e.code(), "cannot read '" + path + "': " + e.what());
  }
  if (format != "gltf") std::string().swap(bytes);  // only glTF's interpolation reads them again
  Assimp::Importer importer;
  configure(importer);
  const aiScene* scene = importer.ReadFile(path, kFlags);
  if (!scene)
    throw Error(ErrorCode::ImportFailed, "cannot read '" + path + "': " + readError(importer));
  SourceScene out = fromScene(scene, format, bytes);
  out.source_path = path;
  return out;
}

SourceScene readSceneFromMemory(const void* data, size_t size, const std::string& hint) {
  if (!data || size == 0) throw Error(ErrorCode::InvalidArgument, "empty buffer");
  checkFormatMatches(std::string_view(static_cast<const char*>(data), size), hint, "the buffer");
  const std::string format = formatOf(hint);
  try {
    guard(format, std::string(static_cast<const char*>(data), size));
  } catch (const Error& e) {
    throw Error(e.code(), std::string("cannot read the buffer: ") + e.what());
  }
  Assimp::Importer importer;
  configure(importer);
  const aiScene* scene = importer.ReadFileFromMemory(data, size, kFlags, hint.c_str());
  if (!scene)
    throw Error(ErrorCode::ImportFailed, std::string("cannot read the buffer: ") + readError(importer));
  SourceScene out = fromScene(scene, format,
                              format == "gltf" ? std::string(static_cast<const char*>(data), size) : std::string());
  out.source_path = kMemorySourcePath;
  return out;
}

}  // namespace poise
