#include "environment.hpp"

#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>

#include "rotviz/scene/values.hpp"

namespace rotviz::cli {

Result<std::optional<long long>> creationTimeFromEnvironment() {
  const char* value = std::getenv("SOURCE_DATE_EPOCH");
  if (value == nullptr || *value == '\0') {
    return std::optional<long long>();
  }
  const std::string_view text = value;
  long long seconds = 0;
  const auto [end, failed] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  // 253402300799: 9999-12-31T23:59:59Z, the last date a PDF's date string can hold.
  constexpr long long kLastSecond = 253402300799LL;
  if (failed != std::errc() || end != text.data() + text.size() || seconds < 0 ||
      seconds > kLastSecond) {
    return Error{"SOURCE_DATE_EPOCH=" + excerpt(std::string(text)) +
                 ": not a whole number of seconds since 1970-01-01T00:00:00Z (at most " +
                 std::to_string(kLastSecond) + ")"};
  }
  return std::optional<long long>(seconds);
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
