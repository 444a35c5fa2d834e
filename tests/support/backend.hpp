// Which GL backend a test's rotviz process draws through, by createContext's rule: the one
// ROTVIZ_BACKEND names, or for auto OSMesa where its library loads and EGL otherwise.
#pragma once

#include <dlfcn.h>

#include <cstdlib>
#include <string>

namespace rotviz::test {

// Whether the library loads (it stays loaded: Mesa's libraries are not to be unloaded).
inline bool libraryLoads(const char* name) {
  return dlopen(name, RTLD_NOW | RTLD_LOCAL) != nullptr;
}

inline bool osmesaLoads() {
  static const bool loads = libraryLoads("libOSMesa.so.8");
  return loads;
}

inline bool eglLoads() {
  static const bool loads = libraryLoads("libEGL.so.1");
  return loads;
}

// "OSMesa" or "EGL", as GlContext::backend() names them.
inline std::string expectedBackend() {
  const char* chosen = std::getenv("ROTVIZ_BACKEND");
  const std::string name = chosen == nullptr ? "" : chosen;
  if (name == "egl") {
    return "EGL";
  }
  if (name == "osmesa") {
    return "OSMesa";
  }
  return osmesaLoads() ? "OSMesa" : "EGL";
}

}  // namespace rotviz::test
