// Reading files in a child process (POISE_IMPORT_CHILD_PROCESS, the default), through the
// public C API only: a file reader that crashes, aborts, hangs or replies garbage fails the
// load with POISE_ERROR_IMPORT_FAILED while this process lives on, its context stays usable,
// and no fd or child process is left behind. The faults are provoked in the worker with
// POISE_IMPORT_WORKER_FAULT (read by poise-import-worker only); a BVH file that crashes
// assimp's reader shows the real thing.
#include <gtest/gtest.h>
#include <dirent.h>
#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "poise.h"

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;  // ASan turns a SIGSEGV into its report and exit status 1
#else
constexpr bool kAsan = false;
#endif

std::string clipPath() { return POISE_TEST_DATA "/cmu_01_01_jump.bvh"; }

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int openFds() {
  int n = 0;
  DIR* d = opendir("/proc/self/fd");
  if (!d) return -1;
  while (dirent* e = readdir(d))
    if (e->d_name[0] != '.') ++n;
  closedir(d);
  return n - 1;  // the directory's own fd
}

// No child of this process is left, running or zombie.
bool noChildren() {
  int status = 0;
  return waitpid(-1, &status, WNOHANG) == -1 && errno == ECHILD;
}

// Sets an environment variable for one scope (this binary runs its tests on one thread).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_) setenv(name_, old_.c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

poise_context* makeContext(int32_t isolation) {
  poise_context_def def;
  poise_context_def_default(&def);
  def.import_isolation = isolation;
  poise_context* ctx = nullptr;
  EXPECT_EQ(poise_context_create(&def, &ctx), POISE_OK);
  return ctx;
}

struct Load {
  poise_status status = POISE_ERROR_INTERNAL;
  std::string error;
};

Load loadFile(poise_context* ctx, const std::string& path) {
  poise_clip* clip = nullptr;
  Load l;
  l.status = poise_clip_load(ctx, path.c_str(), nullptr, &clip);
  l.error = poise_last_error(ctx);
  poise_clip_destroy(clip);
  return l;
}

Load loadMemory(poise_context* ctx, const std::string& bytes, const char* hint) {
  poise_clip* clip = nullptr;
  Load l;
  l.status = poise_clip_load_memory(ctx, bytes.data(), bytes.size(), hint, nullptr, &clip);
  l.error = poise_last_error(ctx);
  poise_clip_destroy(clip);
  return l;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The good load that must work after any failure.
void expectContextUsable(poise_context* ctx) {
  const Load ok = loadFile(ctx, clipPath());
  EXPECT_EQ(ok.status, POISE_OK) << ok.error;
}

struct Fault {
  const char* name;
  const char* expected;  // in the message
};

void PrintTo(const Fault& f, std::ostream* os) { *os << f.name; }  // the test's name in ctest

class WorkerFault : public ::testing::TestWithParam<Fault> {};

TEST_P(WorkerFault, FailsTheLoadNotTheProcess) {
  const Fault f = GetParam();
  if (kAsan && std::strcmp(f.name, "oom") == 0) GTEST_SKIP() << "ASan builds run the worker without an address-space limit";
  poise_context* ctx = makeContext(POISE_IMPORT_CHILD_PROCESS);
  const int fds = openFds();
  {
    ScopedEnv fault("POISE_IMPORT_WORKER_FAULT", f.name);
    ScopedEnv limit("POISE_IMPORT_TIMEOUT_S", "2");
    const Load file = loadFile(ctx, clipPath());
    EXPECT_EQ(file.status, POISE_ERROR_IMPORT_FAILED) << file.error;
    EXPECT_TRUE(has(file.error, "poise_clip_load: cannot read '" + clipPath() + "'")) << file.error;
    const std::string expected = kAsan && std::strcmp(f.name, "segv") == 0 ? "exit status 1" : f.expected;
    EXPECT_TRUE(has(file.error, expected)) << file.error;
    if (std::strcmp(f.name, "oom") != 0) {
      EXPECT_TRUE(has(file.error, "Poise's process was not affected")) << file.error;
    }
    const Load memory = loadMemory(ctx, readBytes(clipPath()), "bvh");
    EXPECT_EQ(memory.status, POISE_ERROR_IMPORT_FAILED) << memory.error;
    EXPECT_TRUE(has(memory.error, "poise_clip_load_memory: cannot read the buffer")) << memory.error;
    EXPECT_TRUE(has(memory.error, expected)) << memory.error;
    poise_scene* scene = nullptr;
    EXPECT_EQ(poise_scene_load(ctx, clipPath().c_str(), &scene), POISE_ERROR_IMPORT_FAILED);
    EXPECT_TRUE(has(poise_last_error(ctx), expected)) << poise_last_error(ctx);
    EXPECT_EQ(scene, nullptr);
  }
  expectContextUsable(ctx);
  EXPECT_EQ(openFds(), fds);
  EXPECT_TRUE(noChildren());
  poise_context_destroy(ctx);
}

INSTANTIATE_TEST_SUITE_P(Faults, WorkerFault,
                         ::testing::Values(Fault{"segv", "the file reader crashed (signal 11, Segmentation fault)"},
                                           Fault{"abort", "the file reader crashed (signal 6, Aborted)"},
                                           Fault{"hang", "the file reader took longer than 2 s and was stopped"},
                                           Fault{"garbage", "reply is unusable (the import worker's reply is malformed"},
                                           Fault{"oom", "the file reader ran out of memory"}),
                         [](const ::testing::TestParamInfo<Fault>& i) { return std::string(i.param.name); });

// A worker that ends at once, reading nothing, while this process still has most of a large
// buffer to send: the send fails (no SIGPIPE, whose default would end this process) and the
// load says the reader ended without a reply.
TEST(CapiIsolation, AWorkerThatStopsReadingCostsNoSignalAndNoBlock) {
  signal(SIGPIPE, SIG_DFL);
  poise_context* ctx = makeContext(POISE_IMPORT_CHILD_PROCESS);
  const int fds = openFds();
  {
    ScopedEnv worker("POISE_IMPORT_WORKER", "/bin/true");
    const Load l = loadMemory(ctx, std::string(size_t{64} << 20, ' '), "bvh");
    EXPECT_EQ(l.status, POISE_ERROR_IMPORT_FAILED) << l.error;
    EXPECT_TRUE(has(l.error, "the file reader ended (exit status 0) without a complete reply")) << l.error;
  }
  {
    ScopedEnv worker("POISE_IMPORT_WORKER", "/bin/false");
    const Load l = loadFile(ctx, clipPath());
    EXPECT_TRUE(has(l.error, "(exit status 1) without a complete reply")) << l.error;
  }
  expectContextUsable(ctx);
  EXPECT_EQ(openFds(), fds);
  EXPECT_TRUE(noChildren());
  poise_context_destroy(ctx);
}

TEST(CapiIsolation, AMissingWorkerIsUnavailableAndSaysWhereAndHowToOptOut) {
  poise_context* child = makeContext(POISE_IMPORT_CHILD_PROCESS);
  poise_context* in_process = makeContext(POISE_IMPORT_IN_PROCESS);
  {
    ScopedEnv worker("POISE_IMPORT_WORKER", "/nonexistent/poise-import-worker");
    const Load l = loadFile(child, clipPath());
    EXPECT_EQ(l.status, POISE_ERROR_UNAVAILABLE) << l.error;
    EXPECT_TRUE(has(l.error, "/nonexistent/poise-import-worker")) << l.error;
    EXPECT_TRUE(has(l.error, "POISE_IMPORT_IN_PROCESS")) << l.error;
    EXPECT_EQ(loadFile(in_process, clipPath()).status, POISE_OK);  // needs no worker
  }
  expectContextUsable(child);
  poise_context_destroy(child);
  poise_context_destroy(in_process);
}

// A host that set SIGCHLD to SIG_IGN: its children reap themselves and waitpid has no status
// to give; a complete reply still counts, and a crash is still a failed load.
TEST(CapiIsolation, AHostIgnoringSigchldStillGetsScenesAndErrors) {
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGCHLD, &ignore, &old);
  poise_context* ctx = makeContext(POISE_IMPORT_CHILD_PROCESS);
  expectContextUsable(ctx);
  {
    ScopedEnv fault("POISE_IMPORT_WORKER_FAULT", "segv");
    const Load l = loadFile(ctx, clipPath());
    EXPECT_EQ(l.status, POISE_ERROR_IMPORT_FAILED) << l.error;
    EXPECT_TRUE(has(l.error, "without a complete reply") || has(l.error, "crashed")) << l.error;
  }
  expectContextUsable(ctx);
  poise_context_destroy(ctx);
  sigaction(SIGCHLD, &old, nullptr);
  EXPECT_TRUE(noChildren());
}

struct ClipData {
  poise_status status = POISE_ERROR_INTERNAL;
  std::string error;
  poise_clip_info info{};
  std::vector<double> reference;
};

ClipData clipData(poise_context* ctx, const std::string* bytes) {
  ClipData d;
  poise_clip* clip = nullptr;
  d.status = bytes ? poise_clip_load_memory(ctx, bytes->data(), bytes->size(), "bvh", nullptr, &clip)
                   : poise_clip_load(ctx, clipPath().c_str(), nullptr, &clip);
  d.error = poise_last_error(ctx);
  if (d.status != POISE_OK) return d;
  d.info.struct_size = sizeof d.info;
  EXPECT_EQ(poise_clip_get_info(clip, &d.info), POISE_OK);
  size_t n = 0;
  EXPECT_EQ(poise_clip_get_reference(clip, nullptr, 0, &n), POISE_OK);
  d.reference.resize(n);
  EXPECT_EQ(poise_clip_get_reference(clip, d.reference.data(), n, nullptr), POISE_OK);
  poise_clip_destroy(clip);
  return d;
}

TEST(CapiIsolation, InProcessAndChildProcessGiveTheSameClip) {
  poise_context* child = makeContext(POISE_IMPORT_CHILD_PROCESS);
  poise_context* in_process = makeContext(POISE_IMPORT_IN_PROCESS);
  const std::string bytes = readBytes(clipPath());
  for (const std::string* b : {static_cast<const std::string*>(nullptr), &bytes}) {
    const ClipData a = clipData(child, b), c = clipData(in_process, b);
    ASSERT_EQ(a.status, POISE_OK) << a.error;
    ASSERT_EQ(c.status, POISE_OK) << c.error;
    EXPECT_EQ(a.info.frame_count, 108);
    EXPECT_EQ(a.info.frame_count, c.info.frame_count);
    EXPECT_EQ(a.info.source_bone_count, c.info.source_bone_count);
    EXPECT_EQ(a.info.unmapped_bone_count, c.info.unmapped_bone_count);
    EXPECT_EQ(a.info.animation_count, c.info.animation_count);
    EXPECT_EQ(a.info.mesh_count, c.info.mesh_count);
    EXPECT_EQ(std::memcmp(&a.info, &c.info, sizeof a.info), 0) << "every field of poise_clip_info, bitwise";
    ASSERT_EQ(a.reference.size(), c.reference.size());
    EXPECT_EQ(std::memcmp(a.reference.data(), c.reference.data(), a.reference.size() * sizeof(double)), 0)
        << "reference poses, bitwise";
  }
  poise_context_destroy(child);
  poise_context_destroy(in_process);
}

// assimp 5.2's BVH reader keeps a reference into its node list across the recursive read of
// the children, which grows the list: a CHANNELS line after five nested JOINTs writes
// through a dangling reference. Read in-process this file takes the process down (SIGSEGV
// reading it from memory in `poise`'s process, a bad_alloc or worse elsewhere: the heap
// decides); read by the worker it is a failed load.
const char kBvhUseAfterFree[] =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "OFFSET 0 0 0\n"
    "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "JOINT A\n{\nJOINT B\n{\nJOINT C\n{\nJOINT D\n{\nJOINT E\n{\n"
    "End Site\n{\nOFFSET 0 1 0\n}\n"
    "}\n}\n}\n}\n}\n"
    "CHANNELS 3 Zrotation Xrotation Yrotation\n";

TEST(CapiIsolation, ABvhThatCrashesAssimpFailsTheLoadOnly) {
  poise_context* ctx = makeContext(POISE_IMPORT_CHILD_PROCESS);
  const int fds = openFds();
  const std::string path = std::string(POISE_TEST_OUT) + "/isolation_bvh_use_after_free.bvh";
  {
    std::ofstream(path, std::ios::binary) << kBvhUseAfterFree;
  }
  const Load file = loadFile(ctx, path);
  EXPECT_EQ(file.status, POISE_ERROR_IMPORT_FAILED) << file.error;
  EXPECT_TRUE(has(file.error, "cannot read '" + path + "'")) << file.error;
  const Load memory = loadMemory(ctx, kBvhUseAfterFree, "bvh");
  EXPECT_EQ(memory.status, POISE_ERROR_IMPORT_FAILED) << memory.error;
  poise_scene* scene = nullptr;
  EXPECT_EQ(poise_scene_load_memory(ctx, kBvhUseAfterFree, sizeof kBvhUseAfterFree - 1, "bvh", &scene),
            POISE_ERROR_IMPORT_FAILED);
  std::printf("file: %s\nmemory: %s\n", file.error.c_str(), memory.error.c_str());
  expectContextUsable(ctx);
  EXPECT_EQ(openFds(), fds);
  EXPECT_TRUE(noChildren());
  poise_context_destroy(ctx);
  std::remove(path.c_str());
}

TEST(CapiIsolation, AnUnusableTimeLimitIsTheDefault) {
  poise_context* ctx = makeContext(POISE_IMPORT_CHILD_PROCESS);
  for (const char* bad : {"0", "-3", "abc", "nan", ""}) {
    ScopedEnv limit("POISE_IMPORT_TIMEOUT_S", bad);
    expectContextUsable(ctx);
  }
  poise_context_destroy(ctx);
}

}  // namespace
