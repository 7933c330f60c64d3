// Paths of test inputs, and the skip for files that live outside the repository.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

inline std::string testData(const std::string& name) { return std::string(POISE_TEST_DATA) + "/" + name; }
inline std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
inline std::string defaultClip() { return testData("cmu_01_01_jump.bvh"); }

// The example motion files (POISE_DATA_DIR, tests/data/README.md): present in CI and on
// developer machines, absent in a user's fresh clone. Tests call this and skip with the reason when it is not there.
#define POISE_REQUIRE_SHARED(name, var)                                                        \
  const std::string var = std::string(POISE_SHARED_DATA) + "/" + (name);                       \
  if (!std::filesystem::exists(var))                                                           \
    GTEST_SKIP() << "needs " << var << " (an example motion file: configure with -DPOISE_DATA_DIR=DIR); not present here"
