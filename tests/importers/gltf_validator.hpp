// The Khronos glTF-Validator (tools/gltf-validator, installed by tools/setup.sh) run on a file
// the export tests wrote.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_paths.hpp"

// "errors=N" from tools/gltf-validator/validate.js (the whole line in `line`), or -1 with the
// reason in `line` when the validator cannot run.
inline int validatorErrors(const std::string& file, std::string& line) {
  const std::string script = std::string(POISE_SOURCE_DIR) + "/tools/gltf-validator/validate.js";
  const std::string module = std::string(POISE_SOURCE_DIR) + "/tools/gltf-validator/node_modules/gltf-validator";
  if (std::system("node --version > /dev/null 2>&1") != 0) return line = "node is not installed", -1;
  if (!std::filesystem::exists(module)) return line = "gltf-validator is not installed (bash tools/setup.sh)", -1;
  const std::string out = file + ".validator.txt";
  std::system(("node '" + script + "' '" + file + "' > '" + out + "' 2>&1").c_str());
  line = readFile(out);
  const size_t at = line.find("errors=");
  return at == std::string::npos ? 1000000 : std::atoi(line.c_str() + at + 7);
}
