// What the two GL backends (osmesa_context.cpp, egl_context.cpp) share with context.cpp, which
// chooses between them. Private to rotviz::render.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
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

// Whether the backend's library loads, with all it needs; else why not. Loads it on first
// call.
Result<void> osmesaLoaded();
Result<void> eglLoaded();

}  // namespace rotviz::render
