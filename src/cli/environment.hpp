// What rotviz takes from the process's environment, read here and handed to the libraries as
// options (the libraries read no variable of rotviz's own).
#pragma once

#include <optional>

#include "rotviz/base/result.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/scene/mesh.hpp"

namespace rotviz::cli {

// SOURCE_DATE_EPOCH (reproducible-builds.org): a PDF's creation date in seconds since 1970,
// UTC; none when the variable is unset or empty. An error names the variable and its value
// when it is not a whole number of seconds from 0 to the year 9999.
Result<std::optional<long long>> creationTimeFromEnvironment();

// ROTVIZ_OSMESA_LIBRARY, ROTVIZ_EGL_LIBRARY, ROTVIZ_EGL_DEVICE and ROTVIZ_BACKEND, as the GL
// settings they are (each empty where its variable is unset or empty); main() configures the
// process with them before any command runs.
render::GlSettings glSettingsFromEnvironment();

// The limits of a mesh's import, with its output shown where ROTVIZ_MESH_IMPORT_STDERR is set
// (to anything, empty too): for debugging an import that fails.
MeshLimits meshLimitsFromEnvironment();

}  // namespace rotviz::cli
