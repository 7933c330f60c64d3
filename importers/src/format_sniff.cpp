#include "format_sniff.hpp"

#include <algorithm>
#include <cctype>

#include "poise/error.hpp"

namespace poise {

namespace {

// The text after a UTF-8 byte-order mark and leading white space.
std::string_view textStart(std::string_view b) {
  if (b.size() >= 3 && b.substr(0, 3) == "\xEF\xBB\xBF") b.remove_prefix(3);
  while (!b.empty() && std::isspace(static_cast<unsigned char>(b.front()))) b.remove_prefix(1);
  return b;
}

bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const char* nameOf(const std::string& format) {
  if (format == "bvh") return "BVH";
  if (format == "fbx") return "FBX";
  if (format == "glb") return "glTF binary (.glb)";
  if (format == "gltf") return "glTF JSON (.gltf)";
  return "COLLADA (.dae)";
}

}  // namespace

std::string sniffFormat(std::string_view bytes) {
  if (startsWith(bytes, "glTF")) return "glb";
  if (startsWith(bytes, "Kaydara FBX Binary")) return "fbx";
  const std::string_view t = textStart(bytes);
  if (startsWith(t, "HIERARCHY")) return "bvh";
  if (startsWith(t, "; FBX") || startsWith(t, "FBXHeaderExtension")) return "fbx";
  if (startsWith(t, "<?xml") || startsWith(t, "<COLLADA")) {
    return t.substr(0, 512).find("COLLADA") != std::string_view::npos ? "collada" : "";
  }
  if (startsWith(t, "{")) return "gltf";
  return "";
}

void checkFormatMatches(std::string_view bytes, const std::string& hint, const std::string& what) {
  const std::string h = lower(hint);
  const std::string wanted = h == "dae" || h == "collada" || h == "zae" ? "collada" : h;
  if (wanted != "bvh" && wanted != "fbx" && wanted != "glb" && wanted != "gltf" && wanted != "collada")
    throw Error(ErrorCode::InvalidArgument,
                "format '" + hint + "' is not one Poise reads (bvh, fbx, glb, gltf, dae, zae)");
  const std::string found = sniffFormat(bytes);
  if (!found.empty() && found != wanted)
    throw Error(ErrorCode::ImportFailed, what + " holds " + nameOf(found) + ", not " + nameOf(wanted) +
                                             " as its format hint or extension '" + hint + "' says");
}

}  // namespace poise
