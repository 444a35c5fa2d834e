// What rotviz takes from the process's environment, read here and handed to the libraries as
// options (the libraries read no variable of rotviz's own).
#pragma once

#include <optional>

#include "rotviz/core/result.hpp"

namespace rotviz::cli {

// SOURCE_DATE_EPOCH (reproducible-builds.org): a PDF's creation date in seconds since 1970,
// UTC; none when the variable is unset or empty. An error names the variable and its value
// when it is not a whole number of seconds from 0 to the year 9999.
Result<std::optional<long long>> creationTimeFromEnvironment();

}  // namespace rotviz::cli
