// The flags that set a key of a settings group ("--dpi 300" sets image.dpi), read by that key's
// row of the group's field table: the flag's text is checked as the scene file's key is, with
// the same range, units and names.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/settings.hpp"

namespace rotviz {

// Reads `text`, given to `flag` ("--dpi"), into the key of `into` that the flag sets; a
// switch's text is ignored. nullopt: no row of the tables reads that flag. The error does not
// name the flag (the caller puts it in front).
std::optional<Result<void>> readSettingFlag(std::string_view flag, const std::string& text,
                                            Settings& into);

}  // namespace rotviz
