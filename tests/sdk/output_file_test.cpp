// The one writer every output goes through: atomic, and never over an input of the job, by
// whatever name the output reaches it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "poise/error.hpp"
#include "poise/output_file.hpp"
#include "error_of.hpp"
#include "test_paths.hpp"

using namespace poise;
namespace fs = std::filesystem;

namespace {

std::string contentOf(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::path(POISE_TEST_OUT) / "output_file" / name;
  fs::remove_all(d);
  fs::create_directories(d / "sub");
  return d;
}

// What is left beside the outputs: a failed or refused write leaves no temporary file.
size_t filesIn(const fs::path& d) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(d)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

ErrorCode codeOf(const std::function<void()>& f) { return errorOf(f).first; }

}  // namespace

TEST(OutputFile, ReplacesAnOutputAtomically) {
  const fs::path d = freshDir("replace");
  const std::string path = (d / "r.json").string();
  writeOutputFile(path, "first", {}, "the report");
  writeOutputFile(path, "second", {}, "the report");
  EXPECT_EQ(contentOf(path), "second");
  EXPECT_EQ(filesIn(d), 1u);
  EXPECT_EQ(codeOf([] { writeOutputFile("/nonexistent-dir/x.json", "x", {}, "the report"); }), ErrorCode::IoFailed);
  EXPECT_EQ(codeOf([] { writeOutputFile("", "x", {}, "the report"); }), ErrorCode::InvalidArgument);
  EXPECT_EQ(codeOf([&] { writeOutputFile((d / "sub").string(), "x", {}, "the report"); }), ErrorCode::IoFailed)
      << "a folder is not replaced";
  EXPECT_TRUE(fs::is_directory(d / "sub"));
}

TEST(OutputFile, RefusesTheInputByEveryNameThatReachesIt) {
  const fs::path d = freshDir("names");
  const fs::path input = d / "take.bvh";
  std::ofstream(input) << "HIERARCHY\n";
  fs::create_symlink(input, d / "link.bvh");
  fs::create_hard_link(input, d / "hard.bvh");
  InputFiles inputs(input.string());
  const fs::path cwd = fs::current_path();
  fs::current_path(d / "sub");
  const std::vector<std::string> names = {input.string(), "../take.bvh", "./../take.bvh", "../sub/../take.bvh",
                                          (d / "link.bvh").string(), (d / "hard.bvh").string()};
  for (const std::string& name : names) {
    try {
      writeOutputFile(name, "{}", inputs, "the report");
      ADD_FAILURE() << "wrote over the input as " << name;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::IoFailed) << name;
      EXPECT_NE(std::string(e.what()).find("it is the input file"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(inputs.inputAt(name).empty()) << name;
  }
  fs::current_path(cwd);
  EXPECT_EQ(contentOf(input), "HIERARCHY\n");
  EXPECT_EQ(filesIn(d), 3u) << "no temporary file left behind";
  // Another file is written, the input and its links stay as they were.
  writeOutputFile((d / "take.report.json").string(), "{}", inputs, "the report");
  EXPECT_EQ(contentOf(d / "link.bvh"), "HIERARCHY\n");
}

TEST(OutputFile, KnowsTheInputAfterTheProcessChangedDirectory) {
  const fs::path d = freshDir("cwd");
  std::ofstream(d / "take.bvh") << "HIERARCHY\n";
  const fs::path cwd = fs::current_path();
  fs::current_path(d);
  InputFiles inputs("take.bvh");  // recorded relative to the directory of its load
  fs::current_path(d / "sub");
  EXPECT_EQ(codeOf([&] { writeOutputFile((d / "take.bvh").string(), "{}", inputs, "the report"); }),
            ErrorCode::IoFailed);
  writeOutputFile("take.bvh", "{}", inputs, "the report");  // sub/take.bvh is not the input
  fs::current_path(cwd);
  EXPECT_EQ(contentOf(d / "take.bvh"), "HIERARCHY\n");
  EXPECT_EQ(contentOf(d / "sub" / "take.bvh"), "{}");
}

TEST(OutputFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path d = freshDir("failed");
  const fs::path existing = d / "existing.glb";
  std::ofstream(existing) << "old";
  // A file-size limit makes the write itself fail part way, as a full disk would.
  struct rlimit old_limit;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  struct rlimit small = old_limit;
  small.rlim_cur = 4096;
  void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const ErrorCode code = codeOf([&] { writeOutputFile(existing.string(), std::string(100000, 'x'), {}, "the export"); });
  setrlimit(RLIMIT_FSIZE, &old_limit);
  signal(SIGXFSZ, old_handler);
  EXPECT_EQ(code, ErrorCode::IoFailed);
  EXPECT_EQ(contentOf(existing), "old");
  EXPECT_EQ(filesIn(d), 1u);
}
