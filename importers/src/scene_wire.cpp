// SourceScene to bytes and back (scene_wire.hpp). Integers and IEEE floats little-endian,
// strings and arrays as a u64 count then the items, fields in declaration order.
#include "scene_wire.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <type_traits>
#include <vector>

namespace poise {

namespace {

constexpr char kMagic[8] = {'P', 'o', 'i', 's', 'e', 'W', 'i', 'r'};
constexpr uint32_t kVersion = 2;  // 2: morph targets and their weight channels
constexpr uint32_t kKindScene = 1, kKindError = 2;
constexpr uint32_t kErrorCodeCount = static_cast<uint32_t>(ErrorCode::Internal) + 1;
constexpr uint64_t kMaxMessage = 1 << 16;  // bytes of an error's text

// 64-bit words multiplied through FNV's prime: each step is a bijection of the running value,
// so any change to one word changes the digest. Catches stray bytes, not an adversary.
uint64_t digest(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    uint64_t w = 0;
    for (int k = 0; k < 8; ++k) w |= uint64_t{static_cast<unsigned char>(bytes[i + k])} << (8 * k);
    h = (h ^ w) * 0x100000001b3ull;
  }
  for (; i < bytes.size(); ++i) h = (h ^ static_cast<unsigned char>(bytes[i])) * 0x100000001b3ull;
  return (h ^ bytes.size()) * 0x100000001b3ull;
}

// Writes a message in place: the header's room first, the payload after it, then the header
// filled in. The buffer grows by doubling and each value is stored straight into it (a
// scene is some hundred thousand small values).
class Writer {
 public:
  Writer() : buf_(kWireHeaderSize + 4096, '\0'), pos_(kWireHeaderSize) {}

  void u8(uint8_t v) { le(v, 1); }
  void u16(uint16_t v) { le(v, 2); }
  void u32(uint32_t v) { le(v, 4); }
  void u64(uint64_t v) { le(v, 8); }
  void i32(int v) { u32(static_cast<uint32_t>(v)); }
  void f32(float v) {
    uint32_t b;
    std::memcpy(&b, &v, 4);
    u32(b);
  }
  void f64(double v) {
    uint64_t b;
    std::memcpy(&b, &v, 8);
    u64(b);
  }
  void bytes(const void* data, size_t n) {
    if (n) std::memcpy(room(n), data, n);
  }
  void str(const std::string& s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }

  std::string finish(uint32_t kind) {
    const std::string_view payload(buf_.data() + kWireHeaderSize, pos_ - kWireHeaderSize);
    const uint64_t size = payload.size(), sum = digest(payload);
    const size_t end = pos_;
    pos_ = 0;
    bytes(kMagic, sizeof kMagic);
    u32(kVersion);
    u32(kind);
    u64(size);
    u64(sum);
    buf_.resize(end);
    return std::move(buf_);
  }

 private:
  char* room(size_t n) {
    if (buf_.size() - pos_ < n) buf_.resize(std::max(2 * buf_.size(), pos_ + n));
    char* p = &buf_[pos_];
    pos_ += n;
    return p;
  }
  void le(uint64_t v, int n) {
    char* p = room(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) p[k] = static_cast<char>(v >> (8 * k));
  }

  std::string buf_;
  size_t pos_;
};

class Reader {
 public:
  explicit Reader(std::string_view in, size_t base) : in_(in), base_(base) {}

  [[noreturn]] void bad(const std::string& what) const {
    throw MalformedWire("the import worker's reply is malformed: " + what + " at byte " +
                        std::to_string(base_ + pos_));
  }
  bool done() const { return pos_ == in_.size(); }

  uint8_t u8() { return static_cast<uint8_t>(*take(1)); }
  uint16_t u16() { return static_cast<uint16_t>(le(2)); }
  uint32_t u32() { return static_cast<uint32_t>(le(4)); }
  uint64_t u64() { return le(8); }
  int i32() { return static_cast<int32_t>(u32()); }
  float f32() {
    const uint32_t b = u32();
    float v;
    std::memcpy(&v, &b, 4);
    return v;
  }
  double f64() {
    const uint64_t b = u64();
    double v;
    std::memcpy(&v, &b, 8);
    return v;
  }
  // A count of items that take at least item_bytes each: more than the bytes left is a lie,
  // refused before anything is allocated for it.
  size_t count(size_t item_bytes) {
    const uint64_t n = u64();
    if (n > (in_.size() - pos_) / item_bytes) bad("a count of " + std::to_string(n) + " past the end");
    return static_cast<size_t>(n);
  }
  std::string str() {
    const size_t n = count(1);
    return std::string(take(n), n);
  }

 private:
  const char* take(size_t n) {
    if (in_.size() - pos_ < n) bad("truncated");
    const char* p = in_.data() + pos_;
    pos_ += n;
    return p;
  }
  uint64_t le(int n) {
    const char* p = take(n);
    uint64_t v = 0;
    for (int k = 0; k < n; ++k) v |= uint64_t{static_cast<unsigned char>(p[k])} << (8 * k);
    return v;
  }

  std::string_view in_;
  size_t base_;
  size_t pos_ = 0;
};

// ---- writing -------------------------------------------------------------------------

template <int N, class V>
void putVec(Writer& w, const V& v) {
  for (int i = 0; i < N; ++i) {
    if constexpr (std::is_same_v<typename V::Scalar, float>) w.f32(v[i]);
    else w.f64(v[i]);
  }
}

template <class T, class F>
void putAll(Writer& w, const std::vector<T>& items, F&& put) {
  w.u64(items.size());
  for (const T& x : items) put(x);
}

void putF64s(Writer& w, const std::vector<double>& v) { putAll(w, v, [&](double x) { w.f64(x); }); }
void putInts(Writer& w, const std::vector<int>& v) { putAll(w, v, [&](int x) { w.i32(x); }); }
void putV3d(Writer& w, const std::vector<Eigen::Vector3d>& v) {
  putAll(w, v, [&](const Eigen::Vector3d& x) { putVec<3>(w, x); });
}
void putV4d(Writer& w, const std::vector<Eigen::Vector4d>& v) {
  putAll(w, v, [&](const Eigen::Vector4d& x) { putVec<4>(w, x); });
}

void putTransform(Writer& w, const BoneTransform& t) {
  putVec<3>(w, t.translation);
  putVec<4>(w, t.rotation.coeffs());  // x y z w
  putVec<3>(w, t.scale);
}

void putBones(Writer& w, const std::vector<SourceBone>& bones) {
  putAll(w, bones, [&](const SourceBone& b) {
    w.str(b.name);
    w.i32(b.parent);
    putTransform(w, b.rest);
  });
}

void putChannel(Writer& w, const NodeChannel& c) {
  w.i32(c.node);
  w.u8(static_cast<uint8_t>(c.position_interpolation));
  w.u8(static_cast<uint8_t>(c.rotation_interpolation));
  w.u8(static_cast<uint8_t>(c.scale_interpolation));
  putF64s(w, c.position_times);
  putF64s(w, c.rotation_times);
  putF64s(w, c.scale_times);
  putV3d(w, c.positions);
  putV3d(w, c.scales);
  putAll(w, c.rotations, [&](const Eigen::Quaterniond& q) { putVec<4>(w, q.coeffs()); });
  putV3d(w, c.position_in);
  putV3d(w, c.position_out);
  putV3d(w, c.scale_in);
  putV3d(w, c.scale_out);
  putV4d(w, c.rotation_in);
  putV4d(w, c.rotation_out);
}

void putMesh(Writer& w, const SourceMesh& m) {
  w.str(m.name);
  putAll(w, m.positions, [&](const Eigen::Vector3f& v) { putVec<3>(w, v); });
  putAll(w, m.normals, [&](const Eigen::Vector3f& v) { putVec<3>(w, v); });
  putAll(w, m.uvs, [&](const Eigen::Vector2f& v) { putVec<2>(w, v); });
  putAll(w, m.indices, [&](uint32_t i) { w.u32(i); });
  putInts(w, m.joints);
  putAll(w, m.inverse_bind, [&](const Eigen::Matrix4d& ib) {
    for (int k = 0; k < 16; ++k) w.f64(ib.data()[k]);
  });
  putAll(w, m.vertex_joints, [&](const std::array<uint16_t, 4>& j) {
    for (uint16_t x : j) w.u16(x);
  });
  putAll(w, m.vertex_weights, [&](const std::array<float, 4>& j) {
    for (float x : j) w.f32(x);
  });
  w.i32(m.material);
  putAll(w, m.morph_targets, [&](const MorphTarget& t) {
    w.str(t.name);
    putAll(w, t.position_deltas, [&](const Eigen::Vector3f& v) { putVec<3>(w, v); });
    putAll(w, t.normal_deltas, [&](const Eigen::Vector3f& v) { putVec<3>(w, v); });
  });
  putF64s(w, m.morph_weights);
}

void putScene(Writer& w, const SourceScene& s) {
  w.str(s.source_path);
  w.str(s.format);
  putBones(w, s.raw_nodes);
  putBones(w, s.skeleton.bones);
  putAll(w, s.raw_chain, [&](const std::vector<int>& c) { putInts(w, c); });
  putAll(w, s.is_joint, [&](char j) { w.u8(static_cast<uint8_t>(j)); });
  putAll(w, s.bone_meshes, [&](const std::vector<int>& c) { putInts(w, c); });
  putAll(w, s.animations, [&](const SourceAnimation& a) {
    w.str(a.name);
    w.f64(a.duration);
    putAll(w, a.channels, [&](const NodeChannel& c) { putChannel(w, c); });
    putAll(w, a.morph_channels, [&](const MorphChannel& c) {
      putInts(w, c.meshes);
      w.i32(c.targets);
      putF64s(w, c.times);
      putF64s(w, c.weights);
    });
  });
  putAll(w, s.meshes, [&](const SourceMesh& m) { putMesh(w, m); });
  putAll(w, s.materials, [&](const SourceMaterial& m) {
    w.str(m.name);
    putVec<4>(w, m.base_color);
    w.f64(m.metallic);
    w.f64(m.roughness);
    w.i32(m.texture);
    w.u8(m.double_sided ? 1 : 0);
  });
  putAll(w, s.textures, [&](const SourceTexture& t) {
    w.str(t.mime_type);
    w.u64(t.bytes.size());
    w.bytes(t.bytes.data(), t.bytes.size());
  });
  w.f64(s.declared_unit);
  w.str(s.declared_unit_name);
}

// ---- reading -------------------------------------------------------------------------

template <class V>
V getVec(Reader& r) {
  V v;
  for (int i = 0; i < V::RowsAtCompileTime; ++i) {
    if constexpr (std::is_same_v<typename V::Scalar, float>) v[i] = r.f32();
    else v[i] = r.f64();
  }
  return v;
}

template <class T, class F>
std::vector<T> getAll(Reader& r, size_t item_bytes, F&& get) {
  std::vector<T> v(r.count(item_bytes));
  for (T& x : v) x = get();
  return v;
}

std::vector<double> getF64s(Reader& r) { return getAll<double>(r, 8, [&] { return r.f64(); }); }
std::vector<int> getInts(Reader& r) { return getAll<int>(r, 4, [&] { return r.i32(); }); }
std::vector<Eigen::Vector3d> getV3d(Reader& r) {
  return getAll<Eigen::Vector3d>(r, 24, [&] { return getVec<Eigen::Vector3d>(r); });
}
std::vector<Eigen::Vector4d> getV4d(Reader& r) {
  return getAll<Eigen::Vector4d>(r, 32, [&] { return getVec<Eigen::Vector4d>(r); });
}

BoneTransform getTransform(Reader& r) {
  BoneTransform t;
  t.translation = getVec<Eigen::Vector3d>(r);
  t.rotation.coeffs() = getVec<Eigen::Vector4d>(r);
  t.scale = getVec<Eigen::Vector3d>(r);
  return t;
}

std::vector<SourceBone> getBones(Reader& r) {
  return getAll<SourceBone>(r, 8 + 4 + 80, [&] {
    SourceBone b;
    b.name = r.str();
    b.parent = r.i32();
    b.rest = getTransform(r);
    return b;
  });
}

KeyInterpolation getInterpolation(Reader& r) {
  const uint8_t v = r.u8();
  if (v > static_cast<uint8_t>(KeyInterpolation::CubicSpline)) r.bad("an unknown interpolation " + std::to_string(v));
  return static_cast<KeyInterpolation>(v);
}

NodeChannel getChannel(Reader& r) {
  NodeChannel c;
  c.node = r.i32();
  c.position_interpolation = getInterpolation(r);
  c.rotation_interpolation = getInterpolation(r);
  c.scale_interpolation = getInterpolation(r);
  c.position_times = getF64s(r);
  c.rotation_times = getF64s(r);
  c.scale_times = getF64s(r);
  c.positions = getV3d(r);
  c.scales = getV3d(r);
  c.rotations = getAll<Eigen::Quaterniond>(r, 32, [&] {
    Eigen::Quaterniond q;
    q.coeffs() = getVec<Eigen::Vector4d>(r);
    return q;
  });
  c.position_in = getV3d(r);
  c.position_out = getV3d(r);
  c.scale_in = getV3d(r);
  c.scale_out = getV3d(r);
  c.rotation_in = getV4d(r);
  c.rotation_out = getV4d(r);
  return c;
}

SourceMesh getMesh(Reader& r) {
  SourceMesh m;
  m.name = r.str();
  m.positions = getAll<Eigen::Vector3f>(r, 12, [&] { return getVec<Eigen::Vector3f>(r); });
  m.normals = getAll<Eigen::Vector3f>(r, 12, [&] { return getVec<Eigen::Vector3f>(r); });
  m.uvs = getAll<Eigen::Vector2f>(r, 8, [&] { return getVec<Eigen::Vector2f>(r); });
  m.indices = getAll<uint32_t>(r, 4, [&] { return r.u32(); });
  m.joints = getInts(r);
  m.inverse_bind = getAll<Eigen::Matrix4d>(r, 128, [&] {
    Eigen::Matrix4d ib;
    for (int k = 0; k < 16; ++k) ib.data()[k] = r.f64();
    return ib;
  });
  m.vertex_joints = getAll<std::array<uint16_t, 4>>(r, 8, [&] {
    std::array<uint16_t, 4> j;
    for (uint16_t& x : j) x = r.u16();
    return j;
  });
  m.vertex_weights = getAll<std::array<float, 4>>(r, 16, [&] {
    std::array<float, 4> j;
    for (float& x : j) x = r.f32();
    return j;
  });
  m.material = r.i32();
  m.morph_targets = getAll<MorphTarget>(r, 24, [&] {
    MorphTarget t;
    t.name = r.str();
    t.position_deltas = getAll<Eigen::Vector3f>(r, 12, [&] { return getVec<Eigen::Vector3f>(r); });
    t.normal_deltas = getAll<Eigen::Vector3f>(r, 12, [&] { return getVec<Eigen::Vector3f>(r); });
    return t;
  });
  m.morph_weights = getF64s(r);
  return m;
}

SourceScene getScene(Reader& r) {
  SourceScene s;
  s.source_path = r.str();
  s.format = r.str();
  s.raw_nodes = getBones(r);
  s.skeleton.bones = getBones(r);
  s.raw_chain = getAll<std::vector<int>>(r, 8, [&] { return getInts(r); });
  s.is_joint = getAll<char>(r, 1, [&] { return static_cast<char>(r.u8()); });
  s.bone_meshes = getAll<std::vector<int>>(r, 8, [&] { return getInts(r); });
  s.animations = getAll<SourceAnimation>(r, 32, [&] {
    SourceAnimation a;
    a.name = r.str();
    a.duration = r.f64();
    a.channels = getAll<NodeChannel>(r, 4 + 3 + 12 * 8, [&] { return getChannel(r); });
    a.morph_channels = getAll<MorphChannel>(r, 8 + 4 + 16, [&] {
      MorphChannel c;
      c.meshes = getInts(r);
      c.targets = r.i32();
      c.times = getF64s(r);
      c.weights = getF64s(r);
      return c;
    });
    return a;
  });
  s.meshes = getAll<SourceMesh>(r, 8 * 11 + 4, [&] { return getMesh(r); });
  s.materials = getAll<SourceMaterial>(r, 8 + 32 + 16 + 4 + 1, [&] {
    SourceMaterial m;
    m.name = r.str();
    m.base_color = getVec<Eigen::Vector4d>(r);
    m.metallic = r.f64();
    m.roughness = r.f64();
    m.texture = r.i32();
    m.double_sided = r.u8() != 0;
    return m;
  });
  s.textures = getAll<SourceTexture>(r, 16, [&] {
    SourceTexture t;
    t.mime_type = r.str();
    const std::string bytes = r.str();
    t.bytes.assign(bytes.begin(), bytes.end());
    return t;
  });
  s.declared_unit = r.f64();
  s.declared_unit_name = r.str();
  return s;
}

// What assimp_import.cpp guarantees by construction and the code after it indexes with
// unchecked: a reply that breaks it would turn a hostile file into our out-of-bounds read.
void checkIndices(const SourceScene& s, Reader& r) {
  auto in = [](long v, size_t n) { return v >= 0 && static_cast<size_t>(v) < n; };
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) r.bad(what);
  };
  for (size_t i = 0; i < s.raw_nodes.size(); ++i)
    need(s.raw_nodes[i].parent == -1 || in(s.raw_nodes[i].parent, i), "a node whose parent does not precede it");
  const size_t nb = s.skeleton.bones.size();
  for (size_t i = 0; i < nb; ++i)
    need(s.skeleton.bones[i].parent == -1 || in(s.skeleton.bones[i].parent, i), "a bone whose parent does not precede it");
  need(s.raw_chain.size() == nb && s.is_joint.size() == nb && s.bone_meshes.size() == nb,
       "per-bone lists of the wrong length");
  for (const auto& chain : s.raw_chain)
    for (int n : chain) need(in(n, s.raw_nodes.size()), "a bone made of a node out of range");
  for (const auto& list : s.bone_meshes)
    for (int m : list) need(in(m, s.meshes.size()), "a bone carrying a mesh out of range");
  for (const SourceAnimation& a : s.animations) {
    for (const NodeChannel& c : a.channels) need(in(c.node, s.raw_nodes.size()), "a channel of a node out of range");
    for (const MorphChannel& c : a.morph_channels) {
      need(!c.meshes.empty() && c.targets > 0 && c.weights.size() == c.times.size() * static_cast<size_t>(c.targets),
           "morph weights not one per target per key");
      for (int m : c.meshes)
        need(in(m, s.meshes.size()) && s.meshes[m].morph_targets.size() == static_cast<size_t>(c.targets),
             "a morph channel of a mesh out of range or with another target count");
    }
  }
  for (const SourceMesh& m : s.meshes) {
    const size_t nv = m.positions.size();
    need(m.normals.empty() || m.normals.size() == nv, "normals not one per vertex");
    need(m.uvs.empty() || m.uvs.size() == nv, "UVs not one per vertex");
    for (uint32_t i : m.indices) need(i < nv, "a triangle index out of range");
    for (int j : m.joints) need(in(j, nb), "a skin joint out of range");
    need(m.inverse_bind.size() == m.joints.size(), "inverse bind matrices not one per joint");
    need(m.vertex_joints.empty() || m.vertex_joints.size() == nv, "skin weights not one per vertex");
    need(m.vertex_weights.size() == m.vertex_joints.size(), "skin joints and weights of different lengths");
    for (const auto& vj : m.vertex_joints)
      for (uint16_t j : vj) need(j < m.joints.size(), "a vertex joint out of range");
    need(m.morph_weights.size() == m.morph_targets.size(), "morph weights not one per target");
    for (const MorphTarget& t : m.morph_targets) {
      need(t.position_deltas.size() == nv, "morph target offsets not one per vertex");
      need(t.normal_deltas.empty() || t.normal_deltas.size() == nv, "morph target normals not one per vertex");
    }
  }
}

}  // namespace

std::string encodeScene(const SourceScene& scene) {
  Writer w;
  putScene(w, scene);
  return w.finish(kKindScene);
}

std::string encodeError(ErrorCode code, const std::string& text) {
  Writer w;
  w.u32(static_cast<uint32_t>(code));
  w.str(text.size() > kMaxMessage ? text.substr(0, kMaxMessage) : text);
  return w.finish(kKindError);
}

uint64_t wireMessageSize(std::string_view header) {
  Reader r(header.substr(0, kWireHeaderSize), 0);
  if (header.size() < kWireHeaderSize) r.bad("truncated header");
  if (std::memcmp(header.data(), kMagic, sizeof kMagic) != 0) r.bad("no magic");
  std::string_view rest = header.substr(sizeof kMagic, kWireHeaderSize - sizeof kMagic);
  Reader h(rest, sizeof kMagic);
  const uint32_t version = h.u32();
  if (version != kVersion)
    h.bad("version " + std::to_string(version) + " (this library speaks " + std::to_string(kVersion) +
          ": the worker is from another Poise)");
  h.u32();
  const uint64_t payload = h.u64();
  if (payload > kWireMaxBytes - kWireHeaderSize) h.bad("a payload of " + std::to_string(payload) + " bytes");
  return kWireHeaderSize + payload;
}

SourceScene decodeScene(std::string_view bytes) {
  const uint64_t size = wireMessageSize(bytes);
  Reader h(bytes.substr(sizeof kMagic + 4, 4), sizeof kMagic + 4);
  const uint32_t kind = h.u32();
  if (bytes.size() != size) {
    Reader all(bytes, 0);
    all.bad(bytes.size() < size ? "truncated (" + std::to_string(bytes.size()) + " of " + std::to_string(size) + " bytes)"
                                : "trailing bytes after the message of " + std::to_string(size));
  }
  const std::string_view payload = bytes.substr(kWireHeaderSize);
  Reader d(bytes.substr(kWireHeaderSize - 8, 8), kWireHeaderSize - 8);
  if (d.u64() != digest(payload)) d.bad("a digest that does not match the payload");
  Reader r(payload, kWireHeaderSize);
  if (kind == kKindError) {
    const uint32_t code = r.u32();
    if (code >= kErrorCodeCount) r.bad("an unknown error code " + std::to_string(code));
    std::string text = r.str();
    if (!r.done()) r.bad("trailing bytes");
    throw Error(static_cast<ErrorCode>(code), text);
  }
  if (kind != kKindScene) h.bad("an unknown kind " + std::to_string(kind));
  SourceScene scene = getScene(r);
  if (!r.done()) r.bad("trailing bytes");
  checkIndices(scene, r);
  return scene;
}

}  // namespace poise
