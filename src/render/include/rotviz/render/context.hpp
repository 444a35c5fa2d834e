// The GL context rotviz renders with: created once per process (or test fixture), owned by one
// object and passed down — no global context. OSMesa (software, no display, no GPU) is the
// backend today; the interface leaves room for an EGL one beside it.
#pragma once

#include <memory>
#include <string>

#include "rotviz/core/result.hpp"

namespace rotviz::render {

class GlContext {
 public:
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  virtual ~GlContext() = default;

  [[nodiscard]] virtual std::string backend() const = 0;  // "OSMesa"
  // GL_RENDERER and GL_VERSION, for diagnostics (`rotviz render --verbose`).
  [[nodiscard]] const std::string& renderer() const { return renderer_; }
  [[nodiscard]] const std::string& version() const { return version_; }
  // The largest MSAA sample count and image side the context supports.
  [[nodiscard]] int maxSamples() const { return maxSamples_; }
  [[nodiscard]] int maxImageSize() const { return maxImageSize_; }

 protected:
  // Reads renderer, version and limits from the current context.
  void readCapabilities();

 private:
  std::string renderer_;
  std::string version_;
  int maxSamples_ = 1;
  int maxImageSize_ = 0;
};

// An OpenGL core-profile context on OSMesa (4.5, or 3.3 at least), current on this thread.
// Errors say which backend failed and why.
Result<std::unique_ptr<GlContext>> createOsmesaContext();

// The default backend.
Result<std::unique_ptr<GlContext>> createContext();

}  // namespace rotviz::render
