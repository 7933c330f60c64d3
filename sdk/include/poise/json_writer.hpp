// A minimal streaming JSON writer: enough for reports, with correct string escaping and
// non-finite numbers written as null (JSON has no NaN).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

namespace poise {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(double v);
  JsonWriter& value(int v);
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& value(const Eigen::Vector3d& v);
  JsonWriter& value(const Eigen::Quaterniond& q);  // [w, x, y, z]
  JsonWriter& value(const Eigen::Matrix3d& m);     // row-major 3x3 nested arrays
  // A value already serialized elsewhere (another writer's str()), inserted as it is.
  JsonWriter& raw(std::string_view json);

  template <class T>
  JsonWriter& field(std::string_view k, const T& v) { return key(k).value(v); }

  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace poise
