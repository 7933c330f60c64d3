// The library context a command works in, and the one way its errors are printed.
#pragma once
#include "command_line.hpp"
#include "handles.hpp"

namespace poise_cli {

// A context that reads files in a child process unless --import-in-process was given, and
// logs warnings to stderr when asked; empty (the error printed) when it cannot be created.
ContextHandle openContext(const Invocation& inv, bool log_warnings = true);

// Prints the context's last error with the status's name; returns 1, the exit code of a
// file that could not be processed.
int failWith(const poise_context* ctx, poise_status status);

}  // namespace poise_cli
