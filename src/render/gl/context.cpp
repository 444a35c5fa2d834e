// Choosing the GL backend, and what every backend's context reads from the driver.
#include "rotviz/render/context.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "backends.hpp"
#include "dynamic_library.hpp"
#include "gl.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::render {
namespace {

std::string glString(GLenum name) {
  const GLubyte* text = gl::GetString(name);
  return text == nullptr ? std::string("unknown")
                         : std::string(reinterpret_cast<const char*>(text));
}

GlSettings& settingsStore() {
  static GlSettings settings;
  return settings;
}
std::atomic<bool>& librariesOpened() {
  static std::atomic<bool> opened{false};
  return opened;
}

}  // namespace

Result<void> configureGl(const GlSettings& settings) {
  const GlSettings& now = settingsStore();
  // The backend asked for by default may change; what the libraries were opened with may not.
  if (librariesOpened().load() &&
      (settings.osmesaLibrary != now.osmesaLibrary || settings.eglLibrary != now.eglLibrary ||
       settings.eglDevice != now.eglDevice)) {
    return Error{"the GL libraries are open already: configureGl comes before the first context"};
  }
  settingsStore() = settings;
  return {};
}

const GlSettings& glSettings() {
  return settingsStore();
}

void markGlLibrariesOpened() {
  librariesOpened().store(true);
}

Result<Backend> parseBackend(const std::string& name, const std::string& source) {
  if (name == "auto") {
    return Backend::Auto;
  }
  if (name == "osmesa") {
    return Backend::Osmesa;
  }
  if (name == "egl") {
    return Backend::Egl;
  }
  return withContext(source, Error{excerpt(name) + ": not a backend (auto, osmesa or egl)"});
}

Result<Backend> defaultBackend() {
  const std::string& value = glSettings().backend;
  if (value.empty()) {
    return Backend::Auto;
  }
  Result<Backend> backend = parseBackend(value, "ROTVIZ_BACKEND");
  if (!backend) {
    return Error{"ROTVIZ_BACKEND=" + excerpt(value) + ": not a backend (auto, osmesa or egl)"};
  }
  return backend;
}

void GlContext::readCapabilities() {
  renderer_ = glString(GL_RENDERER);
  version_ = glString(GL_VERSION);
  GLint samples = 1;
  gl::GetIntegerv(GL_MAX_SAMPLES, &samples);
  maxSamples_ = samples > 0 ? samples : 1;
  GLint renderbuffer = 0;
  GLint texture = 0;
  std::array<GLint, 2> viewport{};
  gl::GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  gl::GetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  gl::GetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport.data());
  maxImageSize_ = std::min({renderbuffer, texture, viewport[0], viewport[1]});
}

// Mesa's debugging overrides that take from the OpenGL rotviz needs (3.3 core: extensions
// removed, a lower GL or GLSL version) make Mesa 22.3 crash inside context creation or at the
// first draw (-GL_ARB_uniform_buffer_object, MESA_GLSL_VERSION_OVERRIDE=110): refused first.
Result<void> checkMesaOverrides() {
  if (const char* list = std::getenv("MESA_EXTENSION_OVERRIDE"); list != nullptr) {
    std::istringstream words(list);
    for (std::string word; words >> word;) {
      if (word.starts_with("-")) {
        return Error{"MESA_EXTENSION_OVERRIDE: " + excerpt(word) +
                     ": removing OpenGL extensions makes Mesa crash; unset "
                     "MESA_EXTENSION_OVERRIDE (or only add extensions with +)"};
      }
    }
  }
  const auto below = [](const char* name, double least) -> Result<void> {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') {
      return {};
    }
    char* end = nullptr;
    const double version = std::strtod(value, &end);
    if (end == value || version < least) {
      return Error{std::string(name) + "=" + excerpt(value) +
                   ": rotviz needs OpenGL 3.3 and GLSL 330, and Mesa crashes when told less; "
                   "unset " +
                   name};
    }
    return {};
  };
  if (Result<void> ok = below("MESA_GL_VERSION_OVERRIDE", 3.3); !ok) {
    return ok;
  }
  return below("MESA_GLSL_VERSION_OVERRIDE", 330.0);
}

namespace {

// The GL functions are process-wide pointers (gl.hpp) loaded from one backend's library, so a
// process draws through the backend of its first context only.
std::optional<Backend>& processBackend() {
  static std::optional<Backend> backend;
  return backend;
}

std::string nameOf(Backend backend) {
  return backend == Backend::Osmesa ? "OSMesa" : "EGL";
}

Result<std::unique_ptr<GlContext>> createOn(Backend backend) {
  if (processBackend() && *processBackend() != backend) {
    return Error{"this process already draws through " + nameOf(*processBackend()) +
                 " and cannot also draw through " + nameOf(backend) +
                 " (one backend a process: the OpenGL functions are loaded from one library)"};
  }
  Result<std::unique_ptr<GlContext>> context =
      backend == Backend::Osmesa ? createOsmesaContext() : createEglContext();
  if (context) {
    processBackend() = backend;
  }
  return context;
}

}  // namespace

Result<std::unique_ptr<GlContext>> createContext(Backend backend) {
  if (backend != Backend::Auto) {
    return createOn(backend);
  }
  if (processBackend()) {
    return createOn(*processBackend());
  }
  const Result<void> osmesaLoads = osmesaLoaded();
  if (osmesaLoads) {
    return createOn(Backend::Osmesa);
  }
  if (eglLoaded()) {
    Result<std::unique_ptr<GlContext>> egl = createOn(Backend::Egl);
    // A library the user named that does not load is said, not passed over.
    if (egl && !glSettings().osmesaLibrary.empty()) {
      (*egl)->setFallback(osmesaLoads.error().message() + "; drawing through EGL instead");
    }
    return egl;
  }
  const std::string osmesa = libraryNames(glSettings().osmesaLibrary, {"libOSMesa.so.8"}).front();
  const std::string egl = libraryNames(glSettings().eglLibrary, {"libEGL.so.1"}).front();
  return Error{"no OpenGL backend: neither " + osmesa + " (OSMesa) nor " + egl +
               " (EGL) loads; install one of them (Debian: apt-get install libosmesa6, or "
               "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)"};
}

}  // namespace rotviz::render
