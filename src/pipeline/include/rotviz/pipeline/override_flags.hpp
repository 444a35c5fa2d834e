// The flags of render and animate that set a scene's values (--theme, --view, --samples, …):
// each one's name, the type name of its value, its help, and how its text sets the Overrides,
// defined once. The CLI registers them from this table, so --help prints these texts; a program
// of its own can fill Overrides from the same text. (--size, --crop, the rotation's flags and
// the flags that choose files to read stay with the CLI.)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rotviz/pipeline/resolved_scene.hpp"

namespace rotviz {

struct OverrideFlag {
  const char* name;   // "--theme"
  const char* value;  // its value's type name, "THEME"; null: a switch, given or not
  std::string help;
  // Sets the overrides from the flag's text (a switch's is "true"). The error does not name the
  // flag: applyOverrideFlag prefixes it.
  Result<bool> (*apply)(Overrides& out, const std::string& text);
};

// The flags, in the order --help lists them.
const std::vector<OverrideFlag>& overrideFlags();

// Sets `out` from the text of the flag `name` (a switch: "true"); errors name the flag
// ("--theme: …"), as does one for a name the table does not hold.
Result<bool> applyOverrideFlag(Overrides& out, std::string_view name, const std::string& text);

}  // namespace rotviz
