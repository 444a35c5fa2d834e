#include "rotviz/scene/json_writer.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

#include "rotviz/base/json_text.hpp"

namespace rotviz {

void JsonWriter::separate() {
  if (needComma_) {
    out_ += ", ";
  }
  needComma_ = true;
}

JsonWriter& JsonWriter::open(char bracket) {
  separate();
  out_ += bracket;
  needComma_ = false;
  return *this;
}
JsonWriter& JsonWriter::close(char bracket) {
  out_ += bracket;
  needComma_ = true;
  return *this;
}
JsonWriter& JsonWriter::key(std::string_view name) {
  string(name);
  out_ += ": ";
  needComma_ = false;
  return *this;
}
JsonWriter& JsonWriter::number(double value) {
  assert(std::isfinite(value) && "JsonWriter::number: value must be finite");
  if (!std::isfinite(value)) {
    return null();
  }
  separate();
  char buffer[32];
  // %.17g round-trips every double; −0 is written as 0.
  std::snprintf(buffer, sizeof buffer, "%.17g", value == 0.0 ? 0.0 : value);
  out_ += buffer;
  return *this;
}
JsonWriter& JsonWriter::integer(long long value) {
  separate();
  out_ += std::to_string(value);
  return *this;
}
JsonWriter& JsonWriter::boolean(bool value) {
  separate();
  out_ += value ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::null() {
  separate();
  out_ += "null";
  return *this;
}
JsonWriter& JsonWriter::string(std::string_view value) {
  separate();
  appendJsonText(out_, value);
  return *this;
}
JsonWriter& JsonWriter::vector(const Eigen::VectorXd& values) {
  beginArray();
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    number(values[i]);
  }
  return endArray();
}
JsonWriter& JsonWriter::matrixRows(const Eigen::MatrixXd& matrix) {
  beginArray();
  for (Eigen::Index row = 0; row < matrix.rows(); ++row) {
    vector(matrix.row(row).transpose());
  }
  return endArray();
}

}  // namespace rotviz
