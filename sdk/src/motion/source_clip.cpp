#include "poise/source_clip.hpp"

namespace poise {

Eigen::Affine3d BoneTransform::matrix() const {
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.translate(translation);
  m.rotate(rotation.normalized());
  m.scale(scale);
  return m;
}

BoneTransform BoneTransform::fromMatrix(const Eigen::Affine3d& m) {
  BoneTransform b;
  b.translation = m.translation();
  Eigen::Matrix3d rot, scale;
  m.computeRotationScaling(&rot, &scale);
  b.rotation = Eigen::Quaterniond(rot).normalized();
  b.scale = scale.diagonal();
  return b;
}

int SourceSkeleton::find(std::string_view name) const {
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> SourceSkeleton::children(int bone) const {
  std::vector<int> out;
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].parent == bone) out.push_back(static_cast<int>(i));
  return out;
}

namespace {
template <class LocalOf>
std::vector<Eigen::Affine3d> compose(const SourceClip& clip, LocalOf local) {
  const auto& bones = clip.skeleton.bones;
  std::vector<Eigen::Affine3d> world(bones.size());
  for (size_t i = 0; i < bones.size(); ++i) {
    const Eigen::Affine3d m = local(i).matrix();
    world[i] = bones[i].parent < 0 ? clip.to_rig_space * m : world[bones[i].parent] * m;
  }
  return world;
}
}  // namespace

std::vector<Eigen::Affine3d> SourceClip::worldAt(int frame) const {
  return compose(*this, [&](size_t i) -> const BoneTransform& { return at(frame, static_cast<int>(i)); });
}

std::vector<Eigen::Affine3d> SourceClip::restWorld() const {
  return compose(*this, [&](size_t i) -> const BoneTransform& { return skeleton.bones[i].rest; });
}

}  // namespace poise
