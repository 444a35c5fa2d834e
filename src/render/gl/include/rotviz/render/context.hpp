// The GL context rotviz renders with: created once per process (or test fixture), owned by one
// object and passed down — no global context. Two backends, both without a display and both
// loaded at run time (dlopen), so that one binary runs where either library is installed:
// OSMesa (Mesa's off-screen library, software: llvmpipe) and EGL (Mesa's surfaceless platform,
// or an EGL device: a GPU's driver, NVIDIA's included, or Mesa's software device).
#pragma once

#include <memory>
#include <string>

#include "rotviz/base/result.hpp"

namespace rotviz::render {

enum class Backend {
  Auto,    // OSMesa where libOSMesa loads, EGL otherwise
  Osmesa,  // libOSMesa.so.8
  Egl,     // libEGL.so.1
};

// "auto", "osmesa", "egl". Anything else is an error naming `source` ("--backend").
Result<Backend> parseBackend(const std::string& name, const std::string& source);

// Where the process's GL comes from. The CLI fills it from ROTVIZ_OSMESA_LIBRARY,
// ROTVIZ_EGL_LIBRARY, ROTVIZ_EGL_DEVICE and ROTVIZ_BACKEND (whose names the errors give); a library
// user sets what it needs. The libraries read none of these variables themselves.
struct GlSettings {
  std::string osmesaLibrary;  // a file to open instead of libOSMesa.so.8 (empty: the system's)
  std::string eglLibrary;     // a file to open instead of libEGL.so.1 (empty: the system's)
  // The EGL display: "surfaceless" (Mesa's surfaceless platform), or N, device N of
  // eglQueryDevicesEXT's list; empty: as createContext says.
  std::string eglDevice;
  // The backend to draw through when none is asked for: "auto", "osmesa" or "egl" (empty:
  // auto); the CLI's ROTVIZ_BACKEND. Read by defaultBackend(), which checks it.
  std::string backend;
};
// Sets the settings the process's GL libraries are opened with and its EGL displays chosen
// by. The libraries are opened once a process, when the first context is made (or a backend is
// first looked for): other libraries or another EGL device after that are refused. Not for
// calling while another thread makes a context or chooses a backend.
Result<void> configureGl(const GlSettings& settings);
// What configureGl set (all empty before).
const GlSettings& glSettings();
// GlSettings::backend, or Auto when it is empty; an error names ROTVIZ_BACKEND (the setting's
// name on the command line's side) when it holds anything else.
Result<Backend> defaultBackend();

class GlContext {
 public:
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  virtual ~GlContext() = default;

  [[nodiscard]] virtual std::string backend() const = 0;  // "OSMesa", "EGL"
  // Makes this context current on the calling thread (it is when created).
  virtual Result<void> makeCurrent() = 0;
  // Makes no context current on the calling thread, where this one is: another thread may then
  // make it current (EGL refuses a context current on another thread; OSMesa does not mind).
  virtual void release() = 0;
  // Where it draws, for EGL: "surfaceless" or "device 1 (/dev/dri/renderD128)"; for OSMesa
  // empty (it has one way only).
  [[nodiscard]] virtual std::string device() const { return {}; }
  // The backend and its device: "OSMesa", "EGL surfaceless" (`--verbose`, the PNG's
  // rotviz-stack chunk).
  [[nodiscard]] std::string description() const {
    const std::string where = device();
    return where.empty() ? backend() : backend() + " " + where;
  }
  // GL_RENDERER and GL_VERSION, for diagnostics (`rotviz render --verbose`).
  [[nodiscard]] const std::string& renderer() const { return renderer_; }
  [[nodiscard]] const std::string& version() const { return version_; }
  // The largest MSAA sample count and image side the context supports.
  [[nodiscard]] int maxSamples() const { return maxSamples_; }
  [[nodiscard]] int maxImageSize() const { return maxImageSize_; }
  // Why the context is not of the backend the user named (GlSettings::osmesaLibrary did not
  // load, and Auto drew through EGL instead); empty when it is. The caller says it as a warning.
  [[nodiscard]] const std::string& fallback() const { return fallback_; }
  void setFallback(std::string why) { fallback_ = std::move(why); }

 protected:
  // Reads renderer, version and limits from the current context.
  void readCapabilities();

 private:
  std::string renderer_;
  std::string version_;
  int maxSamples_ = 1;
  int maxImageSize_ = 0;
  std::string fallback_;
};

// An OpenGL core-profile context (4.5, or 3.3 at least), current on this thread, on the
// backend asked for; errors say which backend failed and why.
// - Auto tries OSMesa, then EGL; when neither library loads it says so in one line naming
//   both and the Debian packages that bring them.
// - EGL draws, unless GlSettings::eglDevice says otherwise, on the first EGL device that is not
//   a software one (a GPU), else on Mesa's surfaceless platform (llvmpipe), else on Mesa's
//   software device.
// - A process draws through one backend, its first context's: Auto then takes that one too,
//   and asking for the other is an error.
// - GlSettings may name other files to load than libOSMesa.so.8 and libEGL.so.1.
Result<std::unique_ptr<GlContext>> createContext(Backend backend = Backend::Auto);

}  // namespace rotviz::render
