// Export by the output's extension: .glb (gltf_export.hpp), .fbx (fbx_export.hpp, through
// assimp's exporter) or .bvh (bvh_export.hpp, our own text writer). All three get the same
// motion: exportAnimation (the export's frame rate, a range in its whole clip) and then the
// export stage exportSkeleton (units baked or kept, root motion); FBX and BVH serialize the
// stage's result, a WrittenMotion.
#pragma once
#include <string>
#include <vector>

#include "poise/importers/gltf_export.hpp"
#include "poise/source_clip.hpp"

namespace poise {

struct WrittenMotion {
  SourceSkeleton skeleton;            // the written bones, parents first (ExportSkeleton::skeleton)
  std::vector<BoneTransform> locals;  // frames x bones, row-major by frame
  int frames = 0;
  double dt = 0.0;                    // seconds per frame
  BoneTransform top;                  // over the root bones; identity: none
  std::string animation_name = "poise";
  // The source meshes' skins name source bones: where each went (empty: the same index).
  std::vector<int> written_of_source;
  // Source mesh vertices are turned by the clip's up rotation and scaled by mesh_scale (the
  // unit scale when baked, 1 with keep_units), as the joints were.
  Eigen::Quaterniond mesh_rotation = Eigen::Quaterniond::Identity();
  double mesh_scale = 1.0;
};

// One export animation of `clip` through the export stage (exportSkeleton with `options`,
// whose hips bone and floor skeletonOptionsFor fills).
WrittenMotion writtenMotion(const SourceClip& clip, const ExportAnimation& animation,
                            const ExportSkeletonOptions& options = {});

enum class MotionFormat { Glb, Fbx, Bvh };

// The format an output path names by its extension, in any case: .glb, .fbx or .bvh. Throws
// Error(InvalidArgument) naming the supported extensions for anything else (.gltf, none, ...):
// a file must never hold another format than its name says.
MotionFormat motionFormatOf(const std::string& path);
const char* motionFormatName(MotionFormat format);  // "glTF binary", "FBX", "BVH"

// The motion on the source skeleton written to `path` in the format its extension names,
// through writeOutputFile (atomic, never over the clip's source or another of `inputs`), as
// exportGltf makes it: at options.frame_rate, in its whole clip with options.whole_clip, with
// options.skeleton's units and root motion (hips bone and floor from the retarget). Throws
// InvalidArgument (empty motion, unsupported extension: nothing written), IoFailed.
void exportMotion(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                  const RetargetResult& retarget, const LinkTrajectory& motion, int first_clip_frame = 0,
                  const GltfExportOptions& options = {}, const InputFiles& inputs = {});

// One animation (exportAnimation's) written to `path` in the format its extension names;
// options.skeleton as skeletonOptionsFor returns it. The path is checked (extension, not an
// input) before anything is made.
void exportAnimationFile(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                         const ExportAnimation& animation, const GltfExportOptions& options = {},
                         const InputFiles& inputs = {});

// Throws InvalidArgument unless `path` names a supported format and is none of the clip's
// source and `inputs` (IoFailed then): the check every export makes before any work.
MotionFormat checkExportPath(const std::string& path, const SourceClip& clip, const InputFiles& inputs);

}  // namespace poise
