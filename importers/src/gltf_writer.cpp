// A small glTF 2.0 binary writer: nodes for the skeleton the export stage gives
// (export_skeleton.hpp: units, root motion), a skin over its joints, one or more animations
// sampled at a fixed rate (LINEAR, morph target weights too), meshes with skins, morph
// targets, materials and embedded images. Everything lives in one binary buffer; every
// bufferView is 4-byte aligned.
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

// The target count all of a glTF mesh's primitives share (glTF requires one), else 0: then
// none of them gets its morph targets.
int sharedTargetCount(const SourceScene& scene, const std::vector<int>& sources) {
  if (sources.empty()) return 0;
  const size_t n = scene.meshes[sources[0]].morph_targets.size();
  for (int mi : sources)
    if (scene.meshes[mi].morph_targets.size() != n) return 0;
  return static_cast<int>(n);
}

// Morph targets of a primitive: position offsets (with the bounds glTF requires) and normal
// offsets when every target has them.
void writeTargets(JsonWriter& w, Glb& glb, const SourceMesh& m, float scale) {
  bool normals = m.normals.size() == m.positions.size();
  for (const MorphTarget& t : m.morph_targets) normals = normals && t.normal_deltas.size() == m.positions.size();
  w.key("targets").beginArray();
  for (const MorphTarget& t : m.morph_targets) {
    std::vector<float> d, n;
    for (const auto& v : t.position_deltas) d.insert(d.end(), {scale * v.x(), scale * v.y(), scale * v.z()});
    w.beginObject().field("POSITION", glb.addFloats(d, 3, "VEC3", true, kArrayBuffer));
    if (normals) {
      for (const auto& v : t.normal_deltas) n.insert(n.end(), {v.x(), v.y(), v.z()});
      w.field("NORMAL", glb.addFloats(n, 3, "VEC3", false, kArrayBuffer));
    }
    w.endObject();
  }
  w.endArray();
}

// The mesh object around its primitives: the rest weights and target names of a mesh with
// morph targets (names in extras.targetNames, the convention Blender and three.js read).
// The mesh keeps its source's name: importers such as Blender's name the object after it.
std::string meshJson(const SourceScene& scene, const std::vector<int>& sources, const std::string& primitives) {
  const int targets = sharedTargetCount(scene, sources);
  const SourceMesh& first = scene.meshes[sources[0]];
  JsonWriter w;
  w.beginObject();
  if (!first.name.empty()) w.field("name", first.name);
  w.key("primitives");
  w.raw(primitives);
  if (targets == 0) {
    w.endObject();
    return w.str();
  }
  w.key("weights").beginArray();
  for (int k = 0; k < targets; ++k) w.value(k < static_cast<int>(first.morph_weights.size()) ? first.morph_weights[k] : 0.0);
  w.endArray().key("extras").beginObject().key("targetNames").beginArray();
  for (const MorphTarget& t : first.morph_targets) w.value(t.name);
  w.endArray().endObject().endObject();
  return w.str();
}

// Primitive attributes of one source mesh. Skin joints are remapped into the node's skin.
// Positions and morph position offsets are multiplied by `scale` (the units baked into the joints).
void writePrimitive(JsonWriter& w, Glb& glb, const SourceMesh& m, const std::vector<int>& joint_slot, int material,
                    float scale, bool targets = false) {
  std::vector<float> pos, nrm, uv;
  for (const auto& p : m.positions) pos.insert(pos.end(), {scale * p.x(), scale * p.y(), scale * p.z()});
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
  if (targets && !m.morph_targets.empty()) writeTargets(w, glb, m, scale);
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
  ExportAnimation a;
  a.name = options.animation_name;
  a.locals = locals;
  a.frames = frames;
  a.dt = dt;
  return gltfBinary(scene, clip, std::vector<ExportAnimation>{std::move(a)}, options);
}

std::string gltfBinary(const SourceScene* scene, const SourceClip& clip, const std::vector<ExportAnimation>& animations,
                       const GltfExportOptions& options) {
  const size_t nb = clip.skeleton.bones.size();
  if (animations.empty()) throw Error(ErrorCode::InvalidArgument, "gltf export: no animation to write");
  for (const ExportAnimation& a : animations)
    if (a.frames < 1 || a.locals.size() != static_cast<size_t>(a.frames) * nb || !(a.dt > 0.0))
      throw Error(ErrorCode::InvalidArgument, "gltf export: no frames, or poses that do not match the skeleton");
  const bool meshes = options.include_meshes && scene && scene->skeleton.bones.size() == nb &&
                      scene->bone_meshes.size() == nb;
  // The export stage per animation; the written skeleton is the same for all of them.
  std::vector<ExportSkeleton> stages;
  for (const ExportAnimation& a : animations)
    stages.push_back(exportSkeleton(clip, a.locals, a.frames, a.dt, options.skeleton));
  const ExportSkeleton& es = stages.front();
  const size_t nw = es.skeleton.bones.size();
  const float mesh_scale = static_cast<float>(es.mesh_scale);
  Glb glb;
  JsonWriter w;
  w.beginObject();
  w.key("asset").beginObject().field("version", "2.0").field("generator", "Poise").endObject();
  w.field("scene", 0);

  // Meshes and skins per bone, decided before the nodes are written.
  std::vector<MeshOut> mesh_of(nb);
  std::vector<std::vector<int>> skin_joints;  // per skin: bones
  std::vector<std::vector<Eigen::Matrix4d>> skin_ibm;
  int mesh_count = 0;
  std::string mesh_array;
  std::vector<std::vector<int>> mesh_sources;  // per glTF mesh: the source meshes in it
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
              Eigen::Matrix4d inv = m.inverse_bind[j];
              inv.block<3, 1>(0, 3) *= es.mesh_scale;  // s * IBM * s^-1: the units now in the joints
              ibm.push_back(inv);
            }
        }
        JsonWriter pw;
        pw.beginArray();
        const bool targets = sharedTargetCount(*scene, skinned) > 0;
        for (int mi : skinned) {
          const SourceMesh& m = scene->meshes[mi];
          std::vector<int> slot(m.joints.size());
          for (size_t j = 0; j < m.joints.size(); ++j) slot[j] = slot_of_bone[m.joints[j]];
          writePrimitive(pw, glb, m, slot, m.material >= 0 && m.material < static_cast<int>(scene->materials.size()) ? m.material : -1,
                         mesh_scale, targets);
        }
        pw.endArray();
        prims.push_back(pw.str());
        mesh_sources.push_back(skinned);
        mesh_of[b].mesh = mesh_count++;
        mesh_of[b].skin = static_cast<int>(skin_joints.size());
        skin_joints.push_back(joints);
        skin_ibm.push_back(ibm);
      }
      if (!rigid.empty()) {
        JsonWriter pw;
        pw.beginArray();
        const bool targets = sharedTargetCount(*scene, rigid) > 0;
        for (int mi : rigid) {
          const SourceMesh& m = scene->meshes[mi];
          writePrimitive(pw, glb, m, {}, m.material >= 0 && m.material < static_cast<int>(scene->materials.size()) ? m.material : -1,
                         mesh_scale, targets);
        }
        pw.endArray();
        prims.push_back(pw.str());
        mesh_sources.push_back(rigid);
        (skinned.empty() ? mesh_of[b].mesh : mesh_of[b].rigid_mesh) = mesh_count++;
      }
    }
    for (size_t i = 0; i < prims.size(); ++i) mesh_array += (i ? "," : "") + meshJson(*scene, mesh_sources[i], prims[i]);
  }

  // Nodes: an optional top node (the units with keep_units, or a plain parent when the
  // skeleton has several roots, since a skin's joints need a common root), then the written
  // bones, then one extra child per bone with both kinds of mesh.
  std::vector<std::vector<int>> children(nw);
  std::vector<int> roots;
  for (size_t b = 0; b < nw; ++b) {
    const int p = es.skeleton.bones[b].parent;
    (p < 0 ? roots : children[p]).push_back(static_cast<int>(b));
  }
  const bool top = !es.top_is_identity || roots.size() > 1;
  const int first_bone = top ? 1 : 0;
  auto nodeOf = [&](size_t written) { return first_bone + static_cast<int>(written); };
  int extra = first_bone + static_cast<int>(nw);
  std::vector<int> rigid_node(nb, -1);
  for (size_t b = 0; b < nb; ++b)
    if (mesh_of[b].rigid_mesh >= 0) rigid_node[b] = extra++;
  w.key("scenes").beginArray().beginObject().key("nodes").beginArray();
  if (top) w.value(0);
  else
    for (int r : roots) w.value(nodeOf(r));
  w.endArray().endObject().endArray();
  w.key("nodes").beginArray();
  if (top) {
    w.beginObject().field("name", es.top_is_identity ? "poise_root" : "poise_units");
    trs(w, es.top);
    w.key("children").beginArray();
    for (int r : roots) w.value(nodeOf(r));
    w.endArray().endObject();
  }
  for (size_t wb = 0; wb < nw; ++wb) {
    const int b = es.source_of_written[wb];
    w.beginObject().field("name", es.skeleton.bones[wb].name);
    trs(w, es.skeleton.bones[wb].rest);
    if (!children[wb].empty() || (b >= 0 && rigid_node[b] >= 0)) {
      w.key("children").beginArray();
      for (int c : children[wb]) w.value(nodeOf(c));
      if (b >= 0 && rigid_node[b] >= 0) w.value(rigid_node[b]);
      w.endArray();
    }
    if (b >= 0 && mesh_of[b].mesh >= 0) w.field("mesh", mesh_of[b].mesh);
    if (b >= 0 && mesh_of[b].skin >= 0) w.field("skin", mesh_of[b].skin);
    w.endObject();
  }
  for (size_t b = 0; b < nb; ++b)
    if (rigid_node[b] >= 0)
      w.beginObject().field("name", clip.skeleton.bones[b].name + "_rigid").field("mesh", mesh_of[b].rigid_mesh).endObject();
  w.endArray();

  // Without a skinned mesh, one skin over every bone with no mesh using it: importers build
  // their armature from skins, and turn a bare node tree into loose empties.
  if (skin_joints.empty()) {
    const std::vector<Eigen::Affine3d> rest = es.restWorld();
    std::vector<int> joints;
    std::vector<Eigen::Matrix4d> ibm;
    for (size_t wb = 0; wb < nw; ++wb) {
      joints.push_back(static_cast<int>(wb));
      ibm.push_back(rest[wb].inverse().matrix());
    }
    skin_joints.push_back(joints);
    skin_ibm.push_back(ibm);
  } else {
    for (auto& joints : skin_joints)
      for (int& j : joints) j = es.written_of_source[j];
  }
  w.key("skins").beginArray();
  for (size_t sk = 0; sk < skin_joints.size(); ++sk) {
    std::vector<float> m;
    for (const Eigen::Matrix4d& ibm : skin_ibm[sk])
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m.push_back(static_cast<float>(ibm(r, c)));  // column-major
    w.beginObject().field("inverseBindMatrices", glb.addFloats(m, 16, "MAT4", false));
    w.key("joints").beginArray();
    for (int j : skin_joints[sk]) w.value(nodeOf(j));
    w.endArray().endObject();
  }
  w.endArray();

  // The animations. A bone that moves, or differs from its rest, in any of them has its
  // channels in all of them, so switching animations never leaves a bone where another put it.
  std::vector<char> moves(nw, 0), scale_moves(nw, 0);
  for (const ExportSkeleton& st : stages)
    for (size_t b = 0; b < nw; ++b) {
      bool m = false, sm = false;
      for (int f = 0; f < st.frames && !(m && sm); ++f) m = differs(st.locals[f * nw + b], es.skeleton.bones[b].rest, sm) || m;
      moves[b] = moves[b] || m;
      scale_moves[b] = scale_moves[b] || sm;
    }
  // The node carrying each glTF mesh and its morph target count, for the weight channels.
  std::vector<int> node_of_mesh(mesh_count, -1);
  for (size_t b = 0; b < nb; ++b) {
    if (mesh_of[b].mesh >= 0) node_of_mesh[mesh_of[b].mesh] = nodeOf(es.written_of_source[b]);
    if (mesh_of[b].rigid_mesh >= 0) node_of_mesh[mesh_of[b].rigid_mesh] = rigid_node[b];
  }
  JsonWriter anims;
  anims.beginArray();
  int written = 0;
  for (size_t k = 0; k < animations.size(); ++k) {
    const ExportAnimation& a = animations[k];
    const ExportSkeleton& st = stages[k];
    std::vector<float> times(a.frames);
    for (int f = 0; f < a.frames; ++f) times[f] = static_cast<float>(f * a.dt);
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
    for (size_t b = 0; b < nw; ++b) {
      if (!moves[b]) continue;
      std::vector<float> tr, rot, sc;
      Eigen::Quaterniond prev = st.locals[b].rotation;
      for (int f = 0; f < a.frames; ++f) {
        const BoneTransform& l = st.locals[f * nw + b];
        Eigen::Quaterniond q = l.rotation.normalized();
        if (q.dot(prev) < 0.0) q.coeffs() = -q.coeffs();  // shortest way for LINEAR
        prev = q;
        tr.insert(tr.end(), {float(l.translation.x()), float(l.translation.y()), float(l.translation.z())});
        Eigen::Vector4f qf(float(q.x()), float(q.y()), float(q.z()), float(q.w()));
        qf.normalize();
        rot.insert(rot.end(), {qf[0], qf[1], qf[2], qf[3]});
        sc.insert(sc.end(), {float(l.scale.x()), float(l.scale.y()), float(l.scale.z())});
      }
      channel(nodeOf(b), "translation", glb.addFloats(tr, 3, "VEC3", false));
      channel(nodeOf(b), "rotation", glb.addFloats(rot, 4, "VEC4", false));
      if (scale_moves[b]) channel(nodeOf(b), "scale", glb.addFloats(sc, 3, "VEC3", false));
    }
    // Morph weights: one channel per node, on the glTF mesh holding the track's meshes.
    std::vector<char> weighted(mesh_count, 0);
    for (const MorphTrack& t : a.morphs) {
      if (!meshes || t.meshes.empty() || t.targets < 1 || t.weights.size() != static_cast<size_t>(a.frames) * t.targets) continue;
      for (int g = 0; g < mesh_count; ++g) {
        const auto& src = mesh_sources[g];
        if (weighted[g] || node_of_mesh[g] < 0 || std::find(src.begin(), src.end(), t.meshes[0]) == src.end() ||
            sharedTargetCount(*scene, src) != t.targets)
          continue;
        weighted[g] = 1;
        channel(node_of_mesh[g], "weights", glb.addFloats(t.weights, 1, "SCALAR", false));
      }
    }
    samplers.endArray();
    channels.endArray();
    if (sampler == 0) continue;
    anims.beginObject().field("name", a.name.empty() ? std::string("poise") : a.name);
    anims.key("samplers");
    anims.raw(samplers.str());
    anims.key("channels");
    anims.raw(channels.str());
    anims.endObject();
    ++written;
  }
  anims.endArray();
  if (written > 0) {
    w.key("animations");
    w.raw(anims.str());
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

namespace {
// The inputs an export may not write over (the clip's source file among them), after checking
// that `path` is a .glb name that is none of them: before any work is done.
InputFiles checkedGlbOutput(const std::string& path, const SourceClip& clip, const InputFiles& inputs) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "gltf export: the output path is empty");
  InputFiles guarded = inputs;
  guarded.add(clip.source_path);
  guarded.refuse(path, "the glTF export");
  requireGlbPath(path);
  return guarded;
}
}  // namespace

void exportGltf(const std::string& path, const SourceScene* scene, const SourceClip& clip, const RetargetResult& rt,
                const LinkTrajectory& motion, int first_clip_frame, const GltfExportOptions& options,
                const InputFiles& inputs) {
  checkedGlbOutput(path, clip, inputs);  // before anything is resampled or retargeted again
  const ExportMotion m = exportMotionFor(clip, rt, motion, first_clip_frame, options);
  GltfExportOptions o = options;
  o.skeleton = skeletonOptionsFor(clip, rt, options.skeleton);
  exportGltfAnimations(path, scene, clip, {exportAnimation(scene, m, options.frame_rate)}, o, inputs);
}

ExportMotion exportMotionFor(const SourceClip& clip, const RetargetResult& rt, const LinkTrajectory& motion,
                             int first_clip_frame, const GltfExportOptions& options) {
  ExportMotion m;
  m.clip = &clip;
  m.retarget = &rt;
  m.motion = &motion == &rt.reference ? nullptr : &motion;
  m.first_clip_frame = first_clip_frame;
  m.ground_shift = options.ground_shift;
  m.animation_index = options.animation_index;
  m.name = options.animation_name;
  m.whole_clip = options.whole_clip;
  m.seam_blend_frames = options.seam_blend_frames;
  return m;
}

ExportSkeletonOptions skeletonOptionsFor(const SourceClip& clip, const RetargetResult& rt, ExportSkeletonOptions options) {
  if (options.hips_bone < 0) options.hips_bone = resolveBoneMap(clip.skeleton, rt.map).joint[kPelvis];
  options.floor_height = -rt.ground_offset;  // the source's floor, in its own coordinates
  return options;
}

void exportGltfAnimations(const std::string& path, const SourceScene* scene, const SourceClip& clip,
                          const std::vector<ExportAnimation>& animations, const GltfExportOptions& options,
                          const InputFiles& inputs) {
  const InputFiles guarded = checkedGlbOutput(path, clip, inputs);
  writeOutputFile(path, gltfBinary(scene, clip, animations, options), guarded, "the glTF export");
}

}  // namespace poise
