// Errors raised by the C++ core. The C shim turns each into a poise_status code; nothing
// below the shim ever lets an exception cross the C boundary.
#pragma once
#include <stdexcept>
#include <string>

namespace poise {

enum class ErrorCode {
  InvalidArgument,  // a caller passed something unusable (NaN, empty range, bad option)
  FileNotFound,     // the path does not exist or cannot be read
  ImportFailed,     // the file exists but could not be parsed as an animation
  NotHumanoid,      // the skeleton cannot be mapped onto the humanoid rig
  NoAnimation,      // the file holds no usable animation (or the one asked for)
  IoFailed,         // writing an output failed
  SolverFailed,     // the optimizer did not reach a usable point
  Cancelled,        // the caller's progress callback asked to stop
  Unavailable,      // this build lacks the feature (e.g. three.js for HTML reports)
  Internal,         // a bug: an invariant of ours did not hold
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace poise
