// Export by the output's extension: .glb (gltf_export.hpp), .fbx (fbx_export.hpp, through
// assimp's exporter) or .bvh (bvh_export.hpp, our own text writer). Every writer serializes
// the same thing, a WrittenMotion: a skeleton, its local transforms at every frame and the
// parent transform over its roots (units and up axis), so one stage in front of them (units
// baked or kept, root motion) serves all three.
#pragma once
#include <string>
#include <vector>

#include "poise/importers/gltf_export.hpp"
#include "poise/source_clip.hpp"

namespace poise {

struct WrittenMotion {
  SourceSkeleton skeleton;            // parents first
  std::vector<BoneTransform> locals;  // frames x bones, row-major by frame
  int frames = 0;
  double dt = 0.0;                    // seconds per frame
  BoneTransform top;                  // over the root bones; identity: none
  std::string animation_name = "poise";
};

// The source skeleton in the poses of `motion` (sourcePoseFromRig) under the clip's units and
// up rotation: what exportGltf writes, for the other writers.
WrittenMotion writtenMotion(const SourceClip& clip, const RetargetResult& retarget, const LinkTrajectory& motion,
                            int first_clip_frame = 0, double ground_shift = 0.0,
                            const std::string& animation_name = "poise");

enum class MotionFormat { Glb, Fbx, Bvh };

// The format an output path names by its extension, in any case: .glb, .fbx or .bvh. Throws
// Error(InvalidArgument) naming the supported extensions for anything else (.gltf, none, ...):
// a file must never hold another format than its name says.
MotionFormat motionFormatOf(const std::string& path);
const char* motionFormatName(MotionFormat format);  // "glTF binary", "FBX", "BVH"

// The motion on the source skeleton written to `path` in the format its extension names,
// through writeOutputFile (atomic, never over the clip's source or another of `inputs`).
// Throws InvalidArgument (empty motion, unsupported extension: nothing written), IoFailed.
void exportMotion(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                  const RetargetResult& retarget, const LinkTrajectory& motion, int first_clip_frame = 0,
                  const GltfExportOptions& options = {}, const InputFiles& inputs = {});

}  // namespace poise
