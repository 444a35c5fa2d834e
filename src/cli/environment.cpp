#include "environment.hpp"

#include <cstdlib>
#include <string>

#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::cli {

Result<std::optional<long long>> creationTimeFromEnvironment() {
  const char* value = std::getenv("SOURCE_DATE_EPOCH");
  if (value == nullptr) {
    return std::optional<long long>();
  }
  Result<std::optional<long long>> seconds = parseCreationTime(value);
  if (!seconds) {
    return withContext("SOURCE_DATE_EPOCH=" + excerpt(value), seconds.error());
  }
  return seconds;
}

render::GlSettings glSettingsFromEnvironment() {
  const auto variable = [](const char* name) {
    const char* value = std::getenv(name);
    return value == nullptr ? std::string() : std::string(value);
  };
  render::GlSettings settings;
  settings.osmesaLibrary = variable("ROTVIZ_OSMESA_LIBRARY");
  settings.eglLibrary = variable("ROTVIZ_EGL_LIBRARY");
  settings.eglDevice = variable("ROTVIZ_EGL_DEVICE");
  settings.backend = variable("ROTVIZ_BACKEND");
  return settings;
}

MeshLimits meshLimitsFromEnvironment() {
  MeshLimits limits;
  limits.importOutput = std::getenv("ROTVIZ_MESH_IMPORT_STDERR") != nullptr;
  return limits;
}

}  // namespace rotviz::cli
