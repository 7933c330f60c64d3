// `poise batch`'s progress on stderr: a bar on a terminal, a line per clip otherwise, JSON
// lines with --progress json, nothing with --progress none.
#pragma once
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "batch_rows.hpp"
#include "json_text.hpp"

namespace poise_cli {

class Progress {
 public:
  Progress(ProgressMode mode, size_t total) : mode_(mode), total_(total) {
    if (mode_ == ProgressMode::Auto) mode_ = isatty(STDERR_FILENO) ? ProgressMode::Bar : ProgressMode::None;
    plain_ = mode == ProgressMode::Auto && mode_ == ProgressMode::None;
  }
  void started(const Row& r) {
    if (mode_ == ProgressMode::Json)
      std::fprintf(stderr, "{\"event\": \"start\", \"clip\": %s%s}\n", jsonString(r.clip).c_str(),
                   r.host.empty() ? "" : (", \"host\": " + jsonString(r.host)).c_str());
  }
  void finished(const Row& r, size_t done, size_t failed, size_t running) {
    if (mode_ == ProgressMode::Json) {
      std::fprintf(stderr,
                   "{\"event\": \"%s\", \"clip\": %s, \"status\": %s, \"ok\": %s, \"done\": %zu, \"total\": %zu, "
                   "\"failed\": %zu}\n",
                   r.skipped ? "skip" : "done", jsonString(r.clip).c_str(), jsonString(r.status).c_str(),
                   r.ok ? "true" : "false", done, total_, failed);
    } else if (plain_) {
      std::fprintf(stderr, "poise batch: [%zu/%zu] %s: %s%s\n", done, total_, r.clip.c_str(), r.status.c_str(),
                   r.skipped ? " (skipped: report exists)" : "");
    } else if (mode_ == ProgressMode::Bar) {
      bar(done, failed, running);
    }
    std::fflush(stderr);
  }
  void tick(size_t done, size_t failed, size_t running) {
    if (mode_ == ProgressMode::Bar) bar(done, failed, running);
  }
  void end(size_t done, size_t failed) {
    if (mode_ == ProgressMode::Bar) std::fprintf(stderr, "\n");
    if (mode_ == ProgressMode::Json)
      std::fprintf(stderr, "{\"event\": \"end\", \"done\": %zu, \"total\": %zu, \"failed\": %zu}\n", done, total_,
                   failed);
    std::fflush(stderr);
  }

 private:
  void bar(size_t done, size_t failed, size_t running) {
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done / total_) : width;
    const double s = std::chrono::duration<double>(Clock::now() - t0_).count();
    std::fprintf(stderr, "\r[%s%s] %zu/%zu done, %zu failed, %zu running, %.0f s ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total_, failed, running, s);
    std::fflush(stderr);
  }
  ProgressMode mode_;
  size_t total_;
  bool plain_ = false;
  Clock::time_point t0_ = Clock::now();
};

}  // namespace poise_cli
