// Writing motion back onto the SOURCE skeleton as glTF 2.0 binary (.glb), with our own small
// writer (JSON + one binary buffer). The motion is any per-frame link-pose trajectory of the
// rig (the retargeted reference now, the cleaned result later): mapped bones follow their
// links, the root follows the pelvis, every other bone keeps its source animation relative
// to its parent. Skinned and rigid meshes of the source are written back with their
// materials and embedded textures so the file plays as the same character.
#pragma once
#include <string>
#include <vector>

#include "poise/importers/export_skeleton.hpp"
#include "poise/importers/range_blend.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/importers/source_scene.hpp"
#include "poise/motion.hpp"
#include "poise/output_file.hpp"
#include "poise/source_clip.hpp"

namespace poise {

// Local transforms (frames x bones, row-major by frame) that put the source skeleton in the
// poses of `motion`. Motion frame t pairs with clip frame first_clip_frame + t for the
// bones no link drives (clamped to the clip). `ground_shift` is how far the motion's heights
// sit above the reference's (a cleanup that puts its range's own lowest corner on the
// ground): it is taken out with the retarget's ground offset, so the file keeps the
// source's coordinates.
std::vector<BoneTransform> sourcePoseFromRig(const SourceClip& clip, const RetargetResult& retarget,
                                             const LinkTrajectory& motion, int first_clip_frame = 0,
                                             double ground_shift = 0.0);

struct GltfExportOptions {
  std::string animation_name = "poise";
  bool include_meshes = true;  // when the scene has them
  double ground_shift = 0.0;   // as for sourcePoseFromRig
  // Units and root motion (export_skeleton.hpp). exportGltf fills in the hips bone and the
  // floor from the retarget (skeletonOptionsFor); callers of gltfBinary fill them themselves.
  ExportSkeletonOptions skeleton;
  // Since 0.3: frames per second of the written animation; 0 = the motion's own. Another
  // rate resamples (exportAnimation).
  double frame_rate = 0.0;
  // The scene's animation the clip was sampled from: its morph weights are written and its
  // keys resample the bones no link drives. -1: none (no morph weights).
  int animation_index = -1;
  // The whole clip with the motion's frames in place and its seams blended
  // (wholeClipWithRange), rather than the motion's frames alone from time 0.
  bool whole_clip = false;
  int seam_blend_frames = kSeamBlendFrames;
};

// Morph weights of the meshes one weight channel drives, per exported frame.
struct MorphTrack {
  std::vector<int> meshes;     // indices into SourceScene::meshes
  int targets = 0;
  std::vector<float> weights;  // frames x targets
};

// One animation of a .glb: local transforms of every source bone per frame, and the morph
// weights of the meshes that have them. Several make a file with several animations.
struct ExportAnimation {
  std::string name;
  std::vector<BoneTransform> locals;  // frames x bones
  int frames = 0;
  double dt = 0.0;
  std::vector<MorphTrack> morphs;
};

// One rig motion of one clip, to be written onto the clip's source skeleton.
struct ExportMotion {
  const SourceClip* clip = nullptr;
  const RetargetResult* retarget = nullptr;
  const LinkTrajectory* motion = nullptr;  // null: the retarget's reference
  int first_clip_frame = 0;                // as for sourcePoseFromRig
  double ground_shift = 0.0;
  int animation_index = -1;                // as GltfExportOptions::animation_index
  std::string name;
  // A range's motion written in its whole clip (wholeClipWithRange at the export's rate),
  // rather than the range's frames alone from time 0.
  bool whole_clip = false;
  int seam_blend_frames = kSeamBlendFrames;
};

// The animation of `m` sampled at `rate` frames per second (0: the motion's own rate). At
// another rate than the clip's, the source animation is sampled again at that rate from
// `scene`: the reference is retargeted again from it, so an export at the source's own rate
// gives back the source's keys; any other motion is resampled in time (positions linear,
// orientations slerp) and the bones no link drives keep their source animation at the new
// rate. Motion frame 0 sits at time first_clip_frame / clip.rate of the clip. Morph weights
// are sampled from the animation's weight channels at the same times. Throws InvalidArgument
// (a rate outside (0, 1000], an empty motion), NotHumanoid (a map that does not fit).
ExportAnimation exportAnimation(const SourceScene* scene, const ExportMotion& m, double rate);

// The .glb bytes. `scene` may be null (no meshes then). The file is in metres, Y up: by
// default the joints carry metres themselves; with options.skeleton.keep_units a root node
// "poise_units" carries the clip's unit scale and up rotation over the source's tree. Every
// file has a skin over the skeleton's joints: the source meshes' own skins, or, when no
// skinned mesh is written, one mesh-less skin over every bone with inverse bind matrices
// from the rest pose, so that importers (Blender, three.js, engines) build an armature.
std::string gltfBinary(const SourceScene* scene, const SourceClip& clip, const std::vector<BoneTransform>& locals,
                       int frames, double dt, const GltfExportOptions& options = {});

// Since 0.3: a file with several animations (each its own locals, rate and morph weights) on
// the one skeleton of `clip`, in the order given. Throws InvalidArgument when there is none
// or one does not match the skeleton.
std::string gltfBinary(const SourceScene* scene, const SourceClip& clip, const std::vector<ExportAnimation>& animations,
                       const GltfExportOptions& options = {});

// Throws Error(InvalidArgument) unless `path` ends in ".glb" (any case): these exporters write
// glTF binary only, and a file named .fbx, .bvh or .gltf holding it would be taken for that
// format by the next tool (exportMotion, motion_export.hpp, picks the writer by extension).
void requireGlbPath(const std::string& path);

// The rig itself (a node and a box per link, at the link COMs) moving along `motion`, for
// debugging a mapping.
std::string rigGltfBinary(const Rig& rig, const LinkTrajectory& motion, const std::string& animation_name = "rig");
// The same written to `path` by writeOutputFile, which refuses any of `inputs`.
void exportRigGltf(const std::string& path, const InputFiles& inputs, const Rig& rig, const LinkTrajectory& motion);

// gltfBinary of sourcePoseFromRig (in its whole clip with options.whole_clip), written to `path` by writeOutputFile. Throws
// Error(IoFailed) when `path` is the clip's own source file or another of `inputs`, or cannot
// be written; InvalidArgument on an empty motion or a path not ending in .glb.
void exportGltf(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                const RetargetResult& retarget, const LinkTrajectory& motion, int first_clip_frame = 0,
                const GltfExportOptions& options = {}, const InputFiles& inputs = {});

// The multi-animation gltfBinary written to `path` as exportGltf writes (the clip's source
// file is refused as the output, as are `inputs`).
void exportGltfAnimations(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                          const std::vector<ExportAnimation>& animations, const GltfExportOptions& options = {},
                          const InputFiles& inputs = {});

// The ExportMotion of `motion` (the retarget's reference or a result of `clip`) with the
// frame, ground, animation and whole-clip settings of `options`.
ExportMotion exportMotionFor(const SourceClip& clip, const RetargetResult& retarget, const LinkTrajectory& motion,
                             int first_clip_frame, const GltfExportOptions& options);

// `options` with the hips bone (when not given) and the floor height of `clip`'s retarget, as
// the root-motion modes need them.
ExportSkeletonOptions skeletonOptionsFor(const SourceClip& clip, const RetargetResult& retarget,
                                         ExportSkeletonOptions options = {});

}  // namespace poise
