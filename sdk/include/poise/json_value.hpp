// A small JSON reader (bone-map files, glTF headers, reports read back): the whole document becomes a tree
// of JsonValue. Throws poise::Error(InvalidArgument) with the byte offset on malformed input;
// nesting is bounded so hostile input cannot exhaust the stack.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace poise {

class JsonValue {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };

  Type type() const { return type_; }
  bool isObject() const { return type_ == Type::Object; }
  bool isArray() const { return type_ == Type::Array; }
  bool isString() const { return type_ == Type::String; }
  bool isNumber() const { return type_ == Type::Number; }

  double number(double fallback = 0.0) const { return type_ == Type::Number ? number_ : fallback; }
  bool boolean(bool fallback = false) const { return type_ == Type::Bool ? bool_ : fallback; }
  const std::string& string() const { return string_; }
  const std::vector<JsonValue>& items() const { return items_; }
  const std::vector<std::pair<std::string, JsonValue>>& members() const { return members_; }
  // Member by key; a Null value when absent or when this is not an object.
  const JsonValue& operator[](const std::string& key) const;
  const JsonValue& operator[](size_t index) const;
  bool has(const std::string& key) const;

  static JsonValue parse(const std::string& text);

 private:
  friend class JsonParser;
  Type type_ = Type::Null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

}  // namespace poise
