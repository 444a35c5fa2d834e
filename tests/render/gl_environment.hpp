// One GL context and renderer for the whole test binary, created on first use, on the backend
// ROTVIZ_BACKEND names (CTest runs the GL tests once per backend).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "rotviz/render/renderer.hpp"

namespace rotviz::render::test {

struct GlEnvironment {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
};

inline GlEnvironment& glEnvironment() {
  static GlEnvironment environment = [] {
    GlEnvironment e;
    // The test's environment, as the CLI hands ROTVIZ_BACKEND over (the library reads none).
    GlSettings settings = glSettings();
    if (const char* chosen = std::getenv("ROTVIZ_BACKEND"); chosen != nullptr) {
      settings.backend = chosen;
    }
    if (Result<void> set = configureGl(settings); !set) {
      ADD_FAILURE() << set.error().message();
      return e;
    }
    Result<Backend> backend = defaultBackend();
    if (!backend) {
      ADD_FAILURE() << backend.error().message();
      return e;
    }
    Result<std::unique_ptr<GlContext>> context = createContext(*backend);
    if (!context) {
      ADD_FAILURE() << context.error().message();
      return e;
    }
    e.context = std::move(context).value();
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create(*e.context);
    if (!renderer) {
      ADD_FAILURE() << renderer.error().message();
      return e;
    }
    e.renderer = std::move(renderer).value();
    return e;
  }();
  return environment;
}

// Composes the specs ("axis=…;angle=…"), or the default example when there are none.
inline Composition rotationOf(const std::vector<std::string>& specs) {
  std::vector<RotationSpec> parsed;
  for (const std::string& text : specs) {
    parsed.push_back(*parseRotationSpec(text, "test"));
  }
  if (parsed.empty()) {
    parsed.push_back(defaultExampleSpec());
  }
  return *resolveComposition(parsed);
}

}  // namespace rotviz::render::test
