#include "json_read.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace poise_cli {

namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  bool document(JsonValue& out) {
    if (!value(out, 0)) return false;
    skipSpace();
    return i_ == s_.size();
  }

 private:
  // Deep enough for any report; bounded so hostile input cannot exhaust the stack.
  static constexpr int kMaxDepth = 64;

  void skipSpace() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  bool value(JsonValue& out, int depth) {
    if (depth > kMaxDepth) return false;
    skipSpace();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') return object(out, depth);
    if (c == '[') return array(out, depth);
    if (c == '"') {
      out.kind = JsonValue::Kind::String;
      return string(out.string);
    }
    if (c == 't' || c == 'f') {
      out.kind = JsonValue::Kind::Bool;
      out.boolean = c == 't';
      return literal(c == 't' ? "true" : "false");
    }
    if (c == 'n') {
      out.kind = JsonValue::Kind::Null;
      return literal("null");
    }
    return number(out);
  }
  bool number(JsonValue& out) {
    const char* begin = s_.c_str() + i_;
    char* end = nullptr;
    out.number = std::strtod(begin, &end);
    if (end == begin) return false;
    out.kind = JsonValue::Kind::Number;
    i_ += static_cast<size_t>(end - begin);
    return true;
  }
  bool string(std::string& out) {
    ++i_;  // opening quote
    out.clear();
    while (i_ < s_.size()) {
      const char c = s_[i_++];
      if (c == '"') return true;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) return false;
      const char e = s_[i_++];
      switch (e) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          if (i_ + 4 > s_.size()) return false;
          const long code = std::strtol(s_.substr(i_, 4).c_str(), nullptr, 16);
          i_ += 4;
          out += code < 0x80 ? static_cast<char>(code) : '?';  // reports are ASCII
          break;
        }
        default: out += e;  // \" \\ \/
      }
    }
    return false;
  }
  bool array(JsonValue& out, int depth) {
    out.kind = JsonValue::Kind::Array;
    ++i_;
    skipSpace();
    if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
    while (true) {
      out.array.emplace_back();
      if (!value(out.array.back(), depth + 1)) return false;
      skipSpace();
      if (i_ >= s_.size()) return false;
      if (s_[i_] == ']') return ++i_, true;
      if (s_[i_++] != ',') return false;
    }
  }
  bool object(JsonValue& out, int depth) {
    out.kind = JsonValue::Kind::Object;
    ++i_;
    skipSpace();
    if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
    while (true) {
      skipSpace();
      std::string key;
      if (i_ >= s_.size() || s_[i_] != '"' || !string(key)) return false;
      skipSpace();
      if (i_ >= s_.size() || s_[i_++] != ':') return false;
      if (!value(out.object[key], depth + 1)) return false;
      skipSpace();
      if (i_ >= s_.size()) return false;
      if (s_[i_] == '}') return ++i_, true;
      if (s_[i_++] != ',') return false;
    }
  }

  const std::string& s_;
  size_t i_ = 0;
};

}  // namespace

const JsonValue* JsonValue::find(const std::string& dotted_path) const {
  const JsonValue* v = this;
  size_t pos = 0;
  while (pos <= dotted_path.size()) {
    const size_t dot = std::min(dotted_path.find('.', pos), dotted_path.size());
    if (v->kind != Kind::Object) return nullptr;
    auto it = v->object.find(dotted_path.substr(pos, dot - pos));
    if (it == v->object.end()) return nullptr;
    v = &it->second;
    pos = dot + 1;
  }
  return v;
}

double JsonValue::numberAt(const std::string& path, double fallback) const {
  const JsonValue* v = find(path);
  return v && v->kind == Kind::Number ? v->number : fallback;
}

std::string JsonValue::stringAt(const std::string& path, const std::string& fallback) const {
  const JsonValue* v = find(path);
  return v && v->kind == Kind::String ? v->string : fallback;
}

bool parseJson(const std::string& text, JsonValue& out) {
  out = JsonValue{};
  return Parser(text).document(out);
}

bool readJsonFile(const std::string& path, JsonValue& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseJson(ss.str(), out);
}

}  // namespace poise_cli
