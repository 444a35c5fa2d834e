// The flags of render and animate that set a scene's values (--theme, --view, --samples, …):
// each one's name, the type name of its value, its help, and how its text sets the Overrides,
// defined once. The CLI registers them from this table, so --help prints these texts; a program
// of its own can fill Overrides from the same text. (--size, --crop, the rotation's flags and
// the flags that choose files to read stay with the CLI.)
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/scene/rotation_spec.hpp"

namespace rotviz {

struct OverrideFlag {
  const char* name;   // "--theme"
  const char* value;  // its value's type name, "THEME"; null: a switch, given or not
  std::string help;
  // Sets the overrides from the flag's text (a switch's is "true"). The error does not name the
  // flag: applyOverrideFlag prefixes it. Null: the flag sets a key of a settings group, and
  // that key's row of the group's field table reads it (rotviz/scene/setting_flags.hpp).
  Result<void> (*apply)(Overrides& out, const std::string& text) = nullptr;
};

// The flags, in the order --help lists them.
const std::vector<OverrideFlag>& overrideFlags();

// Sets `out` from the text of the flag `name` (a switch: "true"); errors name the flag
// ("--theme: …"), as does one for a name the table does not hold.
Result<void> applyOverrideFlag(Overrides& out, std::string_view name, const std::string& text);

// The rotation's flags of solve, render and animate that give one rotation by its keys
// (--axis with --angle, --from with --to, --matrix, …): each one's spec key, flag, value type and
// help. --improper, --rotation, --tol and --orthonormalize are besides them (rotationOverrides).
struct RotationFlag {
  const char* key;   // the spec key it fills ("half-turn-axis")
  const char* name;  // "--half-turn-axis"
  const char* value;
  const char* help;
};
const std::vector<RotationFlag>& rotationFlags();

// The rotation flags as given: the key flags and --improper as fields of one spec (key, text,
// flag), or the --rotation specs of a composition (first given acts first), not both; --tol's
// text, if given; --orthonormalize. Nothing given: no specs (the caller's default).
struct RotationFlagValues {
  std::vector<SpecField> fields;
  std::vector<std::string> rotations;
  std::optional<std::string> tol;
  bool orthonormalize = false;
  // How messages name the specs and the tolerance ("--rotation 2 \"…\": …", "--tol: …"): a
  // caller whose inputs are not flags gives its own names.
  std::string rotationName = "--rotation";
  std::string tolName = "--tol";
};
// Errors name the flags ("--matrix: …", "--rotation 2 \"…\": …").
Result<RotationOverrides> rotationOverrides(const RotationFlagValues& given);

}  // namespace rotviz
