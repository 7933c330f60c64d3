// The threading rules poise.h states, exercised through the public C API only: separate
// contexts in separate threads at once, cancellation from the progress callback,
// destroying contexts while another thread solves, and imports in child processes started
// from several threads at once.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <string>
#include <thread>
#include <vector>

#include "poise.h"

namespace {

const char* clipPath() { return POISE_TEST_DATA "/cmu_01_01_jump.bvh"; }

// MUMPS's default ordering here, SCOTCH, draws random numbers. The solver adapter reseeds
// SCOTCH before every solve, but that does not make solves repeat: a second solve in one
// process differs in the last digits, under AddressSanitizer first solves in two threads
// differed, and two separate runs of the walk side by side took 144 and 155 iterations
// (docs/solver.md). PORD repeats in every case, so with it "the same result" below can mean
// bit for bit. Set before any thread starts (setenv is not thread-safe).
class DeterministicOrdering : public ::testing::Environment {
 public:
  void SetUp() override { setenv("POISE_MUMPS_ORDERING", "4", 1); }
};
const auto* const g_ordering = ::testing::AddGlobalTestEnvironment(new DeterministicOrdering);

// What one tiny solve produced, enough to compare two runs bit for bit.
struct Outcome {
  poise_status status = POISE_ERROR_INTERNAL;
  std::string error;
  std::string result_status;
  int32_t iterations = -1;
  double force_max_bw = -1.0;
  std::vector<double> trajectory, wrenches, contacts;
  std::vector<double> ragdoll;  // the three runs' RMS and the feedforward run's curve
};

// A short window with a small iteration cap: every step ends by its iteration limit, so
// the run is short but deterministic, and each run does identical work.
poise_cleanup_def tinyDef() {
  poise_cleanup_def def;
  poise_cleanup_def_default(&def);
  def.range_start = 0.0;
  def.range_end = 0.1;
  def.settings.max_iterations = 8;
  return def;
}

std::vector<double> readArray(poise_status (*get)(const poise_result*, double*, size_t, size_t*),
                              const poise_result* r) {
  size_t need = 0;
  if (get(r, nullptr, 0, &need) != POISE_OK) return {};
  std::vector<double> v(need);
  if (get(r, v.data(), v.size(), nullptr) != POISE_OK) return {};
  return v;
}

// Creates its own context, loads the default clip, solves, reads everything, destroys all.
Outcome solveInOwnContext() {
  Outcome o;
  poise_context* ctx = nullptr;
  if (poise_context_create(nullptr, &ctx) != POISE_OK) return o;
  poise_clip* clip = nullptr;
  o.status = poise_clip_load(ctx, clipPath(), nullptr, &clip);
  if (o.status == POISE_OK) {
    const poise_cleanup_def def = tinyDef();
    poise_result* result = nullptr;
    o.status = poise_clip_clean(clip, &def, &result);
    o.error = poise_last_error(ctx);
    if (result) {
      poise_result_info info;
      info.struct_size = sizeof info;
      if (poise_result_get_info(result, &info) == POISE_OK) {
        o.result_status = info.status;
        o.iterations = info.total_iterations;
        o.force_max_bw = info.force_max_bw;
      }
      o.trajectory = readArray(poise_result_get_trajectory, result);
      o.wrenches = readArray(poise_result_get_joint_wrenches, result);
      o.contacts = readArray(poise_result_get_contacts, result);
      // Ragdoll playback too: serialized inside, the same numbers from any thread.
      poise_validation_info vi;
      vi.struct_size = sizeof vi;
      if (poise_result_validate(result, nullptr, &vi) == POISE_OK) {
        for (const poise_ragdoll_run& r : vi.runs) o.ragdoll.push_back(r.tracking_rms_mm);
        size_t n = 0;
        poise_result_get_tracking_curve(result, POISE_RAGDOLL_CLEANED_FF, nullptr, 0, &n);
        std::vector<double> curve(n);
        poise_result_get_tracking_curve(result, POISE_RAGDOLL_CLEANED_FF, curve.data(), n, nullptr);
        o.ragdoll.insert(o.ragdoll.end(), curve.begin(), curve.end());
      }
    }
  }
  poise_context_destroy(ctx);
  return o;
}

void expectSame(const Outcome& a, const Outcome& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.result_status, b.result_status);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.force_max_bw, b.force_max_bw);
  // Bitwise: the same work on the same data must give the same numbers.
  EXPECT_EQ(a.trajectory, b.trajectory);
  EXPECT_EQ(a.wrenches, b.wrenches);
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_EQ(a.ragdoll, b.ragdoll);
}

TEST(CapiThreading, TwoContextsInTwoThreadsMatchSequentialRuns) {
  const Outcome first = solveInOwnContext();
  ASSERT_EQ(first.status, POISE_ERROR_SOLVER_FAILED) << first.error;  // iteration cap, by design
  ASSERT_EQ(first.result_status, "max_iterations");
  ASSERT_EQ(first.trajectory.size(), size_t{7} * 20 * 7);
  ASSERT_GT(first.iterations, 0);
  ASSERT_EQ(first.ragdoll.size(), size_t{3} + 6);  // three runs, then frames 1..6 of 0..6

  Outcome a, b;
  std::thread ta([&] { a = solveInOwnContext(); });
  std::thread tb([&] { b = solveInOwnContext(); });
  ta.join();
  tb.join();
  expectSame(first, a);
  expectSame(first, b);
}

struct CancelProbe {
  int cancel_at = 3;         // iteration at which the callback asks to stop
  int calls = 0;
  int calls_after_cancel = 0;
  bool cancelled = false;
  int last_iteration = -1;
};

int32_t cancelAt(void* user, const poise_progress* p) {
  auto* probe = static_cast<CancelProbe*>(user);
  ++probe->calls;
  if (probe->cancelled) {
    ++probe->calls_after_cancel;
    return 1;
  }
  probe->last_iteration = p->iteration;
  if (p->iteration >= probe->cancel_at) probe->cancelled = true;
  return probe->cancelled ? 1 : 0;
}

TEST(CapiThreading, CancelFromTheCallbackStopsWithinOneIterationAndKeepsTheBestPoint) {
  poise_context* ctx = nullptr;
  ASSERT_EQ(poise_context_create(nullptr, &ctx), POISE_OK);
  poise_clip* clip = nullptr;
  ASSERT_EQ(poise_clip_load(ctx, clipPath(), nullptr, &clip), POISE_OK);
  size_t ref_size = 0;
  ASSERT_EQ(poise_clip_get_reference(clip, nullptr, 0, &ref_size), POISE_OK);
  std::vector<double> reference(ref_size);
  ASSERT_EQ(poise_clip_get_reference(clip, reference.data(), reference.size(), nullptr), POISE_OK);

  CancelProbe probe;
  poise_cleanup_def def;
  poise_cleanup_def_default(&def);
  def.range_start = 0.0;
  def.range_end = 0.1;
  def.progress = cancelAt;
  def.progress_user_data = &probe;
  poise_result* result = nullptr;
  EXPECT_EQ(poise_clip_clean(clip, &def, &result), POISE_ERROR_CANCELLED);
  EXPECT_NE(std::string(poise_last_error(ctx)).find("cancelled"), std::string::npos) << poise_last_error(ctx);
  EXPECT_TRUE(probe.cancelled);
  EXPECT_EQ(probe.calls_after_cancel, 0);       // no further iteration reported
  EXPECT_EQ(probe.last_iteration, probe.cancel_at);
  EXPECT_EQ(probe.calls, probe.cancel_at);  // iterations 1..cancel_at, then stop, no last call
  ASSERT_NE(result, nullptr);

  poise_result_info info;
  info.struct_size = sizeof info;
  ASSERT_EQ(poise_result_get_info(result, &info), POISE_OK);
  EXPECT_STREQ(info.status, "cancelled");
  EXPECT_EQ(info.solved, 0);
  EXPECT_EQ(info.step_count, 1);  // the continuation stopped too, not only its first step
  EXPECT_EQ(info.total_iterations, probe.cancel_at);
  EXPECT_TRUE(std::isfinite(info.force_max_bw));

  // The best point is there: finite, unit quaternions, and moved away from the reference
  // the solve started from (the first frames of the clip).
  std::vector<double> x = readArray(poise_result_get_trajectory, result);
  ASSERT_EQ(x.size(), size_t{7} * 20 * 7);
  double moved = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    ASSERT_TRUE(std::isfinite(x[i]));
    moved = std::max(moved, std::abs(x[i] - reference[i]));
  }
  for (size_t k = 0; k < x.size(); k += 7) {
    const double n = x[k + 3] * x[k + 3] + x[k + 4] * x[k + 4] + x[k + 5] * x[k + 5] + x[k + 6] * x[k + 6];
    EXPECT_NEAR(n, 1.0, 1e-6);
  }
  EXPECT_GT(moved, 1e-6);
  EXPECT_EQ(poise_result_destroy(result), POISE_OK);
  EXPECT_EQ(poise_context_destroy(ctx), POISE_OK);
}

TEST(CapiThreading, DestroyingIdleContextsWhileAnotherThreadSolvesIsSafe) {
  std::atomic<bool> solving{true};
  Outcome solo;
  std::thread solver([&] {
    solo = solveInOwnContext();
    solving = false;
  });
  // Meanwhile: contexts with clips and a forged handle come and go on this thread.
  int cycles = 0;
  do {
    poise_context* ctx = nullptr;
    ASSERT_EQ(poise_context_create(nullptr, &ctx), POISE_OK);
    poise_clip* clip = nullptr;
    ASSERT_EQ(poise_clip_load(ctx, clipPath(), nullptr, &clip), POISE_OK);
    poise_rig_info rig;
    rig.struct_size = sizeof rig;
    EXPECT_EQ(poise_clip_get_rig(clip, &rig), POISE_OK);
    EXPECT_EQ(poise_context_destroy(ctx), POISE_OK);  // takes the clip with it
    EXPECT_EQ(poise_clip_get_rig(clip, &rig), POISE_ERROR_INVALID_HANDLE);
    EXPECT_EQ(poise_context_destroy(ctx), POISE_ERROR_INVALID_HANDLE);
    ++cycles;
  } while (solving || cycles < 2);
  solver.join();
  EXPECT_EQ(solo.result_status, "max_iterations") << solo.error;
  EXPECT_EQ(solo.trajectory.size(), size_t{7} * 20 * 7);
  // The solve itself was not disturbed: the same as a run alone.
  expectSame(solveInOwnContext(), solo);
}

// The reference poses of the default clip, read by ctx from the file or from a buffer.
std::vector<double> referenceOf(poise_context* ctx, bool from_memory) {
  poise_clip* clip = nullptr;
  poise_status s;
  if (from_memory) {
    std::ifstream f(clipPath(), std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string bytes = ss.str();
    s = poise_clip_load_memory(ctx, bytes.data(), bytes.size(), "bvh", nullptr, &clip);
  } else {
    s = poise_clip_load(ctx, clipPath(), nullptr, &clip);
  }
  if (s != POISE_OK) return {};
  size_t n = 0;
  std::vector<double> v;
  if (poise_clip_get_reference(clip, nullptr, 0, &n) == POISE_OK) {
    v.resize(n);
    poise_clip_get_reference(clip, v.data(), n, nullptr);
  }
  poise_clip_destroy(clip);
  return v;
}

int openFds() {
  int n = 0;
  DIR* d = opendir("/proc/self/fd");
  while (d && readdir(d)) ++n;
  if (d) closedir(d);
  return n;
}

// Each thread's loads spawn their own worker while the other threads' run: the same poses
// as a load in this process, and no fd or child left behind.
TEST(CapiThreading, ImportsInChildProcessesFromFourThreadsMatchAnInProcessImport) {
  poise_context_def def;
  poise_context_def_default(&def);
  def.import_isolation = POISE_IMPORT_IN_PROCESS;
  poise_context* in_process = nullptr;
  ASSERT_EQ(poise_context_create(&def, &in_process), POISE_OK);
  const std::vector<double> expected = referenceOf(in_process, false);
  poise_context_destroy(in_process);
  ASSERT_EQ(expected.size(), size_t{108} * 20 * 7);
  const int fds = openFds();
  constexpr int kThreads = 4, kLoads = 6;
  std::vector<int> same(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      poise_context* ctx = nullptr;
      if (poise_context_create(nullptr, &ctx) != POISE_OK) return;  // the default: child process
      for (int k = 0; k < kLoads; ++k) same[t] += referenceOf(ctx, (k + t) % 2 == 1) == expected;
      poise_context_destroy(ctx);
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(same[t], kLoads) << "thread " << t;
  EXPECT_EQ(openFds(), fds);
  int status = 0;
  EXPECT_EQ(waitpid(-1, &status, WNOHANG), -1) << "a child is left";
}

}  // namespace
