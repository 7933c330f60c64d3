// The only place that includes assimp. Reads a scene, takes its node tree as the skeleton and
// samples one animation at a fixed rate.
#include <assimp/Importer.hpp>
#include <assimp/anim.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unordered_map>

#include "poise/error.hpp"
#include "poise/importers/import.hpp"

namespace poise {

namespace {

Eigen::Vector3d toEigen(const aiVector3D& v) { return Eigen::Vector3d(v.x, v.y, v.z); }
Eigen::Quaterniond toEigen(const aiQuaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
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

// Parents before children, depth first.
void collectNodes(const aiNode* node, int parent, SourceSkeleton& skeleton) {
  SourceBone bone;
  bone.name = node->mName.C_Str();
  bone.parent = parent;
  bone.rest = decompose(node->mTransformation);
  skeleton.bones.push_back(bone);
  const int index = static_cast<int>(skeleton.bones.size()) - 1;
  for (unsigned i = 0; i < node->mNumChildren; ++i) collectNodes(node->mChildren[i], index, skeleton);
}

// Index of the last key with time <= t (0 when t is before the first).
template <class Key>
unsigned keyBefore(const Key* keys, unsigned n, double t) {
  const Key* it = std::upper_bound(keys, keys + n, t, [](double v, const Key& k) { return v < k.mTime; });
  return it == keys ? 0u : static_cast<unsigned>(it - keys - 1);
}

template <class Key>
double weight(const Key* keys, unsigned n, unsigned i, double t) {
  if (i + 1 >= n) return 0.0;
  const double span = keys[i + 1].mTime - keys[i].mTime;
  return span > 0.0 ? std::clamp((t - keys[i].mTime) / span, 0.0, 1.0) : 0.0;
}

Eigen::Vector3d sampleVector(const aiVectorKey* keys, unsigned n, double t, const Eigen::Vector3d& fallback) {
  if (n == 0) return fallback;
  const unsigned i = keyBefore(keys, n, t);
  const double w = weight(keys, n, i, t);
  const Eigen::Vector3d a = toEigen(keys[i].mValue);
  return w > 0.0 ? Eigen::Vector3d((1.0 - w) * a + w * toEigen(keys[i + 1].mValue)) : a;
}

Eigen::Quaterniond sampleRotation(const aiQuatKey* keys, unsigned n, double t, const Eigen::Quaterniond& fallback) {
  if (n == 0) return fallback;
  const unsigned i = keyBefore(keys, n, t);
  const double w = weight(keys, n, i, t);
  const Eigen::Quaterniond a = toEigen(keys[i].mValue);
  return w > 0.0 ? a.slerp(w, toEigen(keys[i + 1].mValue)).normalized() : a;
}

// assimp stores a BVH "Frame Time: .0083333" as 120.0005 ticks per second; snapping such
// rounding to the intended integer rate keeps sampled frames on the file's own frames.
double snappedTicksPerSecond(double tps) {
  if (tps <= 0.0) return 25.0;  // assimp's documented default when a file gives none
  const double r = std::round(tps);
  return (r > 0.0 && std::abs(tps - r) < 1e-4 * r) ? r : tps;
}

const aiAnimation* chooseAnimation(const aiScene* scene, const ImportOptions& o) {
  if (!scene->HasAnimations()) throw Error(ErrorCode::NoAnimation, "the file holds no animation");
  if (!o.animation_name.empty()) {
    for (unsigned i = 0; i < scene->mNumAnimations; ++i)
      if (o.animation_name == scene->mAnimations[i]->mName.C_Str()) return scene->mAnimations[i];
    throw Error(ErrorCode::NoAnimation, "no animation named '" + o.animation_name + "'");
  }
  if (o.animation_index < 0 || o.animation_index >= static_cast<int>(scene->mNumAnimations))
    throw Error(ErrorCode::NoAnimation, "animation index " + std::to_string(o.animation_index) +
                                            " out of range (the file has " +
                                            std::to_string(scene->mNumAnimations) + ")");
  return scene->mAnimations[o.animation_index];
}

SourceClip clipFromScene(const aiScene* scene, const ImportOptions& o) {
  if (!(o.sample_rate > 0.0) || !std::isfinite(o.sample_rate) || o.sample_rate > 1000.0)
    throw Error(ErrorCode::InvalidArgument, "sample rate must be in (0, 1000] frames per second");
  if (!scene->mRootNode) throw Error(ErrorCode::ImportFailed, "the file has no node hierarchy");
  const aiAnimation* anim = chooseAnimation(scene, o);

  SourceClip clip;
  clip.animation_name = anim->mName.C_Str();
  collectNodes(scene->mRootNode, -1, clip.skeleton);
  clip.rate = o.sample_rate;

  const double tps = snappedTicksPerSecond(anim->mTicksPerSecond);
  const double duration = anim->mDuration / tps;
  if (!std::isfinite(duration) || duration < 0.0 || duration > 3600.0)
    throw Error(ErrorCode::ImportFailed, "the animation's duration is not usable");
  clip.frames = 1 + static_cast<int>(std::floor(duration * o.sample_rate + 1e-6));

  std::unordered_map<std::string, const aiNodeAnim*> channels;
  for (unsigned c = 0; c < anim->mNumChannels; ++c)
    channels[anim->mChannels[c]->mNodeName.C_Str()] = anim->mChannels[c];

  const size_t nb = clip.skeleton.bones.size();
  clip.local.resize(static_cast<size_t>(clip.frames) * nb);
  for (size_t b = 0; b < nb; ++b) {
    const SourceBone& bone = clip.skeleton.bones[b];
    auto it = channels.find(bone.name);
    const aiNodeAnim* ch = it == channels.end() ? nullptr : it->second;
    for (int f = 0; f < clip.frames; ++f) {
      BoneTransform& out = clip.local[f * nb + b];
      if (!ch) {
        out = bone.rest;
        continue;
      }
      const double ticks = (f / o.sample_rate) * tps;
      out.translation = sampleVector(ch->mPositionKeys, ch->mNumPositionKeys, ticks, bone.rest.translation);
      out.rotation = sampleRotation(ch->mRotationKeys, ch->mNumRotationKeys, ticks, bone.rest.rotation);
      out.scale = sampleVector(ch->mScalingKeys, ch->mNumScalingKeys, ticks, bone.rest.scale);
      if (!out.translation.allFinite() || !out.rotation.coeffs().allFinite() || !out.scale.allFinite())
        throw Error(ErrorCode::ImportFailed, "bone '" + bone.name + "' has non-finite keys");
    }
  }
  return clip;
}

void configure(Assimp::Importer& importer) {
  // Removes most of assimp's $AssimpFbx$ pivot helper nodes (ENVIRONMENT.md).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
}

}  // namespace

SourceClip importClip(const std::string& path, const ImportOptions& options) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec))
    throw Error(ErrorCode::FileNotFound, "cannot open '" + path + "': no such file");
  Assimp::Importer importer;
  configure(importer);
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene)
    throw Error(ErrorCode::ImportFailed, "cannot read '" + path + "': " + importer.GetErrorString());
  SourceClip clip = clipFromScene(scene, options);
  clip.source_path = path;
  return clip;
}

SourceClip importClipFromMemory(const void* data, size_t size, const std::string& hint,
                                const ImportOptions& options) {
  if (!data || size == 0) throw Error(ErrorCode::InvalidArgument, "empty buffer");
  Assimp::Importer importer;
  configure(importer);
  const aiScene* scene = importer.ReadFileFromMemory(data, size, 0, hint.c_str());
  if (!scene)
    throw Error(ErrorCode::ImportFailed, std::string("cannot read the buffer: ") + importer.GetErrorString());
  SourceClip clip = clipFromScene(scene, options);
  clip.source_path = "<memory>";
  return clip;
}

}  // namespace poise
