// The one way Poise writes a file: atomically, and never over one of the job's inputs.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace poise {

// The files a job read (a clip's source, a report and the source it names). Each is kept by
// its absolute path and by its identity when recorded (device and inode), so an output that
// names it through another path, `./`, `../`, a symlink or a hard link is still recognised,
// even after the host changed its working directory.
class InputFiles {
 public:
  InputFiles() = default;
  explicit InputFiles(const std::string& path) { add(path); }
  // A path that names no file (e.g. "<memory>", or a file deleted since) is kept by path only.
  void add(const std::string& path);
  void add(const InputFiles& other);
  bool empty() const { return files_.empty(); }
  // The input `path` would replace, or "" when it names none of them.
  std::string inputAt(const std::string& path) const;
  // Throws Error(IoFailed) naming `what` and the input when `path` is one of the inputs.
  void refuse(const std::string& path, std::string_view what) const;

 private:
  struct File {
    std::string path;
    bool identified = false;
    uint64_t device = 0, inode = 0;
  };
  std::vector<File> files_;
};

// Writes `content` to `path` through a new temporary file beside it and a rename, so a failure
// never leaves a half-written file nor destroys what was at `path`. Refuses (IoFailed, nothing
// touched) when `path` is one of `inputs`; `what` names the output in that message ("the
// report", "the glTF export"). Throws Error(InvalidArgument) on an empty path, IoFailed when
// the file cannot be written.
void writeOutputFile(const std::string& path, const std::string& content, const InputFiles& inputs,
                     std::string_view what);

}  // namespace poise
