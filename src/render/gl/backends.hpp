// What the two GL backends (osmesa_context.cpp, egl_context.cpp) share with context.cpp, which
// chooses between them. Private to rotviz::render.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rotviz/core/result.hpp"
#include "rotviz/render/context.hpp"

namespace rotviz::render {

// Each backend's context, as createContext describes (which calls them, once it has checked
// that the process draws through no other backend).
Result<std::unique_ptr<GlContext>> createOsmesaContext();
Result<std::unique_ptr<GlContext>> createEglContext();

// Refuses Mesa's debugging overrides that take from the OpenGL rotviz needs, which make Mesa
// crash rather than fail (either backend: both load the same driver).
Result<void> checkMesaOverrides();

// Marks the process's GL libraries as opened: configureGl refuses other settings from then on.
// Each backend's loader calls it before it opens its library.
void markGlLibrariesOpened();

// Why the backend's library does not load, or empty when it does. Loads it on first call.
std::string osmesaLoadError();
std::string eglLoadError();

}  // namespace rotviz::render
