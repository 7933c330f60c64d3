// Export by extension: the output's name picks the writer; every writer goes through
// writeOutputFile.
#include "poise/importers/motion_export.hpp"

#include <cctype>

#include "poise/error.hpp"
#include "poise/importers/bvh_export.hpp"
#include "poise/importers/fbx_export.hpp"

namespace poise {

WrittenMotion writtenMotion(const SourceClip& clip, const ExportAnimation& animation,
                            const ExportSkeletonOptions& options) {
  const ExportSkeleton es = exportSkeleton(clip, animation.locals, animation.frames, animation.dt, options);
  WrittenMotion w;
  w.skeleton = es.skeleton;
  w.locals = es.locals;
  w.frames = es.frames;
  w.dt = animation.dt;
  w.top = es.top;
  w.animation_name = animation.name.empty() ? "poise" : animation.name;
  w.written_of_source = es.written_of_source;
  w.mesh_rotation = Eigen::Quaterniond(clip.to_rig_space.rotation()).normalized();
  w.mesh_scale = es.mesh_scale;
  return w;
}

MotionFormat motionFormatOf(const std::string& path) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "export: the output path is empty");
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".glb") return MotionFormat::Glb;
  if (ext == ".fbx") return MotionFormat::Fbx;
  if (ext == ".bvh") return MotionFormat::Bvh;
  throw Error(ErrorCode::InvalidArgument,
              "export: '" + path + "' does not end in .glb, .fbx or .bvh, the formats the export writes (" +
                  (ext.empty() ? std::string("no extension") : "'" + ext + "' is not one of them") + ")");
}

const char* motionFormatName(MotionFormat format) {
  switch (format) {
    case MotionFormat::Fbx: return "FBX";
    case MotionFormat::Bvh: return "BVH";
    case MotionFormat::Glb: break;
  }
  return "glTF binary";
}

MotionFormat checkExportPath(const std::string& path, const SourceClip& clip, const InputFiles& inputs) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "export: the output path is empty");
  InputFiles guarded = inputs;
  guarded.add(clip.source_path);
  guarded.refuse(path, "the export");
  return motionFormatOf(path);
}

void exportMotion(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                  const RetargetResult& retarget, const LinkTrajectory& motion, int first_clip_frame,
                  const GltfExportOptions& options, const InputFiles& inputs) {
  checkExportPath(path, clip, inputs);  // before anything is resampled or retargeted again
  const ExportMotion m = exportMotionFor(clip, retarget, motion, first_clip_frame, options);
  GltfExportOptions o = options;
  o.skeleton = skeletonOptionsFor(clip, retarget, options.skeleton);
  exportAnimationFile(path, scene, clip, exportAnimation(scene, m, options.frame_rate), o, inputs);
}

void exportAnimationFile(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                         const ExportAnimation& animation, const GltfExportOptions& options,
                         const InputFiles& inputs) {
  const MotionFormat format = checkExportPath(path, clip, inputs);
  if (format == MotionFormat::Glb) {
    exportGltfAnimations(path, scene, clip, {animation}, options, inputs);
    return;
  }
  InputFiles guarded = inputs;
  guarded.add(clip.source_path);
  const WrittenMotion w = writtenMotion(clip, animation, options.skeleton);
  if (format == MotionFormat::Bvh) {
    writeOutputFile(path, bvhText(w), guarded, "the BVH export");
  } else {
    FbxExportOptions o;
    o.include_meshes = options.include_meshes;
    writeOutputFile(path, fbxBinary(options.include_meshes ? scene : nullptr, w, o), guarded, "the FBX export");
  }
}

}  // namespace poise
