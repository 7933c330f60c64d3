#include "capi_objects.hpp"

#include <algorithm>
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
  t_last_error = message;
  if (ctx) {
    ctx->last_error = message;
    ctx->log(POISE_LOG_ERROR, message);
  }
  return status;
}

void succeeded(Context* ctx) {
  t_last_error.clear();
  if (ctx) ctx->last_error.clear();
}

std::shared_ptr<Context> ownerContext(const void* handle) {
  const uintptr_t owner = HandleRegistry::instance().ownerOf(reinterpret_cast<uintptr_t>(handle));
  return owner ? findHandle<Context>(reinterpret_cast<const void*>(owner), HandleKind::Context) : nullptr;
}

std::string withFunction(const char* fn, const std::string& message) {
  const std::string prefix = std::string(fn) + ": ";
  return message.compare(0, prefix.size(), prefix) == 0 ? message : prefix + message;
}

const char* threadLastError() { return t_last_error.c_str(); }

poise_status openResult(const poise_result* handle, const char* fn, ResultCall& call) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": result is NULL");
  call.result = findHandle<Result>(handle, HandleKind::Result);
  if (!call.result)
    return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live result handle");
  call.ctx = findHandle<Context>(reinterpret_cast<const void*>(call.result->context), HandleKind::Context);
  return POISE_OK;
}

poise_status openClip(const poise_clip* handle, const char* fn, ClipCall& call) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": clip is NULL");
  call.clip = findHandle<Clip>(handle, HandleKind::Clip);
  if (!call.clip)
    return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live clip handle");
  call.ctx = findHandle<Context>(reinterpret_cast<const void*>(call.clip->context), HandleKind::Context);
  return POISE_OK;
}

poise_status openContext(poise_context* handle, const char* fn, std::shared_ptr<Context>& ctx) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": ctx is NULL");
  ctx = findHandle<Context>(handle, HandleKind::Context);
  if (!ctx) return fail(nullptr, POISE_ERROR_INVALID_HANDLE, std::string(fn) + ": not a live context handle");
  return POISE_OK;
}



poise_status structSizeError(Context* ctx, const std::string& where, uint32_t got, size_t smallest, size_t largest) {
  const std::string takes = smallest == largest ? "this library takes " + std::to_string(largest)
                                                : "this library takes " + std::to_string(smallest) +
                                                      " (its first layout) to " + std::to_string(largest);
  return fail(ctx, POISE_ERROR_STRUCT_SIZE,
              where + "->struct_size is " + std::to_string(got) + "; " + takes +
                  " (set it to sizeof the struct of the poise.h you compiled with)");
}

CleanupProgressFn ProgressRelay::callback() {
  if (!fn_) return {};
  last_.struct_size = sizeof(poise_progress);
  return [this](const CleanupProgress& p) {
    if (p.iteration == 0) return true;  // a step's starting point: not an iteration
    last_.step = p.step;
    last_.step_count = p.steps;
    last_.iteration = p.iteration;
    last_.objective = p.objective;
    last_.infeasibility = p.infeasibility;
    // An estimate: a retried step or a longer step than guessed must not move it back.
    last_.fraction = std::min(std::max(last_.fraction, p.fraction), 0.999);
    last_.done = 0;
    cancelled_ = fn_(user_, &last_) != 0;
    return !cancelled_;
  };
}

void ProgressRelay::finish(const CleanupResult& result) {
  if (!fn_ || cancelled_) return;  // only the callback cancels
  last_.struct_size = sizeof(poise_progress);
  if (last_.step_count == 0 && !result.steps.empty()) {  // no iteration was reported
    last_.step_count = static_cast<int32_t>(result.steps.size());
    last_.step = last_.step_count - 1;
  }
  last_.fraction = 1.0;
  last_.done = 1;
  (void)fn_(user_, &last_);
}

void copyString(char* dst, size_t capacity, const std::string& src) {
  const size_t n = std::min(capacity - 1, src.size());
  std::memcpy(dst, src.data(), n);
  std::memset(dst + n, 0, capacity - n);
}

}  // namespace poise::capi
