#include "rotviz/scene/rotation_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

// Keys that stand for themselves ("improper"), or take true or false as in scene files.
bool isFlagKey(const std::string& key) {
  return key == "improper";
}

std::string suggestion(const std::string& key) {
  const std::string best = closestMatch(key, rotationSpecKeys());
  return best.empty() ? std::string() : " (did you mean " + best + "?)";
}

template <typename T>
Result<T> labelled(const SpecField& field, Result<T> result) {
  if (!result) {
    return withContext(field.label, result.error());
  }
  return result;
}

std::string formatVector(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", v.x() == 0.0 ? 0.0 : v.x(),
                v.y() == 0.0 ? 0.0 : v.y(), v.z() == 0.0 ? 0.0 : v.z());
  return buffer;
}

Result<Eigen::Vector3d> nonzeroVector(const SpecField& field, const char* what) {
  Result<Eigen::Vector3d> v = labelled(field, parseVector3(field.value));
  if (v && v->cwiseAbs().maxCoeff() == 0.0) {
    return Error{field.label + ": " + what + " is the zero vector" +
                 (std::string(what) == "the axis" ? ": it has no direction" : "")};
  }
  return v;
}

Result<EulerForm> parseEuler(const SpecField& field) {
  const std::size_t colon = field.value.find(':');
  if (colon == std::string::npos) {
    return Error{field.label + ": expected SEQ:A,B,C such as ZYX:30,20,10, got " +
                 quoted(field.value)};
  }
  ROTVIZ_TRY_ASSIGN(
      EulerSequence sequence,
      labelled(field, parseEulerSequence(std::string_view(field.value).substr(0, colon))));
  const std::string angles = field.value.substr(colon + 1);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = angles.find(',', start);
    parts.push_back(angles.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  if (parts.size() != 3) {
    return Error{field.label + ": expected three angles after " + quoted(sequence.name() + ":") +
                 ", got " + std::to_string(parts.size()) + " in " + quoted(angles)};
  }
  Eigen::Vector3d anglesRad;
  for (int i = 0; i < 3; ++i) {
    Result<double> angle = parseAngleRad(parts[i]);
    if (!angle) {
      return Error{field.label + ": angle " + std::to_string(i + 1) + ": " +
                   angle.error().message()};
    }
    anglesRad[i] = *angle;
  }
  return EulerForm{sequence, anglesRad};
}

}  // namespace

const std::vector<std::string>& rotationSpecKeys() {
  static const std::vector<std::string> keys = {"axis", "angle", "improper",       "sigma",
                                                "from", "to",    "half-turn-axis", "matrix",
                                                "quat", "euler"};
  return keys;
}

Result<RotationSpec> specFromFields(const std::vector<SpecField>& fields,
                                    const std::string& label) {
  std::map<std::string, const SpecField*> byKey;
  for (const SpecField& field : fields) {
    const auto& keys = rotationSpecKeys();
    if (std::find(keys.begin(), keys.end(), field.key) == keys.end()) {
      return Error{label + ": unknown key " + quoted(field.key) + suggestion(field.key)};
    }
    if (!byKey.emplace(field.key, &field).second) {
      return Error{field.label + ": given twice"};
    }
  }
  const auto has = [&](const char* key) { return byKey.count(key) != 0; };
  const auto field = [&](const char* key) -> const SpecField& { return *byKey.at(key); };

  // Exactly one form.
  std::vector<std::string> forms;
  for (const char* key : {"axis", "angle", "from", "to", "matrix", "quat", "euler"}) {
    if (has(key)) {
      forms.emplace_back(key);
    }
  }
  const auto formOf = [](const std::string& key) {
    return key == "angle" ? std::string("axis") : key == "to" ? std::string("from") : key;
  };
  for (const std::string& other : forms) {
    if (formOf(other) != formOf(forms.front())) {
      return Error{label + ": conflicting rotation forms " + field(forms.front().c_str()).label +
                   " and " + field(other.c_str()).label + ": give one form per rotation"};
    }
  }
  if (forms.empty()) {
    return Error{label + ": no rotation given (axis+angle, from+to, matrix, quat or euler)"};
  }
  const std::string form = formOf(forms.front());
  for (const char* key : {"improper", "sigma"}) {
    if (has(key) && form != "axis") {
      return Error{field(key).label + ": applies only to an axis and angle"};
    }
  }
  if (has("half-turn-axis") && form != "from") {
    return Error{field("half-turn-axis").label + ": applies only to from and to"};
  }
  for (const auto& [key, entry] : byKey) {
    if (isFlagKey(key) && !entry->value.empty() && entry->value != "true" &&
        entry->value != "false") {
      return Error{entry->label + ": expected no value, true or false, got " +
                   quoted(entry->value)};
    }
  }
  const bool improper = has("improper") && field("improper").value != "false";

  RotationSpec spec{MatrixForm{Eigen::Matrix3d::Identity()}, label};
  if (form == "axis") {
    if (!has("axis") || !has("angle")) {
      const char* given = has("axis") ? "axis" : "angle";
      const char* missing = has("axis") ? "angle" : "axis";
      return Error{field(given).label + ": needs " + missing + " as well"};
    }
    ROTVIZ_TRY_ASSIGN(Eigen::Vector3d axis, nonzeroVector(field("axis"), "the axis"));
    ROTVIZ_TRY_ASSIGN(double angle, labelled(field("angle"), parseAngleRad(field("angle").value)));
    int sigma = improper ? -1 : 1;
    if (has("sigma")) {
      ROTVIZ_TRY_ASSIGN(double value, labelled(field("sigma"), parseNumber(field("sigma").value)));
      if (value != 1.0 && value != -1.0) {
        return Error{field("sigma").label + ": sigma must be 1 or -1, got " +
                     quoted(field("sigma").value)};
      }
      if (improper && value != -1.0) {
        return Error{field("sigma").label + ": sigma=" + field("sigma").value +
                     " contradicts improper"};
      }
      sigma = value > 0 ? 1 : -1;
    }
    spec.form = AxisAngleForm{axis, angle, sigma};
  } else if (form == "from") {
    if (!has("from") || !has("to")) {
      const char* given = has("from") ? "from" : "to";
      const char* missing = has("from") ? "to" : "from";
      return Error{field(given).label + ": needs " + missing + " as well"};
    }
    ROTVIZ_TRY_ASSIGN(Eigen::Vector3d from, nonzeroVector(field("from"), "v_i"));
    ROTVIZ_TRY_ASSIGN(Eigen::Vector3d to, nonzeroVector(field("to"), "v_f"));
    FromToForm fromTo{from, to, std::nullopt};
    if (has("half-turn-axis")) {
      ROTVIZ_TRY_ASSIGN(Eigen::Vector3d axis, nonzeroVector(field("half-turn-axis"), "the axis"));
      fromTo.halfTurnAxis = axis;
    }
    spec.form = fromTo;
  } else if (form == "matrix") {
    ROTVIZ_TRY_ASSIGN(std::vector<double> values,
                      labelled(field("matrix"), parseNumberList(field("matrix").value, 9)));
    // Row-major in text; Eigen's default storage is column-major, so fill entry by entry.
    Eigen::Matrix3d matrix;
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        matrix(row, col) = (values)[3 * row + col];
      }
    }
    spec.form = MatrixForm{matrix};
  } else if (form == "quat") {
    ROTVIZ_TRY_ASSIGN(std::vector<double> values,
                      labelled(field("quat"), parseNumberList(field("quat").value, 4)));
    const auto& q = values;
    if (q[0] == 0.0 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0) {
      return Error{field("quat").label + ": the zero quaternion is not a rotation"};
    }
    // Text order is W,X,Y,Z, as is Eigen's Quaterniond(w, x, y, z) constructor.
    spec.form = QuaternionForm{Eigen::Quaterniond(q[0], q[1], q[2], q[3])};
  } else {
    ROTVIZ_TRY_ASSIGN(EulerForm euler, parseEuler(field("euler")));
    spec.form = euler;
  }
  return spec;
}

Result<RotationSpec> parseRotationSpec(std::string_view text, const std::string& label) {
  std::vector<SpecField> fields;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t semicolon = text.find(';', start);
    const std::string_view part = text.substr(
        start, semicolon == std::string_view::npos ? std::string_view::npos : semicolon - start);
    std::string_view body = part;
    while (!body.empty() && body.front() == ' ') {
      body.remove_prefix(1);
    }
    while (!body.empty() && body.back() == ' ') {
      body.remove_suffix(1);
    }
    if (!body.empty()) {
      const std::size_t equals = body.find('=');
      SpecField field;
      field.key = std::string(body.substr(0, equals));
      field.value = equals == std::string_view::npos ? "" : std::string(body.substr(equals + 1));
      if (equals == std::string_view::npos && !isFlagKey(field.key)) {
        const auto& keys = rotationSpecKeys();
        if (std::find(keys.begin(), keys.end(), field.key) == keys.end()) {
          return Error{label + ": unknown key " + quoted(field.key) + suggestion(field.key)};
        }
        return Error{label + ": expected key=value, got " + quoted(body)};
      }
      field.label = label + ": " + field.key;
      fields.push_back(std::move(field));
    }
    if (semicolon == std::string_view::npos) {
      break;
    }
    start = semicolon + 1;
  }
  if (fields.empty()) {
    return Error{label + ": empty rotation spec"};
  }
  return specFromFields(fields, label);
}

RotationSpec defaultExampleSpec() {
  const Eigen::Vector3d vi = Eigen::Vector3d(1.0, -1.0, 1.0) / std::sqrt(3.0);
  return RotationSpec{FromToForm{vi, Eigen::Vector3d(0.0, 0.0, -1.0), std::nullopt},
                      "the default example"};
}

Result<ResolvedRotation> resolveRotation(const RotationSpec& spec,
                                         const MatrixOptions& matrixOptions) {
  ResolvedRotation resolved;
  resolved.label = spec.label;
  const auto fail = [&](const Error& error) { return withContext(spec.label, error); };
  if (const auto* axisAngle = std::get_if<AxisAngleForm>(&spec.form)) {
    Result<Orthogonal> t =
        Orthogonal::fromAxisAngle(axisAngle->axis, axisAngle->angleRad, axisAngle->sigma);
    if (!t) {
      return fail(t.error());
    }
    resolved.transform = *t;
  } else if (const auto* fromTo = std::get_if<FromToForm>(&spec.form)) {
    Result<VectorRotation> r =
        Orthogonal::fromVectors(fromTo->from, fromTo->to, fromTo->halfTurnAxis);
    if (!r) {
      return fail(r.error());
    }
    resolved.transform = r->rotation;
    resolved.lambda = r->lambda;
    resolved.from = fromTo->from;
    resolved.to = fromTo->to;
    if (r->antiparallel) {
      resolved.notes.push_back(
          "v_i and v_f are antiparallel: any half-turn about an axis perpendicular to v_i "
          "takes one to the other; chose " +
          formatVector(*r->rotation.axis()) +
          (fromTo->halfTurnAxis ? std::string(" as given")
                                : std::string(" (v_i x e_k, e_k least aligned with v_i)")));
    }
  } else if (const auto* matrix = std::get_if<MatrixForm>(&spec.form)) {
    Result<MatrixInput> input = Orthogonal::fromMatrix(matrix->matrix, matrixOptions);
    if (!input) {
      return fail(input.error());
    }
    resolved.transform = input->transform;
    if (input->orthonormalized) {
      char buffer[160];
      std::snprintf(buffer, sizeof buffer,
                    "replaced the matrix by its nearest orthogonal matrix (the given one had "
                    "max |T^T T - I| = %.3g)",
                    input->inputOrthogonalityError);
      resolved.notes.emplace_back(buffer);
    }
  } else if (const auto* quaternion = std::get_if<QuaternionForm>(&spec.form)) {
    Result<Orthogonal> t = Orthogonal::fromQuaternion(quaternion->quaternion);
    if (!t) {
      return fail(t.error());
    }
    resolved.transform = *t;
  } else {
    const auto& euler = std::get<EulerForm>(spec.form);
    resolved.transform = fromEuler(euler.sequence, euler.anglesRad);
  }
  return resolved;
}

Result<Composition> resolveComposition(const std::vector<RotationSpec>& specs,
                                       const MatrixOptions& matrixOptions) {
  Composition composition;
  for (const RotationSpec& spec : specs) {
    Result<ResolvedRotation> step = resolveRotation(spec, matrixOptions);
    if (!step) {
      return step.error();
    }
    // A single step keeps its own canonical parameters; a product is decomposed afresh.
    composition.result =
        composition.steps.empty() ? step->transform : composition.result.then(step->transform);
    composition.lambda *= step->lambda;
    composition.steps.push_back(std::move(step).value());
  }
  if (!std::isfinite(composition.lambda) || composition.lambda == 0.0) {
    return Error{"the product of the length ratios of the steps is out of the range of double"};
  }
  return composition;
}

}  // namespace rotviz
