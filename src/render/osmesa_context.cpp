// The OSMesa backend. libOSMesa is opened with dlopen on first use rather than linked: it
// pulls in LLVM (llvmpipe), whose loading and relocation costs ~40 ms per process, which the
// subcommands that draw nothing (solve, --help, the first process of a re-exec) should not pay.
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "gl.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::render {
namespace {

// From <GL/osmesa.h>, which cannot be included beside the core-profile header.
using OSMesaContext = struct osmesa_context*;
constexpr int kOsmesaFormat = 0x22;
constexpr int kOsmesaRgba = 0x1908;  // GL_RGBA
constexpr int kOsmesaDepthBits = 0x30;
constexpr int kOsmesaStencilBits = 0x31;
constexpr int kOsmesaProfile = 0x33;
constexpr int kOsmesaCoreProfile = 0x34;
constexpr int kOsmesaContextMajorVersion = 0x36;
constexpr int kOsmesaContextMinorVersion = 0x37;

struct OsmesaLibrary {
  void* handle = nullptr;
  OSMesaContext (*createContextAttribs)(const int*, OSMesaContext) = nullptr;
  GLboolean (*makeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void (*destroyContext)(OSMesaContext) = nullptr;
  void* (*getProcAddress)(const char*) = nullptr;
  std::string error;
};

// Opened once per process and kept: the library cannot be unloaded while LLVM's state lives.
const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary library = [] {
    OsmesaLibrary lib;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      lib.handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (lib.handle != nullptr) {
        break;
      }
    }
    if (lib.handle == nullptr) {
      lib.error = std::string("OSMesa: cannot load libOSMesa.so.8 (apt-get install libosmesa6): ") +
                  dlerror();
      return lib;
    }
    const auto symbol = [&](const char* name) {
      void* address = dlsym(lib.handle, name);
      if (address == nullptr && lib.error.empty()) {
        lib.error = std::string("OSMesa: libOSMesa has no ") + name;
      }
      return address;
    };
    lib.createContextAttribs =
        reinterpret_cast<decltype(lib.createContextAttribs)>(symbol("OSMesaCreateContextAttribs"));
    lib.makeCurrent = reinterpret_cast<decltype(lib.makeCurrent)>(symbol("OSMesaMakeCurrent"));
    lib.destroyContext =
        reinterpret_cast<decltype(lib.destroyContext)>(symbol("OSMesaDestroyContext"));
    lib.getProcAddress =
        reinterpret_cast<decltype(lib.getProcAddress)>(symbol("OSMesaGetProcAddress"));
    return lib;
  }();
  return library;
}

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(OSMesaContext context) : context_(context), pixel_(4, 0) {}
  ~OsmesaContext() override {
    // Unbind first: Mesa frees the window-system buffer only when it is no longer current.
    osmesa().makeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    osmesa().destroyContext(context_);
  }

  bool makeCurrent() {
    // Rendering goes to framebuffer objects; the window-system buffer is a single pixel.
    return osmesa().makeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
  }
  void capabilities() { readCapabilities(); }
  [[nodiscard]] std::string backend() const override { return "OSMesa"; }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> pixel_;
};

std::string glString(GLenum name) {
  const GLubyte* text = gl::GetString(name);
  return text == nullptr ? std::string("unknown")
                         : std::string(reinterpret_cast<const char*>(text));
}

void* osmesaProcAddress(const char* name) {
  return osmesa().getProcAddress(name);
}

}  // namespace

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

namespace {

// Mesa's debugging overrides that take from the OpenGL rotviz needs (3.3 core: extensions
// removed, a lower GL or GLSL version) make Mesa 22.3 crash inside context creation or at the
// first draw (-GL_ARB_uniform_buffer_object, MESA_GLSL_VERSION_OVERRIDE=110): refused first.
Result<bool> checkMesaOverrides() {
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
  const auto below = [](const char* name, double least) -> Result<bool> {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') {
      return true;
    }
    char* end = nullptr;
    const double version = std::strtod(value, &end);
    if (end == value || version < least) {
      return Error{std::string(name) + "=" + excerpt(value) +
                   ": rotviz needs OpenGL 3.3 and GLSL 330, and Mesa crashes when told less; "
                   "unset " +
                   name};
    }
    return true;
  };
  if (Result<bool> ok = below("MESA_GL_VERSION_OVERRIDE", 3.3); !ok) {
    return ok;
  }
  return below("MESA_GLSL_VERSION_OVERRIDE", 330.0);
}

}  // namespace

Result<std::unique_ptr<GlContext>> createOsmesaContext() {
  // Mesa 22.3's OSMesa crashes inside OSMesaCreateContextAttribs when GALLIUM_DRIVER names a
  // driver it has no software screen for (swrast, zink, a typo): check the variable first.
  if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver != nullptr && *driver != '\0') {
    const std::string name = driver;
    if (name != "llvmpipe" && name != "softpipe") {
      return Error{"GALLIUM_DRIVER=" + excerpt(name) +
                   ": OSMesa renders with llvmpipe or softpipe only; unset GALLIUM_DRIVER or set "
                   "it to one of those"};
    }
  }
  if (Result<bool> ok = checkMesaOverrides(); !ok) {
    return ok.error();
  }
  const OsmesaLibrary& lib = osmesa();
  if (!lib.error.empty()) {
    return Error{lib.error};
  }
  OSMesaContext context = nullptr;
  for (const auto& [major, minor] : {std::pair{4, 5}, std::pair{3, 3}}) {
    const int attributes[] = {kOsmesaFormat,
                              kOsmesaRgba,
                              kOsmesaDepthBits,
                              0,
                              kOsmesaStencilBits,
                              0,
                              kOsmesaProfile,
                              kOsmesaCoreProfile,
                              kOsmesaContextMajorVersion,
                              major,
                              kOsmesaContextMinorVersion,
                              minor,
                              0};
    context = lib.createContextAttribs(attributes, nullptr);
    if (context != nullptr) {
      break;
    }
  }
  if (context == nullptr) {
    return Error{
        "OSMesa: cannot create an OpenGL 3.3+ core-profile context (does its Mesa driver "
        "support the core profile?)"};
  }
  auto owned = std::make_unique<OsmesaContext>(context);
  if (!owned->makeCurrent()) {
    return Error{"OSMesa: cannot make the context current"};
  }
  if (const std::string missing = gl::load(&osmesaProcAddress); !missing.empty()) {
    return Error{"OSMesa: the OpenGL function " + missing + " is not available"};
  }
  owned->capabilities();
  return std::unique_ptr<GlContext>(std::move(owned));
}

Result<std::unique_ptr<GlContext>> createContext() {
  return createOsmesaContext();
}

}  // namespace rotviz::render
