#include "gltf_channels.hpp"

#include <cstdint>
#include <cstring>

#include "poise/json_value.hpp"

namespace poise {

namespace {

uint32_t u32(const std::string& b, size_t at) {
  uint32_t v = 0;
  if (at + 4 <= b.size()) std::memcpy(&v, b.data() + at, 4);
  return v;
}

// Splits a .glb into its JSON and BIN chunks; a .gltf is all JSON.
bool splitGlb(const std::string& bytes, std::string& json, std::string& bin) {
  if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
    size_t at = 12;
    while (at + 8 <= bytes.size()) {
      const uint32_t len = u32(bytes, at), type = u32(bytes, at + 4);
      if (len > bytes.size() - at - 8) return false;
      if (type == 0x4E4F534Au) json = bytes.substr(at + 8, len);
      if (type == 0x004E4942u) bin = bytes.substr(at + 8, len);
      at += 8 + ((len + 3u) & ~3u);
    }
    return !json.empty();
  }
  json = bytes;
  return true;
}

std::string base64(const std::string& in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  // Only the low `bits` bits matter; masking keeps the accumulator small (a signed shift of
  // it kept growing and overflowed: undefined behaviour, found by UBSan).
  unsigned acc = 0;
  int bits = 0;
  for (char c : in) {
    const int v = value(c);
    if (v < 0) continue;  // padding, line breaks
    acc = ((acc << 6) | static_cast<unsigned>(v)) & 0xFFFFu;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  return out;
}

// The bytes of every buffer we can reach without the file system: the .glb's binary chunk
// and base64 data URIs. External files stay empty (their channels keep assimp's keys).
std::vector<std::string> buffersOf(const JsonValue& doc, const std::string& bin) {
  std::vector<std::string> out;
  for (const JsonValue& b : doc["buffers"].items()) {
    const std::string& uri = b["uri"].string();
    const size_t comma = uri.find(',');
    if (!b.has("uri")) out.push_back(out.empty() ? bin : std::string());
    else if (uri.rfind("data:", 0) == 0 && comma != std::string::npos && uri.find(";base64") < comma)
      out.push_back(base64(uri.substr(comma + 1)));
    else out.emplace_back();
  }
  return out;
}

// Float components of accessor `index`, from a buffer we hold.
bool readFloats(const JsonValue& doc, const std::vector<std::string>& buffers, int index, int components,
                std::vector<float>& out) {
  const JsonValue& acc = doc["accessors"][static_cast<size_t>(index)];
  if (!acc.isObject() || acc["componentType"].number() != 5126 || !acc["bufferView"].isNumber()) return false;
  const JsonValue& view = doc["bufferViews"][static_cast<size_t>(acc["bufferView"].number())];
  const double buffer = view["buffer"].number(-1);
  if (!view.isObject() || !(buffer >= 0) || buffer >= buffers.size()) return false;
  const std::string& bin = buffers[static_cast<size_t>(buffer)];
  const double count = acc["count"].number(-1);
  if (!(count >= 0 && count < 1e8)) return false;
  const size_t stride = view.has("byteStride") ? static_cast<size_t>(view["byteStride"].number()) : 4u * components;
  const size_t base = static_cast<size_t>(view["byteOffset"].number(0) + acc["byteOffset"].number(0));
  const size_t n = static_cast<size_t>(count);
  if (stride < 4u * components || (n > 0 && base + (n - 1) * stride + 4u * components > bin.size())) return false;
  out.resize(n * components);
  for (size_t i = 0; i < n; ++i) std::memcpy(&out[i * components], bin.data() + base + i * stride, 4u * components);
  return true;
}

KeyInterpolation modeOf(const std::string& s) {
  if (s == "STEP") return KeyInterpolation::Step;
  if (s == "CUBICSPLINE") return KeyInterpolation::CubicSpline;
  return KeyInterpolation::Linear;
}

void applyCubic(const JsonValue& doc, const std::vector<std::string>& bin, const JsonValue& sampler,
                const std::string& path, NodeChannel& ch) {
  const int comps = path == "rotation" ? 4 : 3;
  std::vector<float> t, v;
  if (!readFloats(doc, bin, static_cast<int>(sampler["input"].number(-1)), 1, t) ||
      !readFloats(doc, bin, static_cast<int>(sampler["output"].number(-1)), comps, v) ||
      v.size() != t.size() * 3 * comps || t.empty())
    return;  // keep assimp's keys, linear between them
  const size_t n = t.size();
  auto at = [&](size_t key, int part) { return &v[(3 * key + part) * comps]; };  // in, value, out
  std::vector<double> times(t.begin(), t.end());
  if (path == "rotation") {
    ch.rotation_times = times;
    ch.rotations.clear(); ch.rotation_in.clear(); ch.rotation_out.clear();
    for (size_t k = 0; k < n; ++k) {
      const float* q = at(k, 1);
      Eigen::Quaterniond value(q[3], q[0], q[1], q[2]);
      if (value.norm() > 0.0) value.normalize();  // unit by the spec, up to float rounding
      ch.rotations.push_back(value);
      ch.rotation_in.emplace_back(at(k, 0)[0], at(k, 0)[1], at(k, 0)[2], at(k, 0)[3]);
      ch.rotation_out.emplace_back(at(k, 2)[0], at(k, 2)[1], at(k, 2)[2], at(k, 2)[3]);
    }
    ch.rotation_interpolation = KeyInterpolation::CubicSpline;
  } else {
    const bool pos = path == "translation";
    auto& tt = pos ? ch.position_times : ch.scale_times;
    auto& vals = pos ? ch.positions : ch.scales;
    auto& in = pos ? ch.position_in : ch.scale_in;
    auto& out = pos ? ch.position_out : ch.scale_out;
    tt = times;
    vals.clear(); in.clear(); out.clear();
    for (size_t k = 0; k < n; ++k) {
      vals.emplace_back(at(k, 1)[0], at(k, 1)[1], at(k, 1)[2]);
      in.emplace_back(at(k, 0)[0], at(k, 0)[1], at(k, 0)[2]);
      out.emplace_back(at(k, 2)[0], at(k, 2)[1], at(k, 2)[2]);
    }
    (pos ? ch.position_interpolation : ch.scale_interpolation) = KeyInterpolation::CubicSpline;
  }
}

}  // namespace

void applyGltfInterpolation(const std::string& bytes, SourceScene& scene,
                            const std::function<int(const std::string&)>& raw_named) {
  std::string json, bin;
  if (!splitGlb(bytes, json, bin)) return;
  JsonValue doc;
  try {
    doc = JsonValue::parse(json);
  } catch (...) {
    return;  // assimp read it; we only refine what we can read too
  }
  const auto& anims = doc["animations"].items();
  if (anims.size() != scene.animations.size()) return;
  const std::vector<std::string> buffers = buffersOf(doc, bin);
  for (size_t a = 0; a < anims.size(); ++a) {
    for (const JsonValue& c : anims[a]["channels"].items()) {
      const JsonValue& target = c["target"];
      const double node = target["node"].number(-1);
      const std::string path = target["path"].string();
      const JsonValue& sampler = anims[a]["samplers"][static_cast<size_t>(c["sampler"].number(-1))];
      if (node < 0 || !sampler.isObject()) continue;
      const KeyInterpolation mode = modeOf(sampler["interpolation"].string());
      if (mode == KeyInterpolation::Linear) continue;
      const JsonValue& n = doc["nodes"][static_cast<size_t>(node)];
      const std::string name = n.has("name") ? n["name"].string() : "nodes[" + std::to_string(int(node)) + "]";
      const int raw = raw_named(name);
      for (NodeChannel& ch : scene.animations[a].channels) {
        if (ch.node != raw) continue;
        if (mode == KeyInterpolation::CubicSpline) {
          applyCubic(doc, buffers, sampler, path, ch);
        } else if (path == "translation") {
          ch.position_interpolation = mode;
        } else if (path == "rotation") {
          ch.rotation_interpolation = mode;
        } else if (path == "scale") {
          ch.scale_interpolation = mode;
        }
      }
    }
  }
}

}  // namespace poise
