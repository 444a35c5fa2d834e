#include "rotation_options.hpp"

#include "rotviz/scene/values.hpp"

namespace rotviz::cli {

void RotationOptions::addTo(CLI::App& app) {
  flags_ = {
      {"axis", "--axis", {}, nullptr},     {"angle", "--angle", {}, nullptr},
      {"sigma", "--sigma", {}, nullptr},   {"from", "--from", {}, nullptr},
      {"to", "--to", {}, nullptr},         {"half-turn-axis", "--half-turn-axis", {}, nullptr},
      {"matrix", "--matrix", {}, nullptr}, {"quat", "--quat", {}, nullptr},
      {"euler", "--euler", {}, nullptr},
  };
  const auto help = [](const std::string& key) -> std::string {
    if (key == "axis")
      return "rotation axis X,Y,Z (any nonzero length), with --angle";
    if (key == "angle")
      return "rotation angle: 30deg, 0.5rad, or a bare number in degrees";
    if (key == "sigma")
      return "1 (proper, default) or -1 (improper) for --axis/--angle";
    if (key == "from")
      return "initial vector v_i X,Y,Z, with --to";
    if (key == "to")
      return "final vector v_f X,Y,Z: the rotation takes v_i's direction to v_f's";
    if (key == "half-turn-axis")
      return "axis X,Y,Z (perpendicular to v_i) used when --from and --to are antiparallel";
    if (key == "matrix")
      return "a11,a12,a13,a21,...,a33 row-major; orthogonal within --tol";
    if (key == "quat")
      return "quaternion W,X,Y,Z (normalised; zero is an error)";
    return "SEQ:A,B,C Euler angles; ZYX upper case intrinsic, xyz lower case extrinsic";
  };
  const auto typeName = [](const std::string& key) -> std::string {
    if (key == "angle")
      return "ANGLE";
    if (key == "sigma")
      return "1|-1";
    if (key == "matrix")
      return "A11,...,A33";
    if (key == "quat")
      return "W,X,Y,Z";
    if (key == "euler")
      return "SEQ:A,B,C";
    return "X,Y,Z";
  };
  for (Flag& flag : flags_) {
    flag.option = app.add_option(flag.name, flag.value, help(flag.key))
                      ->group("Rotation")
                      ->type_name(typeName(flag.key))
                      ->allow_extra_args(false);
  }
  improperOption_ =
      app.add_flag("--improper", improper_, "make --axis/--angle the improper T(-1, n, theta)")
          ->group("Rotation");
  rotationOption_ =
      app.add_option("--rotation", rotations_,
                     "a factor of a composition, repeatable, first given acts first: key=value "
                     "pairs joined by ';' (axis=0,0,1;angle=30deg, from=..;to=.., matrix=.., "
                     "quat=.., euler=.., improper)")
          ->group("Rotation")
          ->type_name("SPEC")
          ->allow_extra_args(false)
          ->take_all();
  tolOption_ =
      app.add_option("--tol", tol_, "tolerance on max |T^T T - I| for matrices (default 1e-9)")
          ->group("Rotation");
  app.add_flag("--orthonormalize", orthonormalize_,
               "replace a matrix by its nearest orthogonal matrix instead of rejecting it")
      ->group("Rotation");
}

Result<std::vector<RotationSpec>> RotationOptions::specs() const {
  std::vector<SpecField> fields;
  for (const Flag& flag : flags_) {
    if (flag.option->count() > 0) {
      fields.push_back({flag.key, flag.value, flag.name});
    }
  }
  if (improperOption_->count() > 0 && improper_) {
    fields.push_back({"improper", "", "--improper"});
  }
  std::vector<RotationSpec> result;
  if (!rotations_.empty()) {
    if (!fields.empty()) {
      return Error{"conflicting options " + fields.front().label +
                   " and --rotation: give the rotation either as flags or as --rotation specs"};
    }
    for (std::size_t i = 0; i < rotations_.size(); ++i) {
      const std::string label =
          "--rotation " + std::to_string(i + 1) + " " + rotviz::quoted(rotations_[i]);
      Result<RotationSpec> spec = parseRotationSpec(rotations_[i], label);
      if (!spec) {
        return spec.error();
      }
      result.push_back(std::move(spec).value());
    }
    return result;
  }
  if (fields.empty()) {
    return result;  // the caller uses the default example
  }
  // Name the spec by its flags, so that "--matrix: matrix is not orthogonal …" says which.
  std::string label;
  for (const SpecField& field : fields) {
    label += (label.empty() ? "" : "/") + field.label;
  }
  Result<RotationSpec> spec = specFromFields(fields, label);
  if (!spec) {
    return spec.error();
  }
  result.push_back(std::move(spec).value());
  return result;
}

Result<RotationOverrides> RotationOptions::overrides() const {
  RotationOverrides out;
  out.matrix.orthonormalize = orthonormalize_;
  if (tolOption_->count() > 0) {
    Result<double> tol = parseNumber(tol_);
    if (!tol) {
      return withContext("--tol", tol.error());
    }
    if (*tol < 0.0) {
      return Error{"--tol: must not be negative, got " + rotviz::quoted(tol_)};
    }
    out.matrix.tol = *tol;
  }
  Result<std::vector<RotationSpec>> given = specs();
  if (!given) {
    return given.error();
  }
  out.specs = std::move(given).value();
  out.composition = !rotations_.empty();
  return out;
}

Result<RotationChoice> RotationOptions::resolve(const std::vector<RotationSpec>& fallback) const {
  Result<RotationOverrides> given = overrides();
  if (!given) {
    return given.error();
  }
  return resolveRotation(*given, fallback);
}

}  // namespace rotviz::cli
