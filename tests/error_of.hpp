// The poise::Error a call throws, as its code and message, for tests of refusals.
#pragma once
#include <functional>
#include <string>
#include <utility>

#include "poise/error.hpp"

// {Internal, "no poise::Error thrown"} when f returns normally: no refusal test expects that.
inline std::pair<poise::ErrorCode, std::string> errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const poise::Error& e) {
    return {e.code(), e.what()};
  }
  return {poise::ErrorCode::Internal, "no poise::Error thrown"};
}
