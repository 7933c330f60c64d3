// A small JSON reader for the CLI: enough to pull numbers and strings out of the reports
// `poise clean` writes (the CLI links only libpoise, which exposes no JSON parser).
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace poise_cli {

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::map<std::string, JsonValue> object;

  // The member at a dotted path ("solver.total_seconds"), or null when absent.
  const JsonValue* find(const std::string& dotted_path) const;
  double numberAt(const std::string& dotted_path, double fallback) const;
  std::string stringAt(const std::string& dotted_path, const std::string& fallback) const;
};

// Parses text; returns false (and leaves `out` unspecified) on malformed or truncated input.
bool parseJson(const std::string& text, JsonValue& out);

// Reads and parses a file; false when it cannot be read or parsed.
bool readJsonFile(const std::string& path, JsonValue& out);

}  // namespace poise_cli
