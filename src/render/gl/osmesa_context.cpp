// The OSMesa backend. libOSMesa is opened with dlopen on first use rather than linked: it
// pulls in LLVM (llvmpipe), whose loading and relocation costs ~40 ms per process, which the
// subcommands that draw nothing (solve, --help, the first process of a re-exec) should not pay.

#include <cstdlib>
#include <string>
#include <vector>

#include "backends.hpp"
#include "core_profile.hpp"
#include "dynamic_library.hpp"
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
  OSMesaContext (*createContextAttribs)(const int*, OSMesaContext) = nullptr;
  GLboolean (*makeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void (*destroyContext)(OSMesaContext) = nullptr;
  void* (*getProcAddress)(const char*) = nullptr;
  Result<void> loaded;  // why the library or one of its functions is missing
};

// Opened once per process and kept: the library cannot be unloaded while LLVM's state lives.
const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary library = [] {
    // The settings may name another file (a Mesa built elsewhere).
    markGlLibrariesOpened();
    return DynamicLibrary::load<OsmesaLibrary>(
        libraryNames(glSettings().osmesaLibrary,
                     {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}),
        "OSMesa", "apt-get install libosmesa6", [](DynamicLibrary& loaded, OsmesaLibrary& lib) {
          loaded.bind(lib.createContextAttribs, "OSMesaCreateContextAttribs");
          loaded.bind(lib.makeCurrent, "OSMesaMakeCurrent");
          loaded.bind(lib.destroyContext, "OSMesaDestroyContext");
          loaded.bind(lib.getProcAddress, "OSMesaGetProcAddress");
        });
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

  Result<void> makeCurrent() override {
    // Rendering goes to framebuffer objects; the window-system buffer is a single pixel.
    if (osmesa().makeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) != GL_TRUE) {
      return Error{"OSMesa: cannot make the context current"};
    }
    return {};
  }
  // OSMesa makes a context current on any thread without its being released first; unbinding
  // would only drop and remake its window-system buffer.
  void release() override {}
  void capabilities() { readCapabilities(); }
  [[nodiscard]] std::string backend() const override { return "OSMesa"; }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> pixel_;
};

void* osmesaProcAddress(const char* name) {
  return osmesa().getProcAddress(name);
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
  ROTVIZ_TRY(checkMesaOverrides());
  const OsmesaLibrary& lib = osmesa();
  if (!lib.loaded) {
    return lib.loaded.error();
  }
  const OSMesaContext context = newestCoreContext(
      [&](int major, int minor) {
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
        return lib.createContextAttribs(attributes, nullptr);
      },
      OSMesaContext{nullptr});
  if (context == nullptr) {
    return Error{
        "OSMesa: cannot create an OpenGL 3.3+ core-profile context (does its Mesa driver "
        "support the core profile?)"};
  }
  auto owned = std::make_unique<OsmesaContext>(context);
  ROTVIZ_TRY(owned->makeCurrent());
  if (Result<void> functions = gl::load(&osmesaProcAddress); !functions) {
    return withContext("OSMesa", functions.error());
  }
  owned->capabilities();
  return std::unique_ptr<GlContext>(std::move(owned));
}

Result<void> osmesaLoaded() {
  return osmesa().loaded;
}

}  // namespace rotviz::render
