// Bone maps as JSON files: the explicit map a user gives overrides detection.
//   { "name": "my_rig", "preset": "mixamo",            (both optional)
//     "links": { "pelvis": "Hips",                     (a bone name: joint = driver = it)
//                "spine_upper": { "joint": "Abdomen", "driver": "Abdomen",
//                                 "toward": "Torso", "fraction": 0.5 },
//                "head": { "joint": "Head", "end": "Head_end" }, ... } }
// Without "preset" all 20 links are required; with one, "links" overrides some of its links.
#include <fstream>
#include <sstream>

#include "poise/json_value.hpp"
#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/json_writer.hpp"

namespace poise {

namespace {
[[noreturn]] void bad(const std::string& what) { throw Error(ErrorCode::InvalidArgument, "bone map: " + what); }

std::string stringField(const JsonValue& obj, const char* key, const std::string& link) {
  const JsonValue& v = obj[key];
  if (v.type() == JsonValue::Type::Null) return {};
  if (!v.isString()) bad("links." + link + "." + key + " must be a string");
  return v.string();
}
}  // namespace

BoneMap boneMapFromJson(const std::string& text) {
  const JsonValue doc = JsonValue::parse(text);
  if (!doc.isObject()) bad("the document must be a JSON object");
  BoneMap m;
  std::array<bool, kLinkCount> given{};
  if (doc.has("preset")) {
    const std::string preset = doc["preset"].string();
    bool found = false;
    for (const BoneMap& p : boneMapPresets())
      if (p.name == preset) m = p, found = true;
    if (!found) {
      std::string names;
      for (const BoneMap& p : boneMapPresets()) names += " " + p.name;
      bad("unknown preset '" + preset + "' (presets:" + names + ")");
    }
    given.fill(true);
  }
  m.name = doc.has("name") && doc["name"].isString() ? doc["name"].string() : (doc.has("preset") ? m.name + "+file" : "file");
  const JsonValue& links = doc["links"];
  const bool no_links = links.type() == JsonValue::Type::Null && doc.has("preset");
  if (!links.isObject() && !no_links) bad("\"links\" must be an object from link name to bone");
  for (const auto& [key, v] : links.members()) {
    const int l = findLink(key);
    if (l < 0) bad("unknown link '" + key + "' (links are pelvis, spine_lower, ..., foot_r)");
    LinkBones lb;
    if (v.isString()) {
      lb.joint = v.string();
    } else if (v.isObject()) {
      lb.joint = stringField(v, "joint", key);
      lb.driver = stringField(v, "driver", key);
      lb.end = stringField(v, "end", key);
      lb.joint_toward = stringField(v, "toward", key);
      const double f = v["fraction"].number(lb.joint_toward.empty() ? 0.0 : 0.5);
      if (!(f >= 0.0 && f <= 1.0)) bad("links." + key + ".fraction must be in [0, 1]");
      lb.joint_fraction = f;
    } else {
      bad("links." + key + " must be a bone name or an object");
    }
    if (lb.joint.empty()) bad("links." + key + " names no joint bone");
    m.links[l] = lb;
    given[l] = true;
  }
  std::string missing;
  for (int l = 0; l < kLinkCount; ++l)
    if (!given[l]) missing += std::string(" ") + linkName(l);
  if (!missing.empty()) bad("links missing:" + missing + " (or give a \"preset\" to start from)");
  return m;
}

BoneMap loadBoneMapFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(ErrorCode::FileNotFound, "cannot open bone map '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  try {
    return boneMapFromJson(ss.str());
  } catch (const Error& e) {
    throw Error(e.code(), std::string(e.what()) + " (in '" + path + "')");
  }
}

std::string boneMapToJson(const BoneMap& map) {
  JsonWriter w;
  w.beginObject().field("name", map.name).key("links").beginObject();
  for (int l = 0; l < kLinkCount; ++l) {
    const LinkBones& b = map.links[l];
    w.key(linkName(l)).beginObject().field("joint", b.joint);
    if (!b.driver.empty()) w.field("driver", b.driver);
    if (!b.end.empty()) w.field("end", b.end);
    if (!b.joint_toward.empty()) w.field("toward", b.joint_toward).field("fraction", b.joint_fraction);
    w.endObject();
  }
  w.endObject().endObject();
  return w.str();
}

}  // namespace poise
