// A small JSON writer for manifests, printed scenes and reports: keys in the order written, numbers
// with 17 significant digits so that every double round-trips, and never NaN or Inf (asserted; a
// non-finite value would be a bug upstream, and is written as null rather than as invalid JSON).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace rotviz {

class JsonWriter {
 public:
  JsonWriter& beginObject() { return open('{'); }
  JsonWriter& endObject() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }
  JsonWriter& key(std::string_view name);
  JsonWriter& number(double value);
  JsonWriter& integer(long long value);
  JsonWriter& boolean(bool value);
  JsonWriter& null();
  JsonWriter& string(std::string_view value);
  JsonWriter& vector(const Eigen::VectorXd& values);
  // Rows of a matrix, as an array of arrays.
  JsonWriter& matrixRows(const Eigen::MatrixXd& matrix);

  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  void separate();
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);
  std::string out_;
  bool needComma_ = false;
};

}  // namespace rotviz
