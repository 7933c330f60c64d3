// A small glTF 2.0 binary writer: nodes for the source tree under a units root, one
// animation sampled at the clip's rate (LINEAR), meshes with skins, materials and embedded
// images. Everything lives in one binary buffer; every bufferView is 4-byte aligned.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "poise/error.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/json_writer.hpp"

namespace poise {

namespace {

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

struct Accessor {
  int view = 0, component = kFloat, count = 0;
  const char* type = "SCALAR";
  bool normalized = false;
  std::vector<double> min, max;  // only where glTF requires them
};

struct View {
  size_t offset = 0, length = 0;
  int target = 0;
};

class Glb {
 public:
  int addView(const void* data, size_t bytes, int target = 0) {
    while (bin_.size() % 4) bin_.push_back(0);
    View v{bin_.size(), bytes, target};
    const auto* p = static_cast<const uint8_t*>(data);
    bin_.insert(bin_.end(), p, p + bytes);
    views_.push_back(v);
    return static_cast<int>(views_.size()) - 1;
  }
  // Floats with `width` components per element; min/max recorded when asked.
  int addFloats(const std::vector<float>& v, int width, const char* type, bool bounds, int target = 0) {
    Accessor a;
    a.view = addView(v.data(), v.size() * sizeof(float), target);
    a.count = static_cast<int>(v.size() / width);
    a.type = type;
    if (bounds && a.count > 0) {
      a.min.assign(width, 1e300);
      a.max.assign(width, -1e300);
      for (int i = 0; i < a.count; ++i)
        for (int c = 0; c < width; ++c) {
          a.min[c] = std::min<double>(a.min[c], v[i * width + c]);
          a.max[c] = std::max<double>(a.max[c], v[i * width + c]);
        }
    }
    accessors_.push_back(a);
    return static_cast<int>(accessors_.size()) - 1;
  }
  template <class T>
  int addInts(const std::vector<T>& v, int component, const char* type, int width, int target) {
    Accessor a;
    a.view = addView(v.data(), v.size() * sizeof(T), target);
    a.component = component;
    a.count = static_cast<int>(v.size() / width);
    a.type = type;
    accessors_.push_back(a);
    return static_cast<int>(accessors_.size()) - 1;
  }

  void writeBuffers(JsonWriter& w) const {
    w.key("buffers").beginArray().beginObject().field("byteLength", static_cast<int>(paddedBin())).endObject().endArray();
    w.key("bufferViews").beginArray();
    for (const View& v : views_) {
      w.beginObject().field("buffer", 0).field("byteOffset", static_cast<int>(v.offset))
          .field("byteLength", static_cast<int>(v.length));
      if (v.target) w.field("target", v.target);
      w.endObject();
    }
    w.endArray();
    if (accessors_.empty()) return;
    w.key("accessors").beginArray();
    for (const Accessor& a : accessors_) {
      w.beginObject().field("bufferView", a.view).field("componentType", a.component).field("count", a.count)
          .field("type", a.type);
      if (a.normalized) w.field("normalized", true);
      if (!a.min.empty()) {
        w.key("min").beginArray();
        for (double x : a.min) w.value(x);
        w.endArray().key("max").beginArray();
        for (double x : a.max) w.value(x);
        w.endArray();
      }
      w.endObject();
    }
    w.endArray();
  }

  std::string pack(std::string json) const {
    while (json.size() % 4) json.push_back(' ');
    std::string bin(bin_.begin(), bin_.end());
    bin.resize(paddedBin(), '\0');
    std::string out;
    auto u32 = [&out](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size()) + (bin.empty() ? 0 : 8 + static_cast<uint32_t>(bin.size()));
    out.append("glTF");
    u32(2);
    u32(total);
    u32(static_cast<uint32_t>(json.size()));
    u32(0x4E4F534Au);
    out += json;
    if (!bin.empty()) {
      u32(static_cast<uint32_t>(bin.size()));
      u32(0x004E4942u);
      out += bin;
    }
    return out;
  }

 private:
  size_t paddedBin() const { return (bin_.size() + 3) & ~size_t{3}; }
  std::vector<uint8_t> bin_;
  std::vector<View> views_;
  std::vector<Accessor> accessors_;
};

void trs(JsonWriter& w, const BoneTransform& b) {
  const Eigen::Quaterniond q = b.rotation.normalized();
  if (b.translation.norm() > 0.0) w.key("translation").beginArray().value(b.translation.x()).value(b.translation.y()).value(b.translation.z()).endArray();
  if (std::abs(q.w()) < 1.0) w.key("rotation").beginArray().value(q.x()).value(q.y()).value(q.z()).value(q.w()).endArray();
  if ((b.scale - Eigen::Vector3d::Ones()).norm() > 0.0)
    w.key("scale").beginArray().value(b.scale.x()).value(b.scale.y()).value(b.scale.z()).endArray();
}

bool differs(const BoneTransform& a, const BoneTransform& b, bool& scale_differs) {
  scale_differs = scale_differs || (a.scale - b.scale).cwiseAbs().maxCoeff() > 1e-9;
  return (a.translation - b.translation).cwiseAbs().maxCoeff() > 1e-9 || a.rotation.angularDistance(b.rotation) > 1e-9 ||
         scale_differs;
}

struct MeshOut {
  int mesh = -1, skin = -1;   // glTF indices
  int rigid_mesh = -1;        // unskinned primitives of a node that also has skinned ones
};

// Primitive attributes of one source mesh. Skin joints are remapped into the node's skin.
void writePrimitive(JsonWriter& w, Glb& glb, const SourceMesh& m, const std::vector<int>& joint_slot, int material) {
  std::vector<float> pos, nrm, uv;
  for (const auto& p : m.positions) pos.insert(pos.end(), {p.x(), p.y(), p.z()});
  for (const auto& n : m.normals) nrm.insert(nrm.end(), {n.x(), n.y(), n.z()});
  // assimp turns texture coordinates to OpenGL's bottom-left origin; glTF's is top-left.
  for (const auto& t : m.uvs) uv.insert(uv.end(), {t.x(), 1.0f - t.y()});
  w.beginObject().key("attributes").beginObject();
  w.field("POSITION", glb.addFloats(pos, 3, "VEC3", true, kArrayBuffer));
  if (m.normals.size() == m.positions.size()) w.field("NORMAL", glb.addFloats(nrm, 3, "VEC3", false, kArrayBuffer));
  if (m.uvs.size() == m.positions.size()) w.field("TEXCOORD_0", glb.addFloats(uv, 2, "VEC2", false, kArrayBuffer));
  if (!joint_slot.empty() && m.vertex_joints.size() == m.positions.size()) {
    std::vector<uint16_t> js;
    std::vector<float> ws;
    for (size_t v = 0; v < m.positions.size(); ++v) {
      std::array<float, 4> wt = m.vertex_weights[v];
      std::array<uint16_t, 4> jt{};
      float sum = 0.0f;
      for (int k = 0; k < 4; ++k) {
        if (!(wt[k] > 0.0f) || !std::isfinite(wt[k])) wt[k] = 0.0f;
        jt[k] = wt[k] > 0.0f ? static_cast<uint16_t>(joint_slot[m.vertex_joints[v][k]]) : 0;
        sum += wt[k];
      }
      if (sum <= 0.0f) {
        wt = {1.0f, 0.0f, 0.0f, 0.0f};  // no influence in the file: follow the first joint
        jt = {0, 0, 0, 0};
      } else {
        // Renormalized (the sample files' weights do not sum to 1, which glTF requires); the
        // largest weight takes the float rounding so the sum is as exact as floats allow.
        for (float& x : wt) x /= sum;
        wt[0] = 1.0f - (wt[1] + wt[2] + wt[3]);
      }
      js.insert(js.end(), jt.begin(), jt.end());
      ws.insert(ws.end(), wt.begin(), wt.end());
    }
    w.field("JOINTS_0", glb.addInts(js, kUnsignedShort, "VEC4", 4, kArrayBuffer));
    w.field("WEIGHTS_0", glb.addFloats(ws, 4, "VEC4", false, kArrayBuffer));
  }
  w.endObject();
  const bool small = m.positions.size() <= 65535;
  if (small) {
    std::vector<uint16_t> idx(m.indices.begin(), m.indices.end());
    w.field("indices", glb.addInts(idx, kUnsignedShort, "SCALAR", 1, kElementArrayBuffer));
  } else {
    w.field("indices", glb.addInts(m.indices, kUnsignedInt, "SCALAR", 1, kElementArrayBuffer));
  }
  if (material >= 0) w.field("material", material);
  w.field("mode", 4).endObject();
}

}  // namespace

std::string gltfBinary(const SourceScene* scene, const SourceClip& clip, const std::vector<BoneTransform>& locals,
                       int frames, double dt, const GltfExportOptions& options) {
  const size_t nb = clip.skeleton.bones.size();
  if (frames < 1 || locals.size() != static_cast<size_t>(frames) * nb || !(dt > 0.0))
    throw Error(ErrorCode::InvalidArgument, "gltf export: no frames, or poses that do not match the skeleton");
  const bool meshes = options.include_meshes && scene && scene->skeleton.bones.size() == nb &&
                      scene->bone_meshes.size() == nb;
  Glb glb;
  JsonWriter w;
  w.beginObject();
  w.key("asset").beginObject().field("version", "2.0").field("generator", "Poise").endObject();
  w.field("scene", 0);
  w.key("scenes").beginArray().beginObject().key("nodes").beginArray().value(0).endArray().endObject().endArray();

  // Meshes and skins per bone, decided before the nodes are written.
  std::vector<MeshOut> mesh_of(nb);
  std::vector<std::vector<int>> skin_joints;  // per skin: bones
  std::vector<std::vector<Eigen::Matrix4d>> skin_ibm;
  int mesh_count = 0;
  std::string mesh_array;
  if (meshes) {
    std::vector<std::string> prims;  // per glTF mesh: its JSON
    for (size_t b = 0; b < nb; ++b) {
      std::vector<int> skinned, rigid;
      for (int mi : scene->bone_meshes[b]) (scene->meshes[mi].joints.empty() ? rigid : skinned).push_back(mi);
      if (!skinned.empty()) {
        std::vector<int> joints;
        std::vector<Eigen::Matrix4d> ibm;
        std::map<int, int> slot_of_bone;
        for (int mi : skinned) {
          const SourceMesh& m = scene->meshes[mi];
          for (size_t j = 0; j < m.joints.size(); ++j)
            if (!slot_of_bone.count(m.joints[j])) {
              slot_of_bone[m.joints[j]] = static_cast<int>(joints.size());
              joints.push_back(m.joints[j]);
              ibm.push_back(m.inverse_bind[j]);
            }
        }
        JsonWriter pw;
        pw.beginArray();
        for (int mi : skinned) {
          const SourceMesh& m = scene->meshes[mi];
          std::vector<int> slot(m.joints.size());
          for (size_t j = 0; j < m.joints.size(); ++j) slot[j] = slot_of_bone[m.joints[j]];
          writePrimitive(pw, glb, m, slot, m.material >= 0 && m.material < static_cast<int>(scene->materials.size()) ? m.material : -1);
        }
        pw.endArray();
        prims.push_back(pw.str());
        mesh_of[b].mesh = mesh_count++;
        mesh_of[b].skin = static_cast<int>(skin_joints.size());
        skin_joints.push_back(joints);
        skin_ibm.push_back(ibm);
      }
      if (!rigid.empty()) {
        JsonWriter pw;
        pw.beginArray();
        for (int mi : rigid) {
          const SourceMesh& m = scene->meshes[mi];
          writePrimitive(pw, glb, m, {}, m.material >= 0 && m.material < static_cast<int>(scene->materials.size()) ? m.material : -1);
        }
        pw.endArray();
        prims.push_back(pw.str());
        (skinned.empty() ? mesh_of[b].mesh : mesh_of[b].rigid_mesh) = mesh_count++;
      }
    }
    for (size_t i = 0; i < prims.size(); ++i) mesh_array += (i ? "," : "") + std::string("{\"primitives\":") + prims[i] + "}";
  }

  // Nodes: 0 = units root, 1 + b = bone b, then one extra child per node with both kinds.
  std::vector<std::vector<int>> children(nb);
  std::vector<int> roots;
  for (size_t b = 0; b < nb; ++b) {
    const int p = clip.skeleton.bones[b].parent;
    (p < 0 ? roots : children[p]).push_back(static_cast<int>(b));
  }
  int extra = 1 + static_cast<int>(nb);
  std::vector<int> rigid_node(nb, -1);
  for (size_t b = 0; b < nb; ++b)
    if (mesh_of[b].rigid_mesh >= 0) rigid_node[b] = extra++;
  w.key("nodes").beginArray();
  {
    BoneTransform units;
    units.rotation = Eigen::Quaterniond(clip.to_rig_space.rotation()).normalized();
    units.scale = Eigen::Vector3d::Constant(clip.unit_scale);
    w.beginObject().field("name", "poise_units");
    trs(w, units);
    w.key("children").beginArray();
    for (int r : roots) w.value(1 + r);
    w.endArray().endObject();
  }
  for (size_t b = 0; b < nb; ++b) {
    w.beginObject().field("name", clip.skeleton.bones[b].name);
    trs(w, clip.skeleton.bones[b].rest);
    if (!children[b].empty() || rigid_node[b] >= 0) {
      w.key("children").beginArray();
      for (int c : children[b]) w.value(1 + c);
      if (rigid_node[b] >= 0) w.value(rigid_node[b]);
      w.endArray();
    }
    if (mesh_of[b].mesh >= 0) w.field("mesh", mesh_of[b].mesh);
    if (mesh_of[b].skin >= 0) w.field("skin", mesh_of[b].skin);
    w.endObject();
  }
  for (size_t b = 0; b < nb; ++b)
    if (rigid_node[b] >= 0)
      w.beginObject().field("name", clip.skeleton.bones[b].name + "_rigid").field("mesh", mesh_of[b].rigid_mesh).endObject();
  w.endArray();

  if (!skin_joints.empty()) {
    w.key("skins").beginArray();
    for (size_t s = 0; s < skin_joints.size(); ++s) {
      std::vector<float> m;
      for (const Eigen::Matrix4d& ibm : skin_ibm[s])
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) m.push_back(static_cast<float>(ibm(r, c)));  // column-major
      w.beginObject().field("inverseBindMatrices", glb.addFloats(m, 16, "MAT4", false));
      w.key("joints").beginArray();
      for (int j : skin_joints[s]) w.value(1 + j);
      w.endArray().endObject();
    }
    w.endArray();
  }

  // The animation: every bone whose transform moves or differs from its rest.
  {
    std::vector<float> times(frames);
    for (int f = 0; f < frames; ++f) times[f] = static_cast<float>(f * dt);
    const int input = glb.addFloats(times, 1, "SCALAR", true);
    JsonWriter samplers, channels;
    samplers.beginArray();
    channels.beginArray();
    int sampler = 0;
    auto channel = [&](int node, const char* path, int output) {
      samplers.beginObject().field("input", input).field("output", output).field("interpolation", "LINEAR").endObject();
      channels.beginObject().field("sampler", sampler++).key("target").beginObject().field("node", node)
          .field("path", path).endObject().endObject();
    };
    for (size_t b = 0; b < nb; ++b) {
      bool moves = false, scale_moves = false;
      for (int f = 0; f < frames && !moves; ++f) moves = differs(locals[f * nb + b], clip.skeleton.bones[b].rest, scale_moves);
      if (!moves) continue;
      std::vector<float> tr, rot, sc;
      Eigen::Quaterniond prev = locals[b].rotation;
      for (int f = 0; f < frames; ++f) {
        const BoneTransform& l = locals[f * nb + b];
        Eigen::Quaterniond q = l.rotation.normalized();
        if (q.dot(prev) < 0.0) q.coeffs() = -q.coeffs();  // shortest way for LINEAR
        prev = q;
        tr.insert(tr.end(), {float(l.translation.x()), float(l.translation.y()), float(l.translation.z())});
        Eigen::Vector4f qf(float(q.x()), float(q.y()), float(q.z()), float(q.w()));
        qf.normalize();
        rot.insert(rot.end(), {qf[0], qf[1], qf[2], qf[3]});
        sc.insert(sc.end(), {float(l.scale.x()), float(l.scale.y()), float(l.scale.z())});
      }
      channel(1 + static_cast<int>(b), "translation", glb.addFloats(tr, 3, "VEC3", false));
      channel(1 + static_cast<int>(b), "rotation", glb.addFloats(rot, 4, "VEC4", false));
      if (scale_moves) channel(1 + static_cast<int>(b), "scale", glb.addFloats(sc, 3, "VEC3", false));
    }
    samplers.endArray();
    channels.endArray();
    if (sampler > 0) {
      w.key("animations").beginArray().beginObject().field("name", options.animation_name);
      w.key("samplers");
      w.raw(samplers.str());
      w.key("channels");
      w.raw(channels.str());
      w.endObject().endArray();
    }
  }

  if (meshes && mesh_count > 0) {
    w.key("meshes");
    w.raw("[" + mesh_array + "]");
    // Materials and the images they use.
    std::vector<int> image_of(scene->textures.size(), -1);
    int images = 0;
    std::vector<int> image_views;
    std::vector<std::string> image_mime;
    for (size_t t = 0; t < scene->textures.size(); ++t)
      if (!scene->textures[t].bytes.empty()) {
        image_of[t] = images++;
        image_views.push_back(glb.addView(scene->textures[t].bytes.data(), scene->textures[t].bytes.size()));
        image_mime.push_back(scene->textures[t].mime_type);
      }
    w.key("materials").beginArray();
    for (const SourceMaterial& m : scene->materials) {
      w.beginObject();
      if (!m.name.empty()) w.field("name", m.name);
      w.key("pbrMetallicRoughness").beginObject().key("baseColorFactor").beginArray();
      for (int i = 0; i < 4; ++i) w.value(m.base_color[i]);
      w.endArray().field("metallicFactor", m.metallic).field("roughnessFactor", m.roughness);
      if (m.texture >= 0 && m.texture < static_cast<int>(image_of.size()) && image_of[m.texture] >= 0)
        w.key("baseColorTexture").beginObject().field("index", image_of[m.texture]).endObject();
      w.endObject();
      if (m.double_sided) w.field("doubleSided", true);
      w.endObject();
    }
    w.endArray();
    if (images > 0) {
      w.key("samplers").beginArray().beginObject().endObject().endArray();
      w.key("images").beginArray();
      for (int i = 0; i < images; ++i) w.beginObject().field("bufferView", image_views[i]).field("mimeType", image_mime[i]).endObject();
      w.endArray();
      w.key("textures").beginArray();
      for (int i = 0; i < images; ++i) w.beginObject().field("sampler", 0).field("source", i).endObject();
      w.endArray();
    }
  }
  glb.writeBuffers(w);
  w.endObject();
  return glb.pack(w.str());
}

void requireGlbPath(const std::string& path) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "gltf export: the output path is empty");
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".glb")
    throw Error(ErrorCode::InvalidArgument,
                "gltf export: '" + path + "' does not end in .glb; this export writes glTF binary only (" +
                    (ext.empty() ? std::string("no extension") : "'" + ext + "' would name another format") +
                    "; .fbx and .bvh are written by poise_clip_export)");
}

void exportGltf(const std::string& path, const SourceScene* scene, const SourceClip& clip, const RetargetResult& rt,
                const LinkTrajectory& motion, int first_clip_frame, const GltfExportOptions& options,
                const InputFiles& inputs) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "gltf export: the output path is empty");
  InputFiles guarded = inputs;
  guarded.add(clip.source_path);
  guarded.refuse(path, "the glTF export");
  requireGlbPath(path);
  const std::vector<BoneTransform> locals = sourcePoseFromRig(clip, rt, motion, first_clip_frame, options.ground_shift);
  writeOutputFile(path, gltfBinary(scene, clip, locals, motion.frames(), motion.dt(), options), guarded,
                  "the glTF export");
}

}  // namespace poise
