#include "capi_objects.hpp"

#include <cstring>

namespace poise::capi {

namespace {
thread_local std::string t_last_error;
}

void Context::log(int32_t level, const std::string& message) const {
  if (log_callback && level <= log_level) log_callback(log_user_data, level, message.c_str());
}

poise_status toStatus(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument: return POISE_ERROR_INVALID_ARGUMENT;
    case ErrorCode::FileNotFound: return POISE_ERROR_FILE_NOT_FOUND;
    case ErrorCode::ImportFailed: return POISE_ERROR_IMPORT_FAILED;
    case ErrorCode::NotHumanoid: return POISE_ERROR_NOT_HUMANOID;
    case ErrorCode::NoAnimation: return POISE_ERROR_NO_ANIMATION;
    case ErrorCode::IoFailed: return POISE_ERROR_IO;
    case ErrorCode::SolverFailed: return POISE_ERROR_SOLVER_FAILED;
    case ErrorCode::Cancelled: return POISE_ERROR_CANCELLED;
    case ErrorCode::Unavailable: return POISE_ERROR_UNAVAILABLE;
    case ErrorCode::Internal: return POISE_ERROR_INTERNAL;
  }
  return POISE_ERROR_INTERNAL;
}

poise_status fail(Context* ctx, poise_status status, const std::string& message) {
  if (ctx) {
    ctx->last_error = message;
    ctx->log(POISE_LOG_ERROR, message);
  } else {
    t_last_error = message;
  }
  return status;
}

std::string withFunction(const char* fn, const std::string& message) {
  const std::string prefix = std::string(fn) + ": ";
  return message.compare(0, prefix.size(), prefix) == 0 ? message : prefix + message;
}

const char* threadLastError() { return t_last_error.c_str(); }

poise_status openResult(const poise_result* handle, const char* fn, ResultCall& call) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": result is NULL");
  call.result = findHandle<Result>(handle, HandleKind::Result);
  if (!call.result) return fail(nullptr, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live result handle");
  call.ctx = findHandle<Context>(reinterpret_cast<const void*>(call.result->context), HandleKind::Context);
  return POISE_OK;
}

poise_status openClip(const poise_clip* handle, const char* fn, ClipCall& call) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": clip is NULL");
  call.clip = findHandle<Clip>(handle, HandleKind::Clip);
  if (!call.clip) return fail(nullptr, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live clip handle");
  call.ctx = findHandle<Context>(reinterpret_cast<const void*>(call.clip->context), HandleKind::Context);
  return POISE_OK;
}

poise_status openContext(poise_context* handle, const char* fn, std::shared_ptr<Context>& ctx) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": ctx is NULL");
  ctx = findHandle<Context>(handle, HandleKind::Context);
  if (!ctx) return fail(nullptr, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live context handle");
  return POISE_OK;
}



poise_status structSizeError(Context* ctx, const std::string& where, uint32_t got, size_t expected) {
  return fail(ctx, POISE_ERROR_STRUCT_SIZE,
              where + "->struct_size is " + std::to_string(got) + ", expected " + std::to_string(expected) +
                  " (set it to sizeof the struct, from the same poise.h as the library)");
}

void copyString(char* dst, size_t capacity, const std::string& src) {
  const size_t n = std::min(capacity - 1, src.size());
  std::memcpy(dst, src.data(), n);
  std::memset(dst + n, 0, capacity - n);
}

}  // namespace poise::capi
