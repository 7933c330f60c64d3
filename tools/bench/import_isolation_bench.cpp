// Benchmark (not a test): what reading files in a child process costs. Times poise_clip_load
// and poise_scene_load with POISE_IMPORT_CHILD_PROCESS against POISE_IMPORT_IN_PROCESS, the
// two interleaved (the order alternating per run) so that load on the machine falls on
// both, and prints the medians of the wall time and of the CPU time (this process's and its
// reaped children's, i.e. the worker's: less sensitive to a shared machine). Uses the public
// C API only. OPENBLAS_NUM_THREADS=1 keeps OpenBLAS's spinning threads off the worker's core.
// usage: poise_import_isolation_bench [-n RUNS] FILE...
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "poise.h"

namespace {

using Clock = std::chrono::steady_clock;

poise_context* context(int32_t isolation) {
  poise_context_def def;
  poise_context_def_default(&def);
  def.import_isolation = isolation;
  poise_context* ctx = nullptr;
  if (poise_context_create(&def, &ctx) != POISE_OK) {
    std::fprintf(stderr, "poise_context_create: %s\n", poise_last_error(nullptr));
    std::exit(1);
  }
  return ctx;
}

double cpuMs() {
  double ms = 0.0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    ms += 1e3 * (u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-3 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return ms;
}

struct Times {
  std::vector<double> wall, cpu;
};

// One load's wall and CPU milliseconds; exits on failure (timing a failing load means nothing).
void timeLoad(poise_context* ctx, const char* path, bool clip, Times* t = nullptr) {
  const double c0 = cpuMs();
  const auto t0 = Clock::now();
  poise_status s;
  if (clip) {
    poise_clip* c = nullptr;
    s = poise_clip_load(ctx, path, nullptr, &c);
    poise_clip_destroy(c);
  } else {
    poise_scene* sc = nullptr;
    s = poise_scene_load(ctx, path, &sc);
    poise_scene_destroy(sc);
  }
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  const double cpu = cpuMs() - c0;
  if (s != POISE_OK) {
    std::fprintf(stderr, "%s: %s\n", path, poise_last_error(ctx));
    std::exit(1);
  }
  if (t) {
    t->wall.push_back(ms);
    t->cpu.push_back(cpu);
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 10;
  std::vector<const char*> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-n") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else files.push_back(argv[i]);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [-n RUNS] FILE...\n", argv[0]);
    return 2;
  }
  poise_context* child = context(POISE_IMPORT_CHILD_PROCESS);
  poise_context* in_process = context(POISE_IMPORT_IN_PROCESS);
  std::printf("| file | KiB | call | wall in process / ms | wall child process / ms | wall cost / ms | "
              "CPU in process / ms | CPU child process / ms |\n|---|---|---|---|---|---|---|---|\n");
  for (const char* path : files) {
    std::FILE* f = std::fopen(path, "rb");
    long bytes = 0;
    if (f && std::fseek(f, 0, SEEK_END) == 0) bytes = std::ftell(f);
    if (f) std::fclose(f);
    std::string name = path;
    name = name.substr(name.find_last_of('/') + 1);
    for (bool clip : {true, false}) {
      timeLoad(child, path, clip);  // warm: page cache, lazy binding
      timeLoad(in_process, path, clip);
      Times c, p;
      for (int r = 0; r < runs; ++r) {
        if (r % 2) {
          timeLoad(child, path, clip, &c);
          timeLoad(in_process, path, clip, &p);
        } else {
          timeLoad(in_process, path, clip, &p);
          timeLoad(child, path, clip, &c);
        }
      }
      std::printf("| %s | %ld | %s | %.1f | %.1f | %+.1f | %.1f | %.1f |\n", name.c_str(), bytes / 1024,
                  clip ? "poise_clip_load" : "poise_scene_load", median(p.wall), median(c.wall),
                  median(c.wall) - median(p.wall), median(p.cpu), median(c.cpu));
    }
  }
  std::printf("\nmedians of %d runs each, interleaved\n", runs);
  poise_context_destroy(child);
  poise_context_destroy(in_process);
  return 0;
}
