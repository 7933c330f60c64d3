// poise-import-worker: reads one animation file for a Poise process (isolated_import.cpp),
// writes the scene or the error to stdout (scene_wire.hpp) and exits. A hostile file may crash
// it, hang it or exhaust its memory: the process that started it only sees an error.
//
//   poise-import-worker --file PATH
//   poise-import-worker --memory FORMAT_HINT SIZE      (SIZE bytes of the file on stdin)
//
// Test only: POISE_IMPORT_WORKER_FAULT=segv|abort|hang|garbage|oom makes it fail on purpose
// where the read would run (a null write, abort(), a sleep past any time limit, a reply with
// one byte flipped, allocations until the address-space limit stops them).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "poise/error.hpp"
#include "poise/importers/source_scene.hpp"
#include "scene_wire.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define POISE_WORKER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POISE_WORKER_ASAN 1
#endif
#endif

using namespace poise;

namespace {

constexpr uint64_t kGiB = uint64_t{1} << 30;

// Only fds 0-2 are meant for the worker; whatever else a spawner let through is closed.
void closeInheritedFds() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  if (close_range(3, ~0u, 0) == 0) return;
#endif
  const long max = std::min(sysconf(_SC_OPEN_MAX), 65536L);
  for (int fd = 3; fd < max; ++fd) close(fd);
}

// Address space: 8 GiB, or half the physical memory when that is less. Reading the largest
// files we have peaks far below 1 GiB; a reader that runs away on a hostile file fails an
// allocation here (reported as ImportFailed) before it can push the machine, and the editor
// on it, into swap or the OOM killer. AddressSanitizer reserves terabytes of shadow address
// space, so its builds go without.
uint64_t addressSpaceLimit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  uint64_t limit = 8 * kGiB;
  if (pages > 0 && page > 0) limit = std::min(limit, std::max(kGiB, uint64_t(pages) * uint64_t(page) / 2));
  return limit;
}

void lower(int resource, uint64_t value) {
  rlimit r{};
  if (getrlimit(resource, &r) != 0) return;
  const rlim_t v = static_cast<rlim_t>(value);
  if (r.rlim_max == RLIM_INFINITY || r.rlim_max > v) r.rlim_max = v;
  r.rlim_cur = r.rlim_max;
  setrlimit(resource, &r);
}

void limitSelf() {
  lower(RLIMIT_CORE, 0);  // no core file holding a hostile file's bytes
#ifndef POISE_WORKER_ASAN
  lower(RLIMIT_AS, addressSpaceLimit());
#endif
#ifdef __linux__
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // a host killed mid-import takes its worker along
#endif
}

bool readAll(int fd, std::string& out, size_t size) {
  out.resize(size);
  size_t got = 0;
  while (got < size) {
    const ssize_t k = read(fd, &out[got], size - got);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    got += static_cast<size_t>(k);
  }
  return true;
}

bool writeAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t k = write(fd, bytes.data() + done, bytes.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    done += static_cast<size_t>(k);
  }
  return true;
}

int* volatile g_nowhere = nullptr;

// POISE_IMPORT_WORKER_FAULT: the faults the isolation tests provoke.
void injectFault(const std::string& fault) {
  if (fault == "segv") {
    *g_nowhere = 1;
  } else if (fault == "abort") {
    std::abort();
  } else if (fault == "hang") {
    for (;;) sleep(3600);
  } else if (fault == "oom") {
    std::vector<std::unique_ptr<char[]>> blocks;
    for (int i = 0; i < 256; ++i) blocks.emplace_back(new char[kGiB / 4]);  // untouched: address space only
    throw Error(ErrorCode::Internal, "POISE_IMPORT_WORKER_FAULT=oom: 64 GiB allocated, no limit stopped it");
  }
}

}  // namespace

int main(int argc, char** argv) {
  closeInheritedFds();
  // The reply goes to a private copy of stdout; fd 1 itself becomes stderr, so that anything
  // a library prints can never mix into the reply.
  const int reply = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  limitSelf();

  const std::string mode = argc > 1 ? argv[1] : "";
  const bool file = mode == "--file" && argc == 3;
  const bool memory = mode == "--memory" && argc == 4;
  if (reply < 0 || (!file && !memory)) {
    std::fprintf(stderr, "usage: poise-import-worker --file PATH | --memory FORMAT_HINT SIZE (SIZE bytes on stdin)\n"
                         "Poise starts it to read animation files; it is not meant to be run by hand.\n");
    return 2;
  }
  const std::string what = file ? "'" + std::string(argv[2]) + "'" : "the buffer";
  const char* fault_env = std::getenv("POISE_IMPORT_WORKER_FAULT");
  const std::string fault = fault_env ? fault_env : "";
  std::string out;
  try {
    std::string bytes;
    if (memory) {
      char* end = nullptr;
      const unsigned long long size = std::strtoull(argv[3], &end, 10);
      if (!end || *end || !readAll(STDIN_FILENO, bytes, static_cast<size_t>(size)))
        throw Error(ErrorCode::Internal, "the import worker did not receive the buffer it was promised");
    }
    injectFault(fault);
    const SourceScene scene = file ? readScene(argv[2]) : readSceneFromMemory(bytes.data(), bytes.size(), argv[2]);
    out = encodeScene(scene);
  } catch (const Error& e) {
    out = encodeError(e.code(), e.what());
  } catch (const std::bad_alloc&) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.1f GiB", static_cast<double>(addressSpaceLimit()) / kGiB);
    out = encodeError(ErrorCode::ImportFailed, "cannot read " + what + ": the file reader ran out of memory (its " +
                                                   "address space is limited to " + limit + ")");
  } catch (const std::exception& e) {
    out = encodeError(ErrorCode::Internal, std::string("internal error: ") + e.what());
  }
  if (fault == "garbage") out[out.size() / 2] ^= 0x5a;
  return writeAll(reply, out) ? 0 : 3;
}
