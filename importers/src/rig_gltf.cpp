// The rig's own motion as glTF, for debugging a mapping: one node per link at its COM, each
// carrying a box of its collision shape (capsules drawn as their bounding box), animated with
// the link poses. Metres, Y up, rig coordinates.
#include <filesystem>

#include "poise/error.hpp"
#include "poise/json_writer.hpp"
#include "poise/importers/gltf_export.hpp"

namespace poise {

namespace {

// A box with flat normals: 6 faces x 4 corners.
SourceMesh boxMesh(const Shape& shape) {
  SourceMesh m;
  m.name = "shape";
  m.material = 0;
  const Eigen::Vector3d half = shape.kind == Shape::Kind::Box
                                   ? Eigen::Vector3d(0.5 * shape.size)
                                   : Eigen::Vector3d(0.5 * shape.size.x(), shape.size.y(), shape.size.y());
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint32_t base = static_cast<uint32_t>(m.positions.size());
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        p[axis] = sign * half[axis];
        p[u] = ((k == 1 || k == 2) ? 1 : -1) * half[u];
        p[v] = (k >= 2 ? 1 : -1) * half[v];
        m.positions.push_back((shape.orientation * p).cast<float>());
        m.normals.push_back((shape.orientation * n).cast<float>());
      }
      // Counter-clockwise seen from outside.
      if (sign > 0) m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
  return m;
}

}  // namespace

std::string rigGltfBinary(const Rig& rig, const LinkTrajectory& motion, const std::string& animation_name) {
  if (motion.frames() < 1) throw Error(ErrorCode::InvalidArgument, "rig export: the motion has no frames");
  SourceScene scene;
  SourceClip clip;
  clip.frames = motion.frames();
  clip.rate = 1.0 / motion.dt();
  for (int l = 0; l < kLinkCount; ++l) {
    SourceBone b;
    b.name = linkName(l);
    b.parent = rig.links[l].parent;
    b.rest.translation = rig.links[l].rest_com - (b.parent >= 0 ? rig.links[b.parent].rest_com : Eigen::Vector3d::Zero());
    clip.skeleton.bones.push_back(b);
    scene.meshes.push_back(boxMesh(rig.links[l].shape));
    scene.bone_meshes.push_back({l});
  }
  SourceMaterial grey;
  grey.name = "rig";
  grey.base_color = Eigen::Vector4d(0.6, 0.6, 0.65, 1.0);
  grey.roughness = 0.8;
  scene.materials.push_back(grey);
  scene.skeleton = clip.skeleton;
  std::vector<BoneTransform> locals(static_cast<size_t>(clip.frames) * kLinkCount);
  for (int t = 0; t < clip.frames; ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& p = motion.pose(t, l);
      BoneTransform& out = locals[static_cast<size_t>(t) * kLinkCount + l];
      const int parent = rig.links[l].parent;
      if (parent < 0) {
        out.translation = p.p;
        out.rotation = p.q.normalized();
      } else {
        const LinkPose& pp = motion.pose(t, parent);
        out.rotation = (pp.q.conjugate() * p.q).normalized();
        out.translation = pp.q.conjugate() * (p.p - pp.p);
      }
    }
  GltfExportOptions o;
  o.animation_name = animation_name;
  return gltfBinary(&scene, clip, locals, clip.frames, motion.dt(), o);
}

void exportRigGltf(const std::string& path, const InputFiles& inputs, const Rig& rig, const LinkTrajectory& motion) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "gltf export: the output path is empty");
  inputs.refuse(path, "the rig export");
  requireGlbPath(path);
  writeOutputFile(path, rigGltfBinary(rig, motion), inputs, "the rig export");
}

}  // namespace poise
