#include "gltf_guard.hpp"

#include <cstdint>
#include <cstring>

#include "poise/json_value.hpp"
#include "poise/error.hpp"

namespace poise {

namespace {

[[noreturn]] void refuse(const std::string& what) {
  throw Error(ErrorCode::ImportFailed, "malformed glTF: " + what + " (checked before assimp, whose reader does not)");
}

size_t count(const JsonValue& doc, const char* array) { return doc[array].items().size(); }

// An optional index field must be a whole number inside `array`.
void index(const JsonValue& obj, const char* key, const JsonValue& doc, const char* array, const std::string& where) {
  if (!obj.has(key)) return;
  const JsonValue& v = obj[key];
  const double n = v.number(-1);
  if (!v.isNumber() || n < 0 || n != static_cast<double>(static_cast<size_t>(n)) || static_cast<size_t>(n) >= count(doc, array))
    refuse(where + "." + key + " is not an index into " + array);
}

void indices(const JsonValue& arr, const JsonValue& doc, const char* array, const std::string& where) {
  if (arr.type() == JsonValue::Type::Null) return;
  if (!arr.isArray()) refuse(where + " is not an array");
  for (const JsonValue& v : arr.items()) {
    const double n = v.number(-1);
    if (!v.isNumber() || n < 0 || n != static_cast<double>(static_cast<size_t>(n)) || static_cast<size_t>(n) >= count(doc, array))
      refuse(where + " holds something that is not an index into " + array);
  }
}

int components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

int componentBytes(double type) {
  switch (static_cast<int>(type)) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    case 5125: case 5126: return 4;
    default: return 0;
  }
}

void textureRef(const JsonValue& info, const JsonValue& doc, const std::string& where) {
  if (info.isObject()) index(info, "index", doc, "textures", where);
}

}  // namespace

void guardGltf(const std::string& bytes) {
  std::string json;
  if (bytes.size() >= 12 && bytes.compare(0, 4, "glTF") == 0) {
    if (bytes.size() < 20) refuse("the .glb ends inside its header");
    uint32_t len = 0;
    std::memcpy(&len, bytes.data() + 12, 4);
    if (len > bytes.size() - 20) refuse("the JSON chunk runs past the end of the file");
    json = bytes.substr(20, len);
  } else {
    json = bytes;
  }
  JsonValue doc;
  try {
    doc = JsonValue::parse(json);
  } catch (const Error&) {
    return;  // not JSON: assimp says so without crashing
  }
  if (!doc.isObject()) return;
  auto each = [&](const char* array, auto&& f) {
    const JsonValue& a = doc[array];
    if (a.type() != JsonValue::Type::Null && !a.isArray()) refuse(std::string(array) + " is not an array");
    for (size_t i = 0; i < a.items().size(); ++i) {
      if (!a.items()[i].isObject()) refuse(std::string(array) + "[" + std::to_string(i) + "] is not an object");
      f(a.items()[i], std::string(array) + "[" + std::to_string(i) + "]");
    }
  };
  each("scenes", [&](const JsonValue& s, const std::string& w) { indices(s["nodes"], doc, "nodes", w + ".nodes"); });
  index(doc, "scene", doc, "scenes", "the document");
  each("nodes", [&](const JsonValue& n, const std::string& w) {
    indices(n["children"], doc, "nodes", w + ".children");
    index(n, "mesh", doc, "meshes", w);
    index(n, "skin", doc, "skins", w);
    index(n, "camera", doc, "cameras", w);
    if (n.has("skin") && !n.has("mesh")) refuse(w + " has a skin but no mesh");
  });
  // The node graph is a forest: no node is its own ancestor, none has two parents.
  const size_t nodes = count(doc, "nodes");
  std::vector<int> parent(nodes, -1);
  for (size_t i = 0; i < nodes; ++i)
    for (const JsonValue& c : doc["nodes"][i]["children"].items()) {
      const size_t k = static_cast<size_t>(c.number());
      if (k == i || parent[k] >= 0) refuse("node " + std::to_string(k) + " has two parents or is its own child");
      parent[k] = static_cast<int>(i);
    }
  for (size_t i = 0; i < nodes; ++i) {
    size_t steps = 0;
    for (int p = parent[i]; p >= 0; p = parent[p])
      if (++steps > nodes) refuse("node " + std::to_string(i) + " is its own ancestor");
  }
  each("meshes", [&](const JsonValue& m, const std::string& w) {
    const JsonValue& prims = m["primitives"];
    if (!prims.isArray() || prims.items().empty()) refuse(w + " has no primitives");
    for (size_t p = 0; p < prims.items().size(); ++p) {
      const JsonValue& pr = prims.items()[p];
      const std::string pw = w + ".primitives[" + std::to_string(p) + "]";
      if (!pr["attributes"].isObject()) refuse(pw + " has no attributes");
      for (const auto& a : pr["attributes"].members()) index(pr["attributes"], a.first.c_str(), doc, "accessors", pw + ".attributes");
      index(pr, "indices", doc, "accessors", pw);
      index(pr, "material", doc, "materials", pw);
      for (const JsonValue& t : pr["targets"].items())
        for (const auto& a : t.members()) index(t, a.first.c_str(), doc, "accessors", pw + ".targets");
    }
  });
  each("skins", [&](const JsonValue& s, const std::string& w) {
    if (!s["joints"].isArray() || s["joints"].items().empty()) refuse(w + " has no joints");
    indices(s["joints"], doc, "nodes", w + ".joints");
    index(s, "skeleton", doc, "nodes", w);
    if (!s.has("inverseBindMatrices")) refuse(w + " has no inverseBindMatrices");
    index(s, "inverseBindMatrices", doc, "accessors", w);
  });
  each("buffers", [&](const JsonValue& b, const std::string& w) {
    if (!(b["byteLength"].number(-1) >= 0)) refuse(w + " has no byteLength");
  });
  each("bufferViews", [&](const JsonValue& v, const std::string& w) {
    if (!v.has("buffer")) refuse(w + " names no buffer");
    index(v, "buffer", doc, "buffers", w);
    const double end = v["byteOffset"].number(0) + v["byteLength"].number(-1);
    if (!(v["byteLength"].number(-1) >= 0) || !(v["byteOffset"].number(0) >= 0) ||
        end > doc["buffers"][static_cast<size_t>(v["buffer"].number())]["byteLength"].number())
      refuse(w + " runs past its buffer");
  });
  each("accessors", [&](const JsonValue& a, const std::string& w) {
    index(a, "bufferView", doc, "bufferViews", w);
    const int comps = components(a["type"].string()), bytes_per = componentBytes(a["componentType"].number());
    const double n = a["count"].number(-1);
    if (comps == 0 || bytes_per == 0 || !(n >= 1)) refuse(w + " has a bad type, componentType or count");
    if (a.has("bufferView")) {
      const JsonValue& view = doc["bufferViews"][static_cast<size_t>(a["bufferView"].number())];
      const double elem = static_cast<double>(comps) * bytes_per;
      const double stride = view["byteStride"].number(elem);
      const double need = a["byteOffset"].number(0) + (n - 1) * std::max(stride, elem) + elem;
      if (!(a["byteOffset"].number(0) >= 0) || need > view["byteLength"].number()) refuse(w + " runs past its bufferView");
    }
  });
  each("animations", [&](const JsonValue& an, const std::string& w) {
    const size_t samplers = an["samplers"].items().size();
    for (const JsonValue& s : an["samplers"].items()) {
      if (!s.isObject()) refuse(w + ".samplers holds a non-object");
      index(s, "input", doc, "accessors", w + ".sampler");
      index(s, "output", doc, "accessors", w + ".sampler");
      if (!s.has("input") || !s.has("output")) refuse(w + " has a sampler without input or output");
    }
    for (const JsonValue& c : an["channels"].items()) {
      if (!c.isObject() || !c["target"].isObject()) refuse(w + " has a channel without target");
      const double s = c["sampler"].number(-1);
      if (!(s >= 0) || static_cast<size_t>(s) >= samplers) refuse(w + " has a channel whose sampler is missing");
      index(c["target"], "node", doc, "nodes", w + ".channel.target");
    }
  });
  each("materials", [&](const JsonValue& m, const std::string& w) {
    textureRef(m["pbrMetallicRoughness"]["baseColorTexture"], doc, w);
    textureRef(m["pbrMetallicRoughness"]["metallicRoughnessTexture"], doc, w);
    textureRef(m["normalTexture"], doc, w);
    textureRef(m["occlusionTexture"], doc, w);
    textureRef(m["emissiveTexture"], doc, w);
  });
  each("textures", [&](const JsonValue& t, const std::string& w) {
    index(t, "source", doc, "images", w);
    index(t, "sampler", doc, "samplers", w);
  });
  each("images", [&](const JsonValue& i, const std::string& w) { index(i, "bufferView", doc, "bufferViews", w); });
}

}  // namespace poise
