#include "rotviz/pipeline/solve_report.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace rotviz {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Fixed-point for people: values that would print as −0.000000 print as 0.
std::string fixed(double value, int decimals = 6) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) {
    value = 0.0;
  }
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string general(double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.6g", value == 0.0 ? 0.0 : value);
  return buffer;
}

std::string tuple(const Eigen::VectorXd& v) {
  std::string out = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out += (i ? ", " : "") + fixed(v[i]);
  }
  return out + ")";
}

}  // namespace

std::string solveJson(const RotationChoice& rotation, const std::optional<EulerSequence>& euler) {
  const Composition& composition = rotation.composition;
  JsonWriter json;
  json.beginObject();
  writeTransformJson(json, composition.result, composition.lambda, euler);
  if (rotation.isComposition) {
    json.key("steps").beginArray();
    for (const ResolvedRotation& step : composition.steps) {
      json.beginObject();
      writeTransformJson(json, step.transform, step.lambda, euler);
      json.endObject();
    }
    json.endArray();
  }
  json.endObject();
  return json.str();
}

std::string reportTuple(const Eigen::VectorXd& v) {
  return tuple(v);
}

void writeTransformJson(JsonWriter& json, const Orthogonal& t, double lambda,
                        const std::optional<EulerSequence>& euler) {
  json.key("matrix").matrixRows(t.matrix());
  json.key("det").number(t.det());
  json.key("sigma").integer(t.sigma());
  json.key("axis");
  if (t.axis()) {
    json.vector(*t.axis());
  } else {
    json.null();
  }
  json.key("angle_rad").number(t.angleRad());
  json.key("angle_deg").number(t.angleRad() * kDegPerRad);
  json.key("quaternion");
  if (const auto q = t.quaternion()) {
    json.vector(Eigen::Vector4d(q->w(), q->x(), q->y(), q->z()));  // [w, x, y, z]
  } else {
    json.null();
  }
  json.key("scale").number(lambda);
  json.key("orthogonality_error").number(t.orthogonalityError());
  if (euler) {
    // With --euler-out: the angles in that sequence (null for an improper transformation,
    // which has none), at 17 digits like every number here.
    json.key("euler");
    if (t.isProper()) {
      const EulerAngles angles = toEuler(t, *euler);
      json.beginObject();
      json.key("sequence").string(euler->name());
      json.key("angles_deg").vector(angles.anglesRad * kDegPerRad);
      json.key("angles_rad").vector(angles.anglesRad);
      json.key("gimbal_lock").boolean(angles.gimbalLock);
      json.endObject();
    } else {
      json.null();
    }
  }
}

void writeTransformText(std::ostream& out, const Orthogonal& t, double lambda,
                        const std::string& indent, const std::optional<EulerSequence>& euler) {
  const Eigen::Matrix3d& m = t.matrix();
  const char* left[3] = {"\u23a1", "\u23a2", "\u23a3"};
  const char* right[3] = {"\u23a4", "\u23a5", "\u23a6"};
  for (int row = 0; row < 3; ++row) {
    out << indent << (row == 0 ? "T = " : "    ") << left[row];
    for (int col = 0; col < 3; ++col) {
      const std::string entry = fixed(m(row, col));
      out << std::string(11 - entry.size(), ' ') << entry;
    }
    out << " " << right[row] << "\n";
  }
  out << "\n";
  const auto line = [&](const std::string& name, const std::string& value) {
    std::size_t width = 0;  // display width: UTF-8 continuation bytes take no column
    for (const char c : name) {
      width += (static_cast<unsigned char>(c) & 0xC0) == 0x80 ? 0 : 1;
    }
    out << indent << name << std::string(width < 24 ? 24 - width : 1, ' ') << value << "\n";
  };
  line("det T", fixed(t.det()));
  line("\u03c3", t.isProper() ? "+1  (proper rotation)" : "-1  (improper: rotation and mirror)");
  line("axis n",
       t.axis() ? tuple(*t.axis()) : std::string("none (T = ") + (t.isProper() ? "I" : "-I") + ")");
  line("angle \u03b8",
       fixed(t.angleRad() * kDegPerRad) + " deg = " + fixed(t.angleRad(), 9) + " rad");
  if (const auto q = t.quaternion()) {
    line("quaternion (w,x,y,z)", tuple(Eigen::Vector4d(q->w(), q->x(), q->y(), q->z())));
    line("rotation vector", tuple(*t.rotationVector()));
  } else {
    line("quaternion", "none (improper)");
  }
  if (euler) {
    const std::string label = "Euler " + euler->name() + " (deg)";
    if (t.isProper()) {
      const EulerAngles angles = toEuler(t, *euler);
      line(label, tuple(angles.anglesRad * kDegPerRad) +
                      (angles.gimbalLock ? "  gimbal lock: only the sum (or difference) of the "
                                           "first and third angles is determined"
                                         : ""));
    } else {
      line(label, "none (improper)");
    }
  }
  line("length ratio \u03bb", general(lambda));
  line("orthogonality error", general(t.orthogonalityError()) + "  (max |T\u1d40T \u2212 I|)");
}

std::string describeSpec(const ResolvedRotation& step) {
  if (step.from && step.to) {
    return "the rotation taking v_i = " + tuple(*step.from) + " to v_f = " + tuple(*step.to);
  }
  return step.label;
}

}  // namespace rotviz
