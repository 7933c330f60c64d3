// Contexts: creation, destruction, last error, logging.
#include <cstddef>

#include "capi_objects.hpp"
#include "poise/blas_kernel.hpp"

using namespace poise::capi;

namespace {
constexpr size_t kContextDefV1 = offsetof(poise_context_def, import_isolation);  // 0.1.0's first layout
}

extern "C" {

POISE_API void poise_context_def_default(poise_context_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->log_level = POISE_LOG_WARNING;
  def->import_isolation = POISE_IMPORT_CHILD_PROCESS;
}

POISE_API poise_status poise_context_create(const poise_context_def* def, poise_context** out) {
  if (out) *out = nullptr;
  return guarded(nullptr, "poise_context_create", [&]() -> poise_status {
    if (!out) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, "poise_context_create: out is NULL");
    poise_context_def d;
    poise_context_def_default(&d);
    if (def && !readDef(def, d, kContextDefV1))
      return structSizeError(nullptr, "poise_context_create: def", def->struct_size, kContextDefV1, sizeof d);
    if (d.log_level < POISE_LOG_ERROR || d.log_level > POISE_LOG_DEBUG)
      return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, "poise_context_create: log_level out of range");
    if (d.import_isolation != POISE_IMPORT_CHILD_PROCESS && d.import_isolation != POISE_IMPORT_IN_PROCESS)
      return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT,
                  "poise_context_create: import_isolation is " + std::to_string(d.import_isolation) +
                      ", not POISE_IMPORT_CHILD_PROCESS (0) or POISE_IMPORT_IN_PROCESS (1)");
    auto ctx = std::make_shared<Context>();
    ctx->log_level = d.log_level;
    ctx->log_callback = d.log_callback;
    ctx->log_user_data = d.log_user_data;
    ctx->import_isolation =
        d.import_isolation == POISE_IMPORT_IN_PROCESS ? poise::ImportIsolation::InProcess : poise::ImportIsolation::ChildProcess;
    ctx->id = HandleRegistry::instance().add(HandleKind::Context, ctx, 0);
    *out = reinterpret_cast<poise_context*>(ctx->id);
    ctx->log(POISE_LOG_DEBUG, std::string("poise ") + poise_version_string() + ": context created");
    const std::string blas = poise::blasKernelName();
    if (blas.find("fallback") != std::string::npos) ctx->log(POISE_LOG_WARNING, "slow BLAS kernels: " + blas);
    return POISE_OK;
  });
}

POISE_API poise_status poise_context_destroy(poise_context* handle) {
  if (!handle) return POISE_OK;
  return guarded(nullptr, "poise_context_destroy", [&]() -> poise_status {
    const uintptr_t id = reinterpret_cast<uintptr_t>(handle);
    if (!HandleRegistry::instance().remove(id, HandleKind::Context))
      return fail(nullptr, POISE_ERROR_INVALID_HANDLE, "poise_context_destroy: not a live context handle");
    HandleRegistry::instance().removeOwnedBy(id);
    return POISE_OK;
  });
}

POISE_API const char* poise_last_error(const poise_context* handle) {
  try {
    if (handle) {
      auto ctx = findHandle<Context>(handle, HandleKind::Context);
      // The context outlives this call only through the registry: the pointer returned stays
      // valid until the next call on that context or its destruction, as documented.
      if (ctx) return ctx->last_error.c_str();
    }
    return threadLastError();
  } catch (...) {
    return "";
  }
}

}  // extern "C"
