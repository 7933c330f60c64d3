// JSON text the commands write (info --json, batch's summary and progress lines).
#pragma once
#include <string>

namespace poise_cli {

// A quoted JSON string: quotes, backslashes and control characters escaped.
std::string jsonString(const std::string& s);

}  // namespace poise_cli
