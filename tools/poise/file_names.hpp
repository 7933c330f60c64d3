// Default output names derived from an input's name.
#pragma once
#include <string>

namespace poise_cli {

// The file name without its folder and last extension: "a/b/jump.bvh" -> "jump".
inline std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

}  // namespace poise_cli
