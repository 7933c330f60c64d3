// FBX out through assimp's exporter (fbx_export.hpp): an aiScene built from the written
// motion, exported to memory as "fbx" (binary).
#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/metadata.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <set>

#include "poise/error.hpp"
#include "poise/importers/fbx_export.hpp"

namespace poise {

namespace {

aiMatrix4x4 toAi(const Eigen::Matrix4d& m) {
  aiMatrix4x4 a;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a[r][c] = static_cast<ai_real>(m(r, c));
  return a;
}

aiString aiName(const std::string& s) { return aiString(s); }

template <class T>
T* newArray(size_t n) {
  return n ? new T[n] : nullptr;
}

// FBX's TimeMode for a rate it has a mode for (FbxTime::EMode), else 14 (custom).
int timeMode(double fps) {
  const std::pair<double, int> modes[] = {{120, 1}, {100, 2}, {60, 3}, {50, 4}, {48, 5}, {30, 6},
                                          {25, 10}, {24, 11}, {1000, 12}, {96, 15}, {72, 16}};
  for (const auto& m : modes)
    if (std::abs(fps - m.first) < 1e-9 * m.first) return m.second;
  return 14;
}

void setChildren(aiNode* node, const std::vector<aiNode*>& kids) {
  node->mNumChildren = static_cast<unsigned>(kids.size());
  node->mChildren = newArray<aiNode*>(kids.size());
  for (size_t i = 0; i < kids.size(); ++i) {
    node->mChildren[i] = kids[i];
    kids[i]->mParent = node;
  }
}

// Weights of a skinned source mesh by skin joint: (vertex, weight), renormalized per vertex.
std::vector<std::vector<aiVertexWeight>> weightsByJoint(const SourceMesh& m) {
  std::vector<std::vector<aiVertexWeight>> out(m.joints.size());
  for (size_t v = 0; v < m.vertex_joints.size() && v < m.positions.size(); ++v) {
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k)
      if (m.vertex_weights[v][k] > 0.0f && std::isfinite(m.vertex_weights[v][k])) sum += m.vertex_weights[v][k];
    for (int k = 0; k < 4; ++k) {
      const float w = m.vertex_weights[v][k];
      const size_t j = m.vertex_joints[v][k];
      if (sum > 0.0f && w > 0.0f && std::isfinite(w) && j < out.size())
        out[j].push_back(aiVertexWeight(static_cast<unsigned>(v), w / sum));
    }
  }
  return out;
}

aiMesh* meshOf(const SourceMesh& s, const Eigen::Matrix3d& turn, double scale, unsigned material) {
  auto* m = new aiMesh();
  m->mName = aiName(s.name);
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mMaterialIndex = material;
  m->mNumVertices = static_cast<unsigned>(s.positions.size());
  m->mVertices = newArray<aiVector3D>(s.positions.size());
  for (size_t v = 0; v < s.positions.size(); ++v) {
    const Eigen::Vector3d p = scale * (turn * s.positions[v].cast<double>());
    m->mVertices[v] = aiVector3D(p.x(), p.y(), p.z());
  }
  if (s.normals.size() == s.positions.size()) {
    m->mNormals = newArray<aiVector3D>(s.normals.size());
    for (size_t v = 0; v < s.normals.size(); ++v) {
      const Eigen::Vector3d n = turn * s.normals[v].cast<double>();
      m->mNormals[v] = aiVector3D(n.x(), n.y(), n.z());
    }
  }
  if (s.uvs.size() == s.positions.size()) {
    m->mTextureCoords[0] = newArray<aiVector3D>(s.uvs.size());
    m->mNumUVComponents[0] = 2;
    for (size_t v = 0; v < s.uvs.size(); ++v) m->mTextureCoords[0][v] = aiVector3D(s.uvs[v].x(), s.uvs[v].y(), 0);
  }
  m->mNumFaces = static_cast<unsigned>(s.indices.size() / 3);
  m->mFaces = newArray<aiFace>(m->mNumFaces);
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) m->mFaces[f].mIndices[k] = s.indices[3 * f + k];
  }
  return m;
}

aiBone* boneOf(const std::string& name, const Eigen::Matrix4d& offset, const std::vector<aiVertexWeight>& weights) {
  auto* b = new aiBone();
  b->mName = aiName(name);
  b->mOffsetMatrix = toAi(offset);
  b->mNumWeights = static_cast<unsigned>(weights.size());
  b->mWeights = newArray<aiVertexWeight>(weights.size());
  for (size_t i = 0; i < weights.size(); ++i) b->mWeights[i] = weights[i];
  return b;
}

void setBones(aiMesh* m, std::vector<aiBone*> bones) {
  m->mNumBones = static_cast<unsigned>(bones.size());
  m->mBones = newArray<aiBone*>(bones.size());
  for (size_t i = 0; i < bones.size(); ++i) m->mBones[i] = bones[i];
}


// assimp 5.2.5 writes a nested record list without the null record that must close it
// (FBXHeaderExtension/CreationTimeStamp), which Blender's reader refuses, and an
// AnimationLayer object without the (empty) nested list every object has, which makes
// assimp's own reader drop the animation. The records are re-serialized with their offsets
// recomputed, every nested list closed and every object given one; the footer's alignment
// padding follows the new length. Its AnimationStack's LocalStop/ReferenceStop are whole
// seconds (the clip's end truncated) and GlobalSettings' TimeSpanStop is always 1 s: all
// three are set to the clip's end, which importers take as its length.
class FbxRecords {
 public:
  FbxRecords(const std::string& in, double stop_seconds)
      : in_(in), stop_(static_cast<int64_t>(std::llround(stop_seconds * 46186158000.0))) {}

  std::string rewrite() {
    if (in_.size() < 27 + 25) fail();
    uint32_t version = 0;
    std::memcpy(&version, in_.data() + 23, 4);
    wide_ = version >= 7500;
    head_ = wide_ ? 25 : 13;
    out_ = in_.substr(0, 27);
    size_t at = 27;
    while (true) {
      if (at + head_ > in_.size()) fail();
      if (word(at) == 0) break;
      at = record(at, in_.size(), false);
    }
    out_.append(head_, '\0');  // the top level's null record
    at += head_;
    if (at + 16 > in_.size() || in_.size() < 16) fail();
    out_ += in_.substr(at, 16);  // footer id
    const size_t pad = 16 - (out_.size() % 16);
    out_.append(pad, '\0');
    out_.append(4, '\0');
    out_.append(reinterpret_cast<const char*>(&version), 4);
    out_.append(120, '\0');
    out_ += in_.substr(in_.size() - 16);
    return out_;
  }

 private:
  [[noreturn]] static void fail() { throw Error(ErrorCode::Internal, "fbx export: assimp wrote a file we cannot read back"); }
  uint64_t word(size_t at) const {
    uint64_t v = 0;
    if (wide_) std::memcpy(&v, in_.data() + at, 8);
    else {
      uint32_t u = 0;
      std::memcpy(&u, in_.data() + at, 4);
      v = u;
    }
    return v;
  }
  void putWord(size_t at, uint64_t v) {
    if (wide_) std::memcpy(&out_[at], &v, 8);
    else {
      const uint32_t u = static_cast<uint32_t>(v);
      std::memcpy(&out_[at], &u, 4);
    }
  }
  // Copies the record at `at` (its list ends at `limit`) and returns where it ended in `in_`.
  size_t record(size_t at, size_t limit, bool object) {
    const size_t w = wide_ ? 8 : 4;
    const uint64_t end = word(at);
    const uint64_t props = word(at + 2 * w);
    const size_t name_len = static_cast<unsigned char>(in_[at + 3 * w]);
    const size_t body = at + head_ + name_len;
    if (end <= at || end > limit || body + props > end) fail();
    const size_t start = out_.size();
    out_ += in_.substr(at, head_ + name_len + props);
    const bool objects = in_.compare(at + head_, name_len, "Objects") == 0;
    if (in_.compare(at + head_, name_len, "P") == 0) patchStop(start + head_ + name_len, props);
    size_t p = body + props;
    bool nested = false;
    while (p < end) {
      nested = true;
      if (p + head_ <= end && word(p) == 0) {  // the list's own null record
        p += head_;
        break;
      }
      p = record(p, end, objects);
    }
    if (p != end) fail();
    if (nested || object) out_.append(head_, '\0');
    putWord(start, out_.size());
    return end;
  }

  // A "P" property record (name, type, label, flags, value...) naming one of the stop times:
  // its KTime value (an 'L' property) becomes the clip's end.
  void patchStop(size_t at, size_t length) {
    const size_t end = at + length;
    if (length < 5 || out_[at] != 'S') return;
    uint32_t n = 0;
    std::memcpy(&n, &out_[at + 1], 4);
    if (at + 5 + n > end) return;
    const std::string name = out_.substr(at + 5, n);
    if (name != "LocalStop" && name != "ReferenceStop" && name != "TimeSpanStop") return;
    size_t p = at;
    for (int k = 0; k < 4 && p < end; ++k) {  // the four strings
      if (out_[p] != 'S' || p + 5 > end) return;
      std::memcpy(&n, &out_[p + 1], 4);
      p += 5 + n;
    }
    if (p + 9 > end || out_[p] != 'L') return;
    std::memcpy(&out_[p + 1], &stop_, 8);
  }

  const std::string& in_;
  int64_t stop_ = 0;
  std::string out_;
  bool wide_ = true;
  size_t head_ = 25;
};

// A bone's scale (its x factor, as a uniform scale) carried into its children's translations
// instead, parents before children: a source whose scale sits on a node above the joints (the
// CMU FBX's 100) otherwise leaves joint translations of a fraction of a millimetre once metres
// are baked in, and assimp's FBX reader drops a Lcl Translation that small (squared length
// below float epsilon, it seems). A uniform scale commutes with translations and rotations,
// so every joint's world position and rotation stay exact; its world loses the factor
// returned per bone.
std::vector<double> carryScales(const SourceSkeleton& sk, BoneTransform* pose) {
  const size_t nb = sk.bones.size();
  std::vector<double> carried(nb, 1.0);
  for (size_t b = 0; b < nb; ++b) {
    const int p = sk.bones[b].parent;
    const double above = p < 0 ? 1.0 : carried[p];
    const double k = pose[b].scale.x() > 0.0 && std::isfinite(pose[b].scale.x()) ? pose[b].scale.x() : 1.0;
    pose[b].translation *= above;
    pose[b].scale /= k;
    carried[b] = above * k;
  }
  return carried;
}

}  // namespace

std::string fbxBinary(const SourceScene* scene, const WrittenMotion& w, const FbxExportOptions& options) {
  const SourceSkeleton& sk = w.skeleton;
  const size_t nb = sk.bones.size();
  if (w.frames < 1 || nb == 0 || w.locals.size() != static_cast<size_t>(w.frames) * nb || !(w.dt > 0.0))
    throw Error(ErrorCode::InvalidArgument, "fbx export: no frames, or poses that do not match the skeleton");
  // FBX finds skin bones and animated nodes by name: a name met again (glTF allows that) gets
  // a suffix, as does a bone named like a node the file needs for itself.
  std::set<std::string> names = {"RootNode", kFbxPlaceholderMesh};
  std::vector<std::string> name(nb);
  for (size_t b = 0; b < nb; ++b) {
    const std::string base = sk.bones[b].name.empty() ? "bone" : sk.bones[b].name;
    name[b] = base;
    for (int k = 2; !names.insert(name[b]).second; ++k) name[b] = base + "_" + std::to_string(k);
  }

  std::vector<BoneTransform> rest(nb);
  for (size_t b = 0; b < nb; ++b) rest[b] = sk.bones[b].rest;
  std::vector<BoneTransform> locals = w.locals;
  bool parents_first = true;
  for (size_t b = 0; b < nb; ++b) parents_first = parents_first && sk.bones[b].parent < static_cast<int>(b);
  std::vector<double> rest_carried(nb, 1.0);
  if (parents_first) {
    rest_carried = carryScales(sk, rest.data());
    for (int f = 0; f < w.frames; ++f) carryScales(sk, &locals[static_cast<size_t>(f) * nb]);
  }

  // The top's rotation goes onto the roots; its scale is the file's unit.
  const Eigen::Quaterniond turn = w.top.rotation.normalized();
  const double unit = w.top.scale.x();
  auto onRoot = [&](BoneTransform t, int bone) {
    if (sk.bones[bone].parent < 0) {
      t.translation = turn * t.translation;
      t.rotation = turn * t.rotation;
    }
    return t;
  };
  std::vector<Eigen::Matrix4d> rest_world(nb);
  for (size_t b = 0; b < nb; ++b) {
    const int p = sk.bones[b].parent;
    const Eigen::Matrix4d local = onRoot(rest[b], static_cast<int>(b)).matrix().matrix();
    rest_world[b] = p < 0 ? local : Eigen::Matrix4d(rest_world[p] * local);
  }

  std::unique_ptr<aiScene> s(new aiScene());
  s->mRootNode = new aiNode("RootNode");
  std::vector<aiNode*> node(nb);
  std::vector<std::vector<aiNode*>> kids(nb);
  std::vector<aiNode*> top_kids;
  for (size_t b = 0; b < nb; ++b) {
    node[b] = new aiNode(name[b]);
    node[b]->mTransformation = toAi(onRoot(rest[b], static_cast<int>(b)).matrix().matrix());
    const int p = sk.bones[b].parent;
    (p < 0 ? top_kids : kids[p]).push_back(node[b]);
  }

  // Meshes: skinned ones under the root node, rigid ones under their bone.
  std::vector<aiMesh*> meshes;
  std::vector<aiMaterial*> materials;
  std::vector<aiTexture*> textures;
  // The source meshes' bones by their written index (a root bone may have been added).
  const size_t ns = w.written_of_source.empty() ? nb : w.written_of_source.size();
  auto written = [&](int source_bone) {
    return w.written_of_source.empty() ? source_bone : w.written_of_source[static_cast<size_t>(source_bone)];
  };
  const bool with_meshes = options.include_meshes && scene && scene->skeleton.bones.size() == ns &&
                           scene->bone_meshes.size() == ns;
  std::vector<char> in_skin(nb, 0);
  int first_skinned = -1;
  // Skinned vertices go where the joints went: turned up and in the written units.
  const Eigen::Matrix3d turn_m = w.mesh_rotation.normalized().toRotationMatrix();
  Eigen::Matrix4d unturn = Eigen::Matrix4d::Identity();
  unturn.topLeftCorner<3, 3>() = turn_m.transpose();
  if (with_meshes) {
    std::vector<int> texture_of(scene->textures.size(), -1);
    for (size_t t = 0; t < scene->textures.size(); ++t) {
      const SourceTexture& st = scene->textures[t];
      if (st.bytes.empty()) continue;
      auto* tex = new aiTexture();
      tex->mWidth = static_cast<unsigned>(st.bytes.size());
      tex->mHeight = 0;  // compressed (PNG/JPEG bytes as in the file)
      std::strncpy(tex->achFormatHint, st.mime_type == "image/png" ? "png" : "jpg", HINTMAXTEXTURELEN - 1);
      tex->pcData = new aiTexel[(st.bytes.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)];
      std::memcpy(tex->pcData, st.bytes.data(), st.bytes.size());
      texture_of[t] = static_cast<int>(textures.size());
      textures.push_back(tex);
    }
    for (const SourceMaterial& sm : scene->materials) {
      auto* mat = new aiMaterial();
      const aiString name(sm.name.empty() ? "material" + std::to_string(materials.size()) : sm.name);
      mat->AddProperty(&name, AI_MATKEY_NAME);
      const aiColor4D c(sm.base_color[0], sm.base_color[1], sm.base_color[2], sm.base_color[3]);
      mat->AddProperty(&c, 1, AI_MATKEY_COLOR_DIFFUSE);
      const float opacity = static_cast<float>(sm.base_color[3]);
      mat->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
      if (sm.texture >= 0 && sm.texture < static_cast<int>(texture_of.size()) && texture_of[sm.texture] >= 0) {
        const aiString path("*" + std::to_string(texture_of[sm.texture]));
        mat->AddProperty(&path, AI_MATKEY_TEXTURE_DIFFUSE(0));
      }
      materials.push_back(mat);
    }
    std::vector<aiNode*> mesh_nodes;
    for (size_t sb = 0; sb < ns; ++sb)
      for (int mi : scene->bone_meshes[sb]) {
        const size_t b = static_cast<size_t>(written(static_cast<int>(sb)));
        const SourceMesh& sm = scene->meshes[mi];
        if (sm.indices.empty() || sm.positions.empty()) continue;
        unsigned material = 0;
        if (sm.material >= 0 && sm.material < static_cast<int>(materials.size())) material = sm.material;
        else material = static_cast<unsigned>(materials.size());  // the default one, added below
        const bool skinned = !sm.joints.empty() && sm.vertex_joints.size() == sm.positions.size();
        aiMesh* m = meshOf(sm, skinned ? turn_m : Eigen::Matrix3d::Identity(), w.mesh_scale, material);
        if (skinned) {
          const auto weights = weightsByJoint(sm);
          std::vector<aiBone*> bones;
          std::set<int> seen;
          for (size_t j = 0; j < sm.joints.size(); ++j) {
            if (sm.joints[j] < 0 || sm.joints[j] >= static_cast<int>(ns)) continue;
            const int bone = written(sm.joints[j]);
            if (!seen.insert(bone).second) continue;
            in_skin[bone] = 1;
            Eigen::Matrix4d inv = sm.inverse_bind[j];
            inv.block<3, 1>(0, 3) *= w.mesh_scale;  // s * IBM * s^-1: the units now in the joints
            inv.topRows<3>() *= rest_carried[bone];  // the scale the joint no longer has
            bones.push_back(boneOf(name[bone], inv * unturn, weights[j]));
          }
          setBones(m, bones);
          if (first_skinned < 0) first_skinned = static_cast<int>(meshes.size());
        }
        auto* n = new aiNode(sm.name.empty() || names.count(sm.name) ? name[b] + "_mesh" + std::to_string(mi) : sm.name);
        names.insert(n->mName.C_Str());
        n->mNumMeshes = 1;
        n->mMeshes = new unsigned[1]{static_cast<unsigned>(meshes.size())};
        meshes.push_back(m);
        (skinned ? mesh_nodes : kids[b]).push_back(n);
      }
    top_kids.insert(top_kids.end(), mesh_nodes.begin(), mesh_nodes.end());
  }
  if (first_skinned < 0) {
    // The placeholder: one small triangle at the first root, all of it bound to that root.
    double extent = 0.0;
    for (size_t b = 0; b < nb; ++b) extent = std::max(extent, (rest_world[b].col(3) - rest_world[0].col(3)).norm());
    const double e = std::max(1e-6, 0.01 * extent);
    const Eigen::Vector3d p = rest_world[0].block<3, 1>(0, 3);
    SourceMesh tri;
    tri.name = kFbxPlaceholderMesh;
    tri.positions = {p.cast<float>(), (p + Eigen::Vector3d(e, 0, 0)).cast<float>(), (p + Eigen::Vector3d(0, 0, e)).cast<float>()};
    tri.indices = {0, 1, 2};
    aiMesh* m = meshOf(tri, Eigen::Matrix3d::Identity(), 1.0, static_cast<unsigned>(materials.size()));
    setBones(m, {boneOf(name[0], rest_world[0].inverse(), {aiVertexWeight(0, 1), aiVertexWeight(1, 1), aiVertexWeight(2, 1)})});
    in_skin[0] = 1;
    first_skinned = static_cast<int>(meshes.size());
    auto* n = new aiNode(kFbxPlaceholderMesh);
    n->mNumMeshes = 1;
    n->mMeshes = new unsigned[1]{static_cast<unsigned>(meshes.size())};
    meshes.push_back(m);
    top_kids.push_back(n);
  }
  {
    // Every other bone joins the first skin without weights, so it is written as a LimbNode.
    aiMesh* m = meshes[first_skinned];
    std::vector<aiBone*> bones(m->mBones, m->mBones + m->mNumBones);
    for (size_t b = 0; b < nb; ++b)
      if (!in_skin[b]) bones.push_back(boneOf(name[b], rest_world[b].inverse(), {}));
    delete[] m->mBones;
    m->mBones = nullptr;
    setBones(m, bones);
  }
  {
    auto* mat = new aiMaterial();
    const aiString name("poise_default");
    mat->AddProperty(&name, AI_MATKEY_NAME);
    materials.push_back(mat);
  }
  for (size_t b = 0; b < nb; ++b) setChildren(node[b], kids[b]);
  setChildren(s->mRootNode, top_kids);

  s->mNumMeshes = static_cast<unsigned>(meshes.size());
  s->mMeshes = newArray<aiMesh*>(meshes.size());
  std::copy(meshes.begin(), meshes.end(), s->mMeshes);
  s->mNumMaterials = static_cast<unsigned>(materials.size());
  s->mMaterials = newArray<aiMaterial*>(materials.size());
  std::copy(materials.begin(), materials.end(), s->mMaterials);
  s->mNumTextures = static_cast<unsigned>(textures.size());
  s->mTextures = newArray<aiTexture*>(textures.size());
  std::copy(textures.begin(), textures.end(), s->mTextures);

  // One animation: every bone keyed at every frame (no key reduction).
  auto* anim = new aiAnimation();
  anim->mName = aiName(w.animation_name);
  // Key times in seconds at one tick per second: assimp 5.2.5's exporter takes a key's time
  // as seconds whatever mTicksPerSecond says.
  anim->mTicksPerSecond = 1.0;
  anim->mDuration = (w.frames - 1) * w.dt;
  anim->mNumChannels = static_cast<unsigned>(nb);
  anim->mChannels = new aiNodeAnim*[nb];
  for (size_t b = 0; b < nb; ++b) {
    auto* ch = new aiNodeAnim();
    ch->mNodeName = aiName(name[b]);
    ch->mNumPositionKeys = ch->mNumRotationKeys = ch->mNumScalingKeys = static_cast<unsigned>(w.frames);
    ch->mPositionKeys = new aiVectorKey[w.frames];
    ch->mRotationKeys = new aiQuatKey[w.frames];
    ch->mScalingKeys = new aiVectorKey[w.frames];
    for (int f = 0; f < w.frames; ++f) {
      const BoneTransform l = onRoot(locals[f * nb + b], static_cast<int>(b));
      const Eigen::Quaterniond q = l.rotation.normalized();
      ch->mPositionKeys[f] = aiVectorKey(f * w.dt, aiVector3D(l.translation.x(), l.translation.y(), l.translation.z()));
      ch->mRotationKeys[f] = aiQuatKey(f * w.dt, aiQuaternion(q.w(), q.x(), q.y(), q.z()));
      ch->mScalingKeys[f] = aiVectorKey(f * w.dt, aiVector3D(l.scale.x(), l.scale.y(), l.scale.z()));
    }
    anim->mChannels[b] = ch;
  }
  s->mNumAnimations = 1;
  s->mAnimations = new aiAnimation*[1]{anim};

  const double fps = 1.0 / w.dt;
  s->mMetaData = aiMetadata::Alloc(5);
  s->mMetaData->Set(0, "UnitScaleFactor", 100.0 * unit);
  s->mMetaData->Set(1, "OriginalUnitScaleFactor", 100.0 * unit);
  s->mMetaData->Set(2, "TimeMode", static_cast<int32_t>(timeMode(fps)));
  s->mMetaData->Set(3, "CustomFrameRate", fps);
  s->mMetaData->Set(4, "FrameRate", fps);

  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(s.get(), "fbx");
  if (!blob || !blob->data)
    throw Error(ErrorCode::IoFailed, std::string("fbx export: assimp's exporter failed: ") + exporter.GetErrorString());
  return FbxRecords(std::string(static_cast<const char*>(blob->data), blob->size), (w.frames - 1) * w.dt).rewrite();
}

}  // namespace poise
