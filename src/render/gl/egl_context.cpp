// The EGL backend, with no window system: an EGL device (EGL_EXT_platform_device: a GPU's
// driver, NVIDIA's included, or Mesa's software device) or Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless). Like OSMesa, libEGL is opened with dlopen on first use, so
// that one binary runs where either library is installed and `solve` loads neither; the GL
// functions come from eglGetProcAddress (EGL 1.5 returns core functions too).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

// Function-pointer types only, and no X11 headers: nothing here links libEGL or needs a display.
#define EGL_EGL_PROTOTYPES 0  // NOLINT(cppcoreguidelines-macro-usage)
#define EGL_NO_X11            // NOLINT(cppcoreguidelines-macro-usage)
#include <EGL/egl.h>
#include <EGL/eglext.h>

#ifndef EGL_DRM_RENDER_NODE_FILE_EXT  // EGL_EXT_device_drm_render_node, newer than some headers
#define EGL_DRM_RENDER_NODE_FILE_EXT 0x3377  // NOLINT(cppcoreguidelines-macro-usage)
#endif

#include "backends.hpp"
#include "core_profile.hpp"
#include "dynamic_library.hpp"
#include "gl.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::render {
namespace {

struct EglLibrary {
  PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
  PFNEGLQUERYSTRINGPROC queryString = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC createPbufferSurface = nullptr;
  PFNEGLDESTROYSURFACEPROC destroySurface = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  // Client extensions, through getProcAddress; null where the library lacks them.
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  std::string clientExtensions;
  Result<void> loaded;  // why the library, one of its functions or an extension is missing
};

bool hasExtension(const std::string& list, const std::string& name) {
  std::size_t at = 0;
  while ((at = list.find(name, at)) != std::string::npos) {
    const std::size_t end = at + name.size();
    if ((at == 0 || list[at - 1] == ' ') && (end == list.size() || list[end] == ' ')) {
      return true;
    }
    at = end;
  }
  return false;
}

std::string text(const char* value) {
  return value == nullptr ? std::string() : std::string(value);
}

// Opened once per process and kept, as OSMesa is: the driver cannot be unloaded safely.
const EglLibrary& egl() {
  static const EglLibrary library = [] {
    // The settings may name another file.
    markGlLibrariesOpened();
    EglLibrary lib = DynamicLibrary::load<EglLibrary>(
        libraryNames(glSettings().eglLibrary, {"libEGL.so.1", "libEGL.so"}), "EGL",
        "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri",
        [](DynamicLibrary& loaded, EglLibrary& table) {
          loaded.bind(table.getProcAddress, "eglGetProcAddress");
          loaded.bind(table.getError, "eglGetError");
          loaded.bind(table.queryString, "eglQueryString");
          loaded.bind(table.initialize, "eglInitialize");
          loaded.bind(table.bindApi, "eglBindAPI");
          loaded.bind(table.chooseConfig, "eglChooseConfig");
          loaded.bind(table.createContext, "eglCreateContext");
          loaded.bind(table.destroyContext, "eglDestroyContext");
          loaded.bind(table.createPbufferSurface, "eglCreatePbufferSurface");
          loaded.bind(table.destroySurface, "eglDestroySurface");
          loaded.bind(table.makeCurrent, "eglMakeCurrent");
        });
    if (!lib.loaded) {
      return lib;
    }
    // EGL_EXT_client_extensions: the library's own extensions, before any display.
    lib.clientExtensions = text(lib.queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS));
    const auto extension = [&](auto& pointer, const char* name) {
      pointer =
          reinterpret_cast<std::remove_reference_t<decltype(pointer)>>(lib.getProcAddress(name));
    };
    if (hasExtension(lib.clientExtensions, "EGL_EXT_platform_base")) {
      extension(lib.getPlatformDisplay, "eglGetPlatformDisplayEXT");
    }
    if (hasExtension(lib.clientExtensions, "EGL_EXT_device_enumeration") ||
        hasExtension(lib.clientExtensions, "EGL_EXT_device_base")) {
      extension(lib.queryDevices, "eglQueryDevicesEXT");
      extension(lib.queryDeviceString, "eglQueryDeviceStringEXT");
    }
    if (lib.getPlatformDisplay == nullptr) {
      lib.loaded = Error{
          "EGL: libEGL has no EGL_EXT_platform_base, so it cannot draw without a window system "
          "(is an EGL vendor library installed? apt-get install libegl-mesa0)"};
    }
    return lib;
  }();
  return library;
}

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      return "EGL error " + std::to_string(code);
  }
}

// One display to draw on: the platform's display and how to name it.
struct Candidate {
  EGLenum platform = 0;
  void* native = nullptr;
  std::string name;  // "surfaceless", "device 0 (/dev/dri/renderD128)", "device 1 (software)"
};

struct Device {
  EGLDeviceEXT handle = nullptr;
  bool software = false;
  std::string name;
};

std::vector<Device> devices(const EglLibrary& lib) {
  std::vector<Device> found;
  if (lib.queryDevices == nullptr || lib.queryDeviceString == nullptr ||
      !hasExtension(lib.clientExtensions, "EGL_EXT_platform_device")) {
    return found;
  }
  EGLint count = 0;
  if (lib.queryDevices(0, nullptr, &count) != EGL_TRUE || count <= 0) {
    return found;
  }
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  if (lib.queryDevices(count, handles.data(), &count) != EGL_TRUE) {
    return found;
  }
  handles.resize(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < handles.size(); ++i) {
    const std::string extensions = text(lib.queryDeviceString(handles[i], EGL_EXTENSIONS));
    Device device{handles[i], hasExtension(extensions, "EGL_MESA_device_software"), {}};
    std::string file;
    if (hasExtension(extensions, "EGL_EXT_device_drm_render_node")) {
      file = text(lib.queryDeviceString(handles[i], EGL_DRM_RENDER_NODE_FILE_EXT));
    }
    if (file.empty() && hasExtension(extensions, "EGL_EXT_device_drm")) {
      file = text(lib.queryDeviceString(handles[i], EGL_DRM_DEVICE_FILE_EXT));
    }
    device.name =
        "device " + std::to_string(i) + " (" +
        (device.software ? std::string("software") : (file.empty() ? std::string("GPU") : file)) +
        ")";
    found.push_back(device);
  }
  return found;
}

// The displays to try, in order: GlSettings::eglDevice's choice alone, or a GPU device, Mesa's
// surfaceless platform, then Mesa's software device.
Result<std::vector<Candidate>> candidates(const EglLibrary& lib) {
  const std::vector<Device> listed = devices(lib);
  const bool surfaceless = hasExtension(lib.clientExtensions, "EGL_MESA_platform_surfaceless");
  const auto ofDevice = [](const Device& device) {
    return Candidate{EGL_PLATFORM_DEVICE_EXT, device.handle, device.name};
  };
  const Candidate surfacelessDisplay{EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                     "surfaceless"};
  std::string names;
  for (const Device& device : listed) {
    names += (names.empty() ? "" : ", ") + device.name;
  }
  if (names.empty()) {
    names = "none";
  }
  if (const std::string& choice = glSettings().eglDevice; !choice.empty()) {
    if (choice == "surfaceless") {
      if (!surfaceless) {
        return Error{
            "ROTVIZ_EGL_DEVICE=surfaceless: this libEGL has no "
            "EGL_MESA_platform_surfaceless (Mesa's; apt-get install libegl-mesa0)"};
      }
      return std::vector<Candidate>{surfacelessDisplay};
    }
    char* end = nullptr;
    const long index = std::strtol(choice.c_str(), &end, 10);
    if (end == choice.c_str() || *end != '\0' || index < 0 ||
        index >= static_cast<long>(listed.size())) {
      return Error{"ROTVIZ_EGL_DEVICE=" + excerpt(choice) +
                   ": not \"surfaceless\" nor the number of an EGL device (devices: " + names +
                   ")"};
    }
    return std::vector<Candidate>{ofDevice(listed[static_cast<std::size_t>(index)])};
  }
  std::vector<Candidate> order;
  for (const Device& device : listed) {
    if (!device.software) {
      order.push_back(ofDevice(device));
    }
  }
  if (surfaceless) {
    order.push_back(surfacelessDisplay);
  }
  for (const Device& device : listed) {
    if (device.software) {
      order.push_back(ofDevice(device));
    }
  }
  if (order.empty()) {
    return Error{
        "EGL: no display without a window system: no EGL device and no "
        "EGL_MESA_platform_surfaceless (apt-get install libegl-mesa0 libgl1-mesa-dri)"};
  }
  return order;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context, EGLSurface surface, std::string device)
      : display_(display), context_(context), surface_(surface), device_(std::move(device)) {}
  ~EglContext() override {
    // The display stays initialised for the process, as the library stays loaded: EGL gives the
    // same display to every caller and does not count initialisations, and Mesa unloads its
    // driver on eglTerminate, after which what the driver keeps for the process can no longer
    // be told apart from a leak of rotviz's own (LeakSanitizer names it "<unknown module>").
    egl().makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) {
      egl().destroySurface(display_, surface_);
    }
    egl().destroyContext(display_, context_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  Result<void> makeCurrent() override {
    if (egl().makeCurrent(display_, surface_, surface_, context_) != EGL_TRUE) {
      return Error{"EGL " + device_ + ": cannot make the context current (" +
                   eglErrorName(egl().getError()) + ")"};
    }
    return {};
  }
  void release() override {
    egl().makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  void capabilities() { readCapabilities(); }
  [[nodiscard]] std::string backend() const override { return "EGL"; }
  [[nodiscard]] std::string device() const override { return device_; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  EGLSurface surface_;
  std::string device_;
};

void* eglProcAddress(const char* name) {
  return reinterpret_cast<void*>(egl().getProcAddress(name));
}

// A 3.3+ core-profile context on one display, current on this thread.
Result<std::unique_ptr<GlContext>> open(const EglLibrary& lib, const Candidate& candidate) {
  const std::string where = "EGL " + candidate.name;
  EGLDisplay display = lib.getPlatformDisplay(candidate.platform, candidate.native, nullptr);
  if (display == EGL_NO_DISPLAY) {
    return Error{where + ": no display (" + eglErrorName(lib.getError()) + ")"};
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (lib.initialize(display, &major, &minor) != EGL_TRUE) {
    std::string hint;
    if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver != nullptr && *driver != '\0') {
      hint = "; GALLIUM_DRIVER=" + excerpt(driver) +
             " is set: unset it, or set it to llvmpipe or softpipe";
    }
    return Error{where + ": cannot initialise (" + eglErrorName(lib.getError()) + ")" + hint};
  }
  if (lib.bindApi(EGL_OPENGL_API) != EGL_TRUE) {
    return Error{where + ": has no desktop OpenGL, only OpenGL ES"};
  }
  const std::string extensions = text(lib.queryString(display, EGL_EXTENSIONS));
  const bool surfaceless = hasExtension(extensions, "EGL_KHR_surfaceless_context");
  // Rendering goes to framebuffer objects; the config only has to allow a desktop-GL context
  // (and a 1×1 pbuffer where the display cannot make one current without a surface).
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (lib.chooseConfig(display, configAttributes, &config, 1, &configs) != EGL_TRUE ||
      configs < 1) {
    return Error{where + ": no config for desktop OpenGL with a pbuffer"};
  }
  const EGLContext context = newestCoreContext(
      [&](int wantMajor, int wantMinor) {
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     wantMajor,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     wantMinor,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
        return lib.createContext(display, config, EGL_NO_CONTEXT, attributes);
      },
      EGLContext{EGL_NO_CONTEXT});
  if (context == EGL_NO_CONTEXT) {
    return Error{where + ": cannot create an OpenGL 3.3+ core-profile context (" +
                 eglErrorName(lib.getError()) + ")"};
  }
  EGLSurface surface = EGL_NO_SURFACE;
  if (!surfaceless) {
    const EGLint pbuffer[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = lib.createPbufferSurface(display, config, pbuffer);
    if (surface == EGL_NO_SURFACE) {
      lib.destroyContext(display, context);
      return Error{where + ": cannot create a pbuffer (" + eglErrorName(lib.getError()) + ")"};
    }
  }
  auto owned = std::make_unique<EglContext>(display, context, surface, candidate.name);
  ROTVIZ_TRY(owned->makeCurrent());
  if (Result<void> functions = gl::load(&eglProcAddress); !functions) {
    return withContext(where, functions.error());
  }
  owned->capabilities();
  return std::unique_ptr<GlContext>(std::move(owned));
}

// What Mesa prints on stderr while EGL looks for a driver: warnings for each display it tries
// and gives up on (`MESA-EGL: warning: egl: failed to create dri2 screen`), a driver's own
// errors. Held back, so that a failure is one line (with Mesa's first line in it), and given
// back on stderr when a context was made.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    file_ = std::tmpfile();
    if (file_ != nullptr) {
      saved_ = ::dup(STDERR_FILENO);
      if (saved_ < 0 || ::dup2(::fileno(file_), STDERR_FILENO) < 0) {
        restore();
      }
    }
  }
  ~StderrCapture() { restore(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Stops capturing; returns what was written meanwhile.
  std::string finish() {
    std::string text;
    if (saved_ >= 0) {
      std::fflush(stderr);
      ::dup2(saved_, STDERR_FILENO);
      std::rewind(file_);
      char buffer[4096];
      for (std::size_t n = 0; (n = std::fread(buffer, 1, sizeof buffer, file_)) > 0;) {
        text.append(buffer, n);
      }
    }
    restore();
    return text;
  }

 private:
  void restore() {
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
      saved_ = -1;
    }
    if (file_ != nullptr) {
      std::fclose(file_);
      file_ = nullptr;
    }
  }

  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

// The first line Mesa printed that is not empty, shortened: for the one-line error.
std::string firstLine(const std::string& text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      end = text.size();
    }
    if (end > start) {
      std::string line = text.substr(start, end - start);
      return line.size() > 160 ? line.substr(0, 160) + "…" : line;
    }
    start = end + 1;
  }
  return {};
}

Result<std::unique_ptr<GlContext>> createOnSomeDisplay() {
  const EglLibrary& lib = egl();
  if (!lib.loaded) {
    return lib.loaded.error();
  }
  ROTVIZ_TRY_ASSIGN(std::vector<Candidate> order, candidates(lib));
  // The first display that gives a context; when none does, the first one's reason.
  std::optional<Error> first;
  for (const Candidate& candidate : order) {
    Result<std::unique_ptr<GlContext>> context = open(lib, candidate);
    if (context) {
      return context;
    }
    if (!first) {
      first = context.error();
    }
  }
  return *first;
}

// Whether a Vulkan driver is installed (a loader manifest in one of the standard folders).
bool anyVulkanDriver() {
  for (const char* folder :
       {"/usr/share/vulkan/icd.d", "/etc/vulkan/icd.d", "/usr/local/share/vulkan/icd.d"}) {
    std::error_code error;
    for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end;
         it.increment(error)) {
      if (it->path().extension() == ".json") {
        return true;
      }
    }
  }
  return std::getenv("VK_ICD_FILENAMES") != nullptr || std::getenv("VK_DRIVER_FILES") != nullptr;
}

}  // namespace

Result<void> eglLoaded() {
  return egl().loaded;
}

Result<std::unique_ptr<GlContext>> createEglContext() {
  ROTVIZ_TRY(checkMesaOverrides());
  // Mesa 25.0's eglInitialize hangs (rather than fail) with GALLIUM_DRIVER=zink when there is
  // no Vulkan driver for zink to run on (Debian 13 without mesa-vulkan-drivers): refused first.
  if (const char* driver = std::getenv("GALLIUM_DRIVER");
      driver != nullptr && std::string(driver) == "zink" && !anyVulkanDriver()) {
    return Error{
        "GALLIUM_DRIVER=zink: zink draws through a Vulkan driver and none is installed (no "
        "/usr/share/vulkan/icd.d/*.json; apt-get install mesa-vulkan-drivers), and Mesa hangs "
        "rather than fail without one; unset GALLIUM_DRIVER or set it to llvmpipe"};
  }
  StderrCapture capture;
  Result<std::unique_ptr<GlContext>> context = createOnSomeDisplay();
  const std::string printed = capture.finish();
  if (context) {
    if (!printed.empty()) {
      std::fwrite(printed.data(), 1, printed.size(), stderr);
    }
    return context;
  }
  const std::string mesa = firstLine(printed);
  if (mesa.empty()) {
    return context;
  }
  return Error{context.error().message() + " (the driver printed: " + mesa + ")"};
}

}  // namespace rotviz::render
