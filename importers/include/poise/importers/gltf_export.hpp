// Writing motion back onto the SOURCE skeleton as glTF 2.0 binary (.glb), with our own small
// writer (JSON + one binary buffer). The motion is any per-frame link-pose trajectory of the
// rig (the retargeted reference now, the cleaned result later): mapped bones follow their
// links, the root follows the pelvis, every other bone keeps its source animation relative
// to its parent. Skinned and rigid meshes of the source are written back with their
// materials and embedded textures so the file plays as the same character.
#pragma once
#include <string>
#include <vector>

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
};

// The .glb bytes. `scene` may be null (no meshes then). The file is in metres, Y up: a root
// node "poise_units" carries the clip's unit scale and up rotation over the source's tree.
std::string gltfBinary(const SourceScene* scene, const SourceClip& clip, const std::vector<BoneTransform>& locals,
                       int frames, double dt, const GltfExportOptions& options = {});

// Throws Error(InvalidArgument) unless `path` ends in ".glb" (any case): these exporters write
// glTF binary only, and a file named .fbx, .bvh or .gltf holding it would be taken for that
// format by the next tool (exportMotion, motion_export.hpp, picks the writer by extension).
void requireGlbPath(const std::string& path);

// The rig itself (a node and a box per link, at the link COMs) moving along `motion`, for
// debugging a mapping.
std::string rigGltfBinary(const Rig& rig, const LinkTrajectory& motion, const std::string& animation_name = "rig");
// The same written to `path` by writeOutputFile, which refuses any of `inputs`.
void exportRigGltf(const std::string& path, const InputFiles& inputs, const Rig& rig, const LinkTrajectory& motion);

// gltfBinary of sourcePoseFromRig, written to `path` by writeOutputFile. Throws
// Error(IoFailed) when `path` is the clip's own source file or another of `inputs`, or cannot
// be written; InvalidArgument on an empty motion or a path not ending in .glb.
void exportGltf(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                const RetargetResult& retarget, const LinkTrajectory& motion, int first_clip_frame = 0,
                const GltfExportOptions& options = {}, const InputFiles& inputs = {});

}  // namespace poise
