// The library context a command works in, and the one way its errors are printed.
#pragma once
#include <string>

#include "command_line.hpp"
#include "handles.hpp"

namespace poise_cli {

// A context that reads files in a child process unless --import-in-process was given, and
// logs warnings to stderr when asked; empty (the error printed) when it cannot be created.
ContextHandle openContext(const Invocation& inv, bool log_warnings = true);

// Prints the context's last error with the status's name; returns 1, the exit code of a
// file that could not be processed.
int failWith(const poise_context* ctx, poise_status status);

// A failed call's error, kept for printing after later calls (which replace the context's
// last error: a solve's result is printed and written before its failure is reported).
struct CallError {
  CallError(const poise_context* ctx, poise_status status);
  int print() const;  // as failWith; returns 1
  poise_status status;
  std::string message;
};

}  // namespace poise_cli
