#include "rotation_options.hpp"

#include "rotviz/pipeline/override_flags.hpp"

namespace rotviz::cli {

void RotationOptions::addTo(CLI::App& app) {
  flags_.clear();
  for (const RotationFlag& flag : rotationFlags()) {
    flags_.push_back({flag.key, flag.name, {}, nullptr});
  }
  // Registered once flags_ holds them all, so that each value stays where CLI11 writes it.
  for (std::size_t k = 0; k < flags_.size(); ++k) {
    const RotationFlag& flag = rotationFlags()[k];
    flags_[k].option = app.add_option(flag.name, flags_[k].value, flag.help)
                           ->group("Rotation")
                           ->type_name(flag.value)
                           ->allow_extra_args(false);
  }
  improperOption_ =
      app.add_flag("--improper", improper_, "make --axis/--angle the improper T(-1, n, theta)")
          ->group("Rotation");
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

Result<RotationOverrides> RotationOptions::overrides() const {
  RotationFlagValues given;
  for (const Flag& flag : flags_) {
    if (flag.option->count() > 0) {
      given.fields.push_back({flag.key, flag.value, flag.name});
    }
  }
  if (improperOption_->count() > 0 && improper_) {
    given.fields.push_back({"improper", "", "--improper"});
  }
  given.rotations = rotations_;
  if (tolOption_->count() > 0) {
    given.tol = tol_;
  }
  given.orthonormalize = orthonormalize_;
  return rotationOverrides(given);
}

Result<RotationChoice> RotationOptions::resolve(const std::vector<RotationSpec>& fallback) const {
  ROTVIZ_TRY_ASSIGN(RotationOverrides given, overrides());
  return resolveRotation(given, fallback);
}

}  // namespace rotviz::cli
