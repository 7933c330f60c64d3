#include "poise/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "poise/error.hpp"

namespace poise {

namespace {

bool identify(const std::string& path, uint64_t& device, uint64_t& inode) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return false;  // follows symlinks: the file they name
  device = static_cast<uint64_t>(st.st_dev);
  inode = static_cast<uint64_t>(st.st_ino);
  return true;
}

std::string absolute(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(path, ec);
  return ec ? path : a.lexically_normal().string();
}

bool writeAll(int fd, const std::string& content) {
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

void InputFiles::add(const std::string& path) {
  if (path.empty()) return;
  File f;
  f.path = absolute(path);
  f.identified = identify(f.path, f.device, f.inode);
  files_.push_back(std::move(f));
}

void InputFiles::add(const InputFiles& other) {
  files_.insert(files_.end(), other.files_.begin(), other.files_.end());
}

std::string InputFiles::inputAt(const std::string& path) const {
  uint64_t device = 0, inode = 0;
  if (!identify(path, device, inode)) return {};  // nothing there: no input can be replaced
  for (const File& f : files_) {
    if (f.identified && f.device == device && f.inode == inode) return f.path;
    // The file now at the input's path (replaced since it was read) is the user's too.
    uint64_t d = 0, i = 0;
    if (identify(f.path, d, i) && d == device && i == inode) return f.path;
  }
  return {};
}

void InputFiles::refuse(const std::string& path, std::string_view what) const {
  const std::string input = inputAt(path);
  if (!input.empty())
    throw Error(ErrorCode::IoFailed, "refusing to write " + std::string(what) + " to '" + path +
                                         "': it is the input file '" + input + "'");
}

void writeOutputFile(const std::string& path, const std::string& content, const InputFiles& inputs,
                     std::string_view what) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the output path is empty");
  inputs.refuse(path, what);
  // mkstemp's O_EXCL: the temporary file is always new, so it can never be anything the user has.
  std::string tmp = path + ".poise-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0)
    throw Error(ErrorCode::IoFailed, "cannot write '" + path + "': " + std::strerror(errno));
  ::fchmod(fd, 0644);
  const bool written = writeAll(fd, content);
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    ::unlink(tmp.c_str());
    throw Error(ErrorCode::IoFailed, "writing '" + path + "' failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw Error(ErrorCode::IoFailed, "cannot replace '" + path + "': " + std::strerror(e));
  }
}

}  // namespace poise
