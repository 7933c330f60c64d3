// The user's animation as imported: their skeleton, its rest pose, and the local transform
// of every bone at every frame, sampled at a fixed rate. Kept in the file's own units and
// axes so the cleaned result can be written back onto the same skeleton; `to_rig_space`
// takes file space to the rig's (metres, Y up).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

namespace poise {

struct BoneTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();

  Eigen::Affine3d matrix() const;
  // The inverse of matrix(): translation, rotation and scale of an affine transform.
  static BoneTransform fromMatrix(const Eigen::Affine3d& m);
};

struct SourceBone {
  std::string name;
  int parent = -1;         // index into SourceSkeleton::bones; parents come first
  BoneTransform rest;      // local rest transform
};

struct SourceSkeleton {
  std::vector<SourceBone> bones;
  int find(std::string_view name) const;  // -1 when absent
  std::vector<int> children(int bone) const;
};

struct SourceClip {
  std::string source_path;
  std::string animation_name;
  SourceSkeleton skeleton;
  double rate = 60.0;                 // frames per second of `local`
  int frames = 0;
  std::vector<BoneTransform> local;   // frames x bones, row-major by frame
  // File space to rig space: uniform unit scale and a rotation to Y up. The translation part
  // is always zero; ground calibration happens in the retarget.
  Eigen::Affine3d to_rig_space = Eigen::Affine3d::Identity();
  double unit_scale = 1.0;            // metres per file unit (part of to_rig_space)
  std::string unit_name;              // how the unit was chosen ("cm", "cmu", "m", ...)
  // Metres per unit as the file declares it (glTF: 1, FBX: UnitScaleFactor); 0 when the
  // format has none (BVH) and the height decides.
  double declared_unit = 0.0;
  std::string declared_unit_name;

  const BoneTransform& at(int frame, int bone) const {
    return local[static_cast<size_t>(frame) * skeleton.bones.size() + bone];
  }
  // World transforms of all bones in rig space, at a frame or in the rest pose.
  std::vector<Eigen::Affine3d> worldAt(int frame) const;
  std::vector<Eigen::Affine3d> restWorld() const;
};

}  // namespace poise
