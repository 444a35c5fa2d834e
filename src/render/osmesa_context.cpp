// The OSMesa backend. This file includes OSMesa's header (and so <GL/gl.h>); the rest of the
// renderer uses the core-profile header gl.hpp, which must not meet it in one translation unit.
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <vector>

#include "rotviz/render/context.hpp"

namespace rotviz::render {
namespace {

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(OSMesaContext context) : context_(context), pixel_(4, 0) {}
  ~OsmesaContext() override {
    // Unbind first: Mesa frees the window-system buffer only when it is no longer current.
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }

  bool makeCurrent() {
    // Rendering goes to framebuffer objects; the window-system buffer is a single pixel.
    return OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
  }
  void capabilities() { readCapabilities(); }
  [[nodiscard]] std::string backend() const override { return "OSMesa"; }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> pixel_;
};

std::string glString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text == nullptr ? std::string("unknown")
                         : std::string(reinterpret_cast<const char*>(text));
}

}  // namespace

void GlContext::readCapabilities() {
  renderer_ = glString(GL_RENDERER);
  version_ = glString(GL_VERSION);
  GLint samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &samples);
  maxSamples_ = samples > 0 ? samples : 1;
  GLint renderbuffer = 0;
  GLint texture = 0;
  std::array<GLint, 2> viewport{};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport.data());
  maxImageSize_ = std::min({renderbuffer, texture, viewport[0], viewport[1]});
}

Result<std::unique_ptr<GlContext>> createOsmesaContext() {
  OSMesaContext context = nullptr;
  for (const auto& [major, minor] : {std::pair{4, 5}, std::pair{3, 3}}) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              major,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              minor,
                              0};
    context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context != nullptr) {
      break;
    }
  }
  if (context == nullptr) {
    return Error{
        "OSMesa: cannot create an OpenGL 3.3+ core-profile context (is libosmesa6 installed, "
        "and does its Mesa driver support the core profile?)"};
  }
  auto owned = std::make_unique<OsmesaContext>(context);
  if (!owned->makeCurrent()) {
    return Error{"OSMesa: cannot make the context current"};
  }
  owned->capabilities();
  return std::unique_ptr<GlContext>(std::move(owned));
}

Result<std::unique_ptr<GlContext>> createContext() {
  return createOsmesaContext();
}

}  // namespace rotviz::render
