// Export by extension: the output's name picks the writer; every writer goes through
// writeOutputFile.
#include "poise/importers/motion_export.hpp"

#include <cctype>

#include "poise/error.hpp"
#include "poise/importers/bvh_export.hpp"
#include "poise/importers/fbx_export.hpp"

namespace poise {

WrittenMotion writtenMotion(const SourceClip& clip, const RetargetResult& retarget, const LinkTrajectory& motion,
                            int first_clip_frame, double ground_shift, const std::string& animation_name) {
  WrittenMotion w;
  w.skeleton = clip.skeleton;
  w.locals = sourcePoseFromRig(clip, retarget, motion, first_clip_frame, ground_shift);
  w.frames = motion.frames();
  w.dt = motion.dt();
  w.top.rotation = Eigen::Quaterniond(clip.to_rig_space.rotation()).normalized();
  w.top.scale = Eigen::Vector3d::Constant(clip.unit_scale);
  w.animation_name = animation_name;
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

void exportMotion(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                  const RetargetResult& retarget, const LinkTrajectory& motion, int first_clip_frame,
                  const GltfExportOptions& options, const InputFiles& inputs) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "export: the output path is empty");
  InputFiles guarded = inputs;
  guarded.add(clip.source_path);
  guarded.refuse(path, "the export");
  const MotionFormat format = motionFormatOf(path);
  if (format == MotionFormat::Glb) {
    exportGltf(path, scene, clip, retarget, motion, first_clip_frame, options, inputs);
    return;
  }
  const WrittenMotion w =
      writtenMotion(clip, retarget, motion, first_clip_frame, options.ground_shift, options.animation_name);
  if (format == MotionFormat::Bvh) {
    writeOutputFile(path, bvhText(w), guarded, "the BVH export");
  } else {
    FbxExportOptions o;
    o.include_meshes = options.include_meshes;
    writeOutputFile(path, fbxBinary(options.include_meshes ? scene : nullptr, w, o), guarded, "the FBX export");
  }
}

}  // namespace poise
