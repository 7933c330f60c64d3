#include "context.hpp"

#include <cstdio>

namespace poise_cli {
namespace {

void logToStderr(void*, int32_t level, const char* message) {
  if (level == POISE_LOG_ERROR) return;  // errors are printed once, from poise_last_error
  static const char* names[] = {"error", "warning", "info", "debug"};
  std::fprintf(stderr, "poise %s: %s\n", names[level < 0 || level > 3 ? 0 : level], message);
}

}  // namespace

ContextHandle openContext(const Invocation& inv, bool log_warnings) {
  poise_context_def def;
  poise_context_def_default(&def);
  if (log_warnings) {
    def.log_callback = logToStderr;
    def.log_level = POISE_LOG_WARNING;
  }
  def.import_isolation = inv.import_in_process ? POISE_IMPORT_IN_PROCESS : POISE_IMPORT_CHILD_PROCESS;
  ContextHandle ctx;
  if (poise_status s = poise_context_create(&def, receive(ctx))) failWith(nullptr, s);
  return ctx;
}

int failWith(const poise_context* ctx, poise_status status) { return CallError(ctx, status).print(); }

CallError::CallError(const poise_context* ctx, poise_status s)
    : status(s), message(s == POISE_OK ? "" : poise_last_error(ctx)) {}

int CallError::print() const {
  std::fprintf(stderr, "poise: %s (%s)\n", message.c_str(), poise_status_name(status));
  return 1;
}

}  // namespace poise_cli
