// The skeleton an exporter writes, made from the source skeleton and its per-frame local
// transforms by one stage every writer shares (glTF now; FBX and BVH can call the same):
// units baked into the joints or kept on a scaled parent, and the root motion on the hips, on
// a new ground-level root bone, or removed (in place). Writers then only serialize.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "poise/source_clip.hpp"

namespace poise {

enum class RootMotion {
  Hips,      // as the source: the travel stays on the hips (or whatever the source's root is)
  RootBone,  // a new root bone "root" on the floor under the hips carries the travel and heading
  InPlace,   // the straight-line horizontal travel of the hips removed (see exportSkeleton)
};

// "hips", "root-bone", "in-place"; false for anything else.
bool parseRootMotion(const std::string& text, RootMotion& out);
const char* rootMotionName(RootMotion mode);

struct ExportSkeletonOptions {
  // false (default): joint translations in metres, Y up, no scaled parent (`top` is the
  // identity; the up rotation sits on the root bones). true: the joints stay in the source's
  // units under a parent `top` carrying the unit scale and the up rotation.
  bool keep_units = false;
  RootMotion root_motion = RootMotion::Hips;
  int hips_bone = -1;          // source bone whose ground projection the root follows; -1: guessed
  double floor_height = 0.0;   // the floor's height (metres, Y up) in the source's coordinates
  double heading_smoothing_s = 0.5;  // window of the centred average over the hips' yaw (root-bone)
};

struct ExportSkeleton {
  // The written bones, parents first. With RootMotion::RootBone, bone 0 is the new root and
  // every source bone sits one index later; `written_of_source` says where each went.
  SourceSkeleton skeleton;
  std::vector<int> written_of_source;  // per source bone
  std::vector<int> source_of_written;  // per written bone; -1 for the added root
  int frames = 0;
  std::vector<BoneTransform> locals;   // frames x written bones, row-major by frame
  // A parent node over the root bones: identity unless keep_units (then the unit scale and the
  // up rotation). Writers omit it when it is the identity and there is a single root.
  BoneTransform top;
  bool top_is_identity = true;
  // Meshes bound to the source skeleton: multiply vertex positions and the translations of
  // their inverse bind matrices by this (the unit scale when baked, 1 with keep_units).
  double mesh_scale = 1.0;
  // In place: the horizontal offset (metres, Y up) taken off the hips at each frame; else empty.
  std::vector<Eigen::Vector3d> removed_travel;

  // World transforms of every written bone with `top` applied, as an importer computes them
  // from the nodes, at a frame or at rest: positions in metres, Y up, whatever the mode (the
  // inverse of a rest world is a joint's inverse bind matrix).
  std::vector<Eigen::Affine3d> worldAt(int frame) const;
  std::vector<Eigen::Affine3d> restWorld() const;
};

// `locals` is frames x skeleton.bones (the source's file space, as SourceClip::local);
// `to_rig_space` and `unit_scale` as in SourceClip; `dt` the frame step in seconds. Throws
// Error(InvalidArgument) when the sizes do not match.
//
// RootBone: the root's translation is the hips' world position projected onto the floor, its
// rotation the hips' heading (their yaw about the up axis relative to the rest pose, averaged
// over heading_smoothing_s so a gait's pelvis sway does not rock it): the translation and yaw
// Unreal's root motion extraction takes off the root bone. The source's roots become its
// children, so every bone keeps its world transform.
// InPlace: the hips' horizontal travel along the straight line from their first frame's floor
// projection to their last frame's, in proportion to time, is taken off the roots; sway, bob
// and turns stay, and first and last frames sit over the same spot so a cycle loops in place.
ExportSkeleton exportSkeleton(const SourceSkeleton& skeleton, const std::vector<BoneTransform>& locals,
                              int frames, double dt, const Eigen::Affine3d& to_rig_space, double unit_scale,
                              const ExportSkeletonOptions& options = {});

// The same for a clip's own skeleton and scale.
ExportSkeleton exportSkeleton(const SourceClip& clip, const std::vector<BoneTransform>& locals, int frames,
                              double dt, const ExportSkeletonOptions& options = {});

}  // namespace poise
