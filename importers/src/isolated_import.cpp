// The parent's side of the import worker: find it, posix_spawn it with a socket as its
// stdin/stdout and a pipe as its stderr, send the buffer while reading the reply (poll, so
// neither side can block the other), bound the time, reap it, and turn a crash into an Error.
#include "poise/importers/isolated_import.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "format_sniff.hpp"
#include "poise/error.hpp"
#include "scene_wire.hpp"

extern char** environ;

namespace poise {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kDefaultTimeLimit = 120.0;  // seconds; a real file takes well under one
constexpr size_t kStderrKept = 2048;         // bytes of the worker's stderr kept for messages
constexpr const char* kOptOut =
    "; to read files inside this process instead, create the context with import_isolation = "
    "POISE_IMPORT_IN_PROCESS (the poise command: --import-in-process)";

const char kAnchor = 0;  // an address inside whichever binary holds this code, for dladdr

std::string errnoText(int e) { return std::generic_category().message(e); }

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd_ = o.fd_;
      o.fd_ = -1;
    }
    return *this;
  }
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

double timeLimit() {
  const char* v = std::getenv("POISE_IMPORT_TIMEOUT_S");
  if (v && *v) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (end && !*end && s > 0.0 && std::isfinite(s)) return s;
  }
  return kDefaultTimeLimit;
}

std::string secondsText(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// strsignal() is not thread-safe; the signals a reader dies of, named.
std::string signalText(int sig) {
  const char* name = sig == SIGSEGV   ? "Segmentation fault"
                     : sig == SIGABRT ? "Aborted"
                     : sig == SIGBUS  ? "Bus error"
                     : sig == SIGFPE  ? "Floating point exception"
                     : sig == SIGILL  ? "Illegal instruction"
                     : sig == SIGKILL ? "Killed (the system may have run out of memory)"
                     : sig == SIGXCPU ? "CPU time limit exceeded"
                     : sig == SIGTERM ? "Terminated"
                     : sig == SIGINT  ? "Interrupt"
                     : sig == SIGPIPE ? "Broken pipe"
                     : sig == SIGTRAP ? "Trace/breakpoint trap"
                                      : nullptr;
  return "signal " + std::to_string(sig) + (name ? std::string(", ") + name : std::string());
}

// The last line the worker wrote to stderr (an assert's message, a sanitizer's report), made
// printable: it goes into an error message.
std::string lastWords(const std::string& err) {
  const size_t end = err.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return {};
  const size_t newline = err.rfind('\n', end);
  const size_t start = newline == std::string::npos ? 0 : newline + 1;
  std::string line = err.substr(start, std::min<size_t>(end + 1 - start, 300));
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return line;
}

std::string directoryOfThisBinary() {
  Dl_info info;
  if (!dladdr(&kAnchor, &info) || !info.dli_fname || !*info.dli_fname) return {};
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::string() : p.parent_path().string();
}

bool executable(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

std::string findWorker() {
  const std::vector<std::string> candidates = importWorkerCandidates();
  for (const std::string& c : candidates)
    if (executable(c)) return c;
  std::string where;
  for (const std::string& c : candidates) where += (where.empty() ? "" : ", ") + c;
  const char* env = std::getenv("POISE_IMPORT_WORKER");
  throw Error(ErrorCode::Unavailable,
              std::string("the import worker ") + POISE_WORKER_NAME + " was not found (looked at " + where +
                  (env && *env ? ", as POISE_IMPORT_WORKER says" : "; POISE_IMPORT_WORKER may name it") +
                  "): it is installed beside libpoise or in libexec/poise" + kOptOut);
}

struct Child {
  pid_t pid = -1;
  Fd sock;  // the worker's stdin and stdout
  Fd err;   // the worker's stderr
};

void nonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

// Everything opened here is close-on-exec, so a worker that another thread spawns at the same
// time inherits none of it; the worker gets exactly fds 0, 1 and 2, the default signal mask
// and dispositions (a host's SIG_IGN would survive exec otherwise).
Child spawnWorker(const std::string& exe, const std::vector<std::string>& args) {
  int sv[2], ep[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw Error(ErrorCode::Unavailable, "cannot start the import worker: socketpair: " + errnoText(errno) + kOptOut);
  Child c;
  c.sock = Fd(sv[0]);
  Fd theirs(sv[1]);
  if (::pipe2(ep, O_CLOEXEC) != 0)
    throw Error(ErrorCode::Unavailable, "cannot start the import worker: pipe: " + errnoText(errno) + kOptOut);
  c.err = Fd(ep[0]);
  Fd their_err(ep[1]);

  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&fa);
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_adddup2(&fa, theirs.get(), STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&fa, theirs.get(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, their_err.get(), STDERR_FILENO);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);  // the host's fds opened without O_CLOEXEC too
#endif
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  sigdelset(&all, SIGKILL);
  sigdelset(&all, SIGSTOP);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int rc = ::posix_spawn(&c.pid, exe.c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0)
    throw Error(ErrorCode::Unavailable, "cannot start the import worker '" + exe + "': " + errnoText(rc) + kOptOut);
  nonBlocking(c.sock.get());
  nonBlocking(c.err.get());
  return c;
}

void nap(int& micros) {
  const timespec ts{0, micros * 1000L};
  ::nanosleep(&ts, nullptr);
  micros = std::min(micros * 2, 10000);
}

// Waits for the child until `deadline`, then kills it. The wait status, or -1 when it is not
// ours to know: the host set SIGCHLD to SIG_IGN (children reap themselves) or another thread
// of the host reaped it.
int reap(Child& c, Clock::time_point deadline) {
  int micros = 100;
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) return status;
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return -1;
    if (Clock::now() >= deadline) break;
    nap(micros);
  }
  // Still unreaped (waitpid said 0), so the pid is still this child's.
  ::kill(c.pid, SIGKILL);
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(c.pid, &status, 0);
    if (r == c.pid) return status;
    if (r < 0 && errno == EINTR) continue;
    return -1;
  }
}

struct Exchange {
  std::string reply;
  std::string err;
  bool complete = false;
  bool timed_out = false;
  std::string malformed;  // why the first bytes are no header of ours
};

// Sends `size` bytes of `data` (none for a path request) and reads one reply, at the same
// time: a worker that stops reading, replies early or dies costs a failed send (MSG_NOSIGNAL:
// no SIGPIPE for the host), never a block.
Exchange talk(Child& c, const char* data, size_t size, Clock::time_point deadline) {
  Exchange x;
  size_t sent = 0;
  bool sending = size > 0, sock_open = true, err_open = true;
  if (!sending) ::shutdown(c.sock.get(), SHUT_WR);
  uint64_t want = 0;  // the message's size, once its header is in
  char buf[65536];
  while (sock_open || err_open) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      x.timed_out = true;
      return x;
    }
    pollfd fds[2];
    nfds_t n = 0;
    int sock_at = -1, err_at = -1;
    if (sock_open) {
      sock_at = static_cast<int>(n);
      fds[n++] = {c.sock.get(), static_cast<short>(POLLIN | (sending ? POLLOUT : 0)), 0};
    }
    if (err_open) {
      err_at = static_cast<int>(n);
      fds[n++] = {c.err.get(), POLLIN, 0};
    }
    const int r = ::poll(fds, n, static_cast<int>(std::min<long long>(left, 1000)));
    if (r < 0 && errno != EINTR) throw Error(ErrorCode::Internal, "poll on the import worker: " + errnoText(errno));
    if (r <= 0) continue;
    if (sock_at >= 0 && sending && (fds[sock_at].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t k = ::send(c.sock.get(), data + sent, std::min<size_t>(size - sent, 1 << 20),
                               MSG_NOSIGNAL | MSG_DONTWAIT);
      if (k > 0) sent += static_cast<size_t>(k);
      if ((k < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) || sent == size) {
        sending = false;  // done, or the worker stopped reading: its reply or its end says why
        ::shutdown(c.sock.get(), SHUT_WR);
      }
    }
    if (sock_at >= 0 && (fds[sock_at].revents & (POLLIN | POLLERR | POLLHUP))) {
      const ssize_t k = ::recv(c.sock.get(), buf, sizeof buf, MSG_DONTWAIT);
      if (k > 0) {
        x.reply.append(buf, static_cast<size_t>(k));
        if (!want && x.reply.size() >= kWireHeaderSize) {
          try {
            want = wireMessageSize(x.reply);
          } catch (const MalformedWire& e) {
            x.malformed = e.what();
            return x;
          }
        }
        if (want && x.reply.size() >= want) {
          x.complete = true;
          return x;
        }
      } else if (k == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        sock_open = false;
        sending = false;
      }
    }
    if (err_at >= 0 && (fds[err_at].revents & (POLLIN | POLLERR | POLLHUP))) {
      const ssize_t k = ::read(c.err.get(), buf, sizeof buf);
      if (k > 0) {
        x.err.append(buf, static_cast<size_t>(k));
        if (x.err.size() > 2 * kStderrKept) x.err.erase(0, x.err.size() - kStderrKept);
      } else if (k == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        err_open = false;
      }
    }
  }
  return x;
}

SourceScene runWorker(const std::vector<std::string>& args, const char* data, size_t size, const std::string& what) {
  const std::string exe = findWorker();
  const double limit = timeLimit();
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
  Child c = spawnWorker(exe, args);
  Exchange x;
  try {
    x = talk(c, data, size, deadline);
  } catch (...) {
    reap(c, Clock::now());
    throw;
  }
  c.sock.reset();
  c.err.reset();
  const std::string prefix = "cannot read " + what + ": ";
  const std::string unaffected = "; Poise's process was not affected";
  if (x.timed_out) {
    reap(c, Clock::now());
    throw Error(ErrorCode::ImportFailed, prefix + "the file reader took longer than " + secondsText(limit) +
                                             " and was stopped (POISE_IMPORT_TIMEOUT_S sets the limit)" + unaffected);
  }
  // A worker exits right after its reply and is given a moment (the reply is in); one whose
  // first bytes are no reply is stopped now; one that closed both ends is ending.
  const int status = reap(c, x.complete                ? Clock::now() + std::chrono::seconds(2)
                             : !x.malformed.empty() ? Clock::now()
                                                    : deadline);
  if (x.complete) {
    try {
      return decodeScene(x.reply);
    } catch (const MalformedWire& e) {
      throw Error(ErrorCode::ImportFailed, prefix + "the file reader's reply is unusable (" + e.what() + ")" + unaffected);
    }
  }
  if (!x.malformed.empty())
    throw Error(ErrorCode::ImportFailed, prefix + "the file reader's reply is unusable (" + x.malformed + ")" + unaffected);
  std::string how;
  if (status == -1)
    how = "the file reader ended without a complete reply (its exit status is unknown: this process ignores "
          "SIGCHLD or reaped it elsewhere)";
  else if (WIFSIGNALED(status))
    how = "the file reader crashed (" + signalText(WTERMSIG(status)) + ")";
  else
    how = "the file reader ended (exit status " + std::to_string(WEXITSTATUS(status)) + ") without a complete reply";
  const std::string said = lastWords(x.err);
  throw Error(ErrorCode::ImportFailed, prefix + how + unaffected + (said.empty() ? "" : " (it said: " + said + ")"));
}

}  // namespace

std::vector<std::string> importWorkerCandidates() {
  const char* env = std::getenv("POISE_IMPORT_WORKER");
  if (env && *env) return {env};
  std::vector<std::string> out;
  const std::string here = directoryOfThisBinary();
  if (!here.empty()) {
    out.push_back(here + "/" + POISE_WORKER_NAME);
    out.push_back((std::filesystem::path(here) / POISE_WORKER_FROM_LIBDIR / POISE_WORKER_NAME).lexically_normal().string());
  }
  const std::string installed = std::string(POISE_WORKER_INSTALL_DIR) + "/" + POISE_WORKER_NAME;
  if (std::find(out.begin(), out.end(), installed) == out.end()) out.push_back(installed);
  return out;
}

SourceScene readSceneIsolated(const std::string& path) {
  SourceScene scene = runWorker({"--file", path}, nullptr, 0, "'" + path + "'");
  scene.source_path = path;
  return scene;
}

SourceScene readSceneFromMemoryIsolated(const void* data, size_t size, const std::string& hint) {
  if (!data || size == 0) throw Error(ErrorCode::InvalidArgument, "empty buffer");
  // Before a process is started: a wrong hint needs no worker to be refused.
  checkFormatMatches(std::string_view(static_cast<const char*>(data), size), hint, "the buffer");
  return runWorker({"--memory", hint, std::to_string(size)}, static_cast<const char*>(data), size, "the buffer");
}

SourceScene readScene(const std::string& path, ImportIsolation isolation) {
  return isolation == ImportIsolation::InProcess ? readScene(path) : readSceneIsolated(path);
}

SourceScene readSceneFromMemory(const void* data, size_t size, const std::string& hint, ImportIsolation isolation) {
  return isolation == ImportIsolation::InProcess ? readSceneFromMemory(data, size, hint)
                                                 : readSceneFromMemoryIsolated(data, size, hint);
}

}  // namespace poise
