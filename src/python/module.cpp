// rotviz._rotviz: the C++ library as the Python package rotviz (src/python/rotviz) calls it. Its
// functions take what the package has already turned into the library's own text forms (flags
// and spec fields, as the CLI's are) and give back bytes, numpy arrays and the JSON the CLI
// prints, so that a number or a pixel from Python is the CLI's. Every error is a Python
// exception of the package's (SceneError, RenderError), never a crash; the GIL is released
// while a figure is drawn, and one GL stack serves the process.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/core/version.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/comparison.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/override_flags.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/pipeline/sequence.hpp"
#include "rotviz/pipeline/solve_report.hpp"
#include "rotviz/pipeline/still.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/values.hpp"

namespace py = pybind11;

namespace rotviz::python {
namespace {

// What went wrong, as the package raises it: a scene's or a rotation's values (SceneError, a
// ValueError), or drawing and writing (RenderError).
enum class Kind { Scene, Render };
struct Failure {
  Error error;
  Kind kind;
};

// The package's exception classes, given once at import (_set_errors); kept for the process's
// life (never released: the interpreter may be gone when statics are destroyed).
PyObject* sceneErrorClass = nullptr;
PyObject* renderErrorClass = nullptr;

// The value, else a Failure of `kind` (its message begun with `context` where one is given).
template <typename T>
T valueOr(Result<T> result, Kind kind, const std::string& context = "") {
  if (!result) {
    throw Failure{context.empty() ? result.error() : withContext(context, result.error()), kind};
  }
  return std::move(result).value();
}
void check(const Result<void>& result, Kind kind, const std::string& context = "") {
  if (!result) {
    throw Failure{context.empty() ? result.error() : withContext(context, result.error()), kind};
  }
}

void raise(const Failure& failure) {
  PyObject* cls = failure.kind == Kind::Scene ? sceneErrorClass : renderErrorClass;
  if (cls == nullptr) {
    PyErr_SetString(PyExc_RuntimeError, failure.error.message().c_str());
    return;
  }
  const Error& e = failure.error;
  py::object error = py::reinterpret_borrow<py::object>(cls)(
      e.message(), e.file.empty() ? py::object(py::none()) : py::str(e.file),
      e.key.empty() ? py::object(py::none()) : py::str(e.key),
      e.line > 0 ? py::object(py::int_(e.line)) : py::object(py::none()),
      e.column > 0 ? py::object(py::int_(e.column)) : py::object(py::none()));
  PyErr_SetObject(cls, error.ptr());
}

// The process's GL context and renderer, made at the first figure drawn and used by every one
// after it, one at a time (the context is made current on the thread that draws).
struct SharedGl {
  std::mutex mutex;
  std::optional<GlStack> stack;
};
SharedGl& sharedGl() {
  static auto* gl = new SharedGl();  // never destroyed: see sceneErrorClass
  return *gl;
}

// The shared stack held by one thread while it draws, the GIL released: the mutex taken, the
// stack made if `make` and not yet made, its context current on this thread and released
// again at the end (EGL lets a context be current on one thread only).
class GlTurn {
 public:
  explicit GlTurn(bool make = true) : lock_(sharedGl().mutex) {
    std::optional<GlStack>& stack = sharedGl().stack;
    if (!stack && make) {
      const render::Backend backend = valueOr(chooseBackend(""), Kind::Render);
      stack = valueOr(createGlStack(backend), Kind::Render);
    }
    if (stack) {
      check(stack->context->makeCurrent(), Kind::Render);
      stack_ = &*stack;
    }
  }
  GlTurn(const GlTurn&) = delete;
  GlTurn& operator=(const GlTurn&) = delete;
  GlTurn(GlTurn&&) = delete;
  GlTurn& operator=(GlTurn&&) = delete;
  ~GlTurn() {
    if (stack_ != nullptr) {
      stack_->context->release();
    }
  }

  // The stack; null when it was not made (GlTurn(false) before any figure was drawn).
  [[nodiscard]] GlStack* stack() const { return stack_; }
  [[nodiscard]] GlStack& operator*() const { return *stack_; }

 private:
  py::gil_scoped_release unlocked_;  // first: the GIL is let go before the mutex is waited for
  std::lock_guard<std::mutex> lock_;
  GlStack* stack_ = nullptr;
};

py::array_t<std::uint8_t> arrayOf(const image::Image& image) {
  py::array_t<std::uint8_t> out({image.height, image.width, 4});
  std::memcpy(out.mutable_data(), image.rgba.data(), image.rgba.size());
  return out;
}

// An RGBA array (H, W, 4) of uint8, C-contiguous, as the package passes it.
image::Image imageOf(const py::array_t<std::uint8_t, py::array::c_style>& array) {
  if (array.ndim() != 3 || array.shape(2) != 4) {
    throw py::value_error("an image must be an array of shape (H, W, 4)");
  }
  image::Image out(static_cast<int>(array.shape(1)), static_cast<int>(array.shape(0)));
  std::memcpy(out.rgba.data(), array.data(), out.rgba.size());
  return out;
}

using Fields = std::vector<std::tuple<std::string, std::string, std::string>>;

// The rotation as the package gives it: spec fields (key, text, the keyword that named it) or
// composition specs, named as keyword arguments ("rotations", "tol").
RotationOverrides rotationOf(const Fields& fields, const std::vector<std::string>& rotations,
                             const std::optional<std::string>& tol, bool orthonormalize) {
  RotationFlagValues given;
  for (const auto& [key, value, label] : fields) {
    given.fields.push_back({key, value, label});
  }
  given.rotations = rotations;
  given.tol = tol;
  given.orthonormalize = orthonormalize;
  given.rotationName = "rotations";
  given.tolName = "tol";
  return valueOr(rotationOverrides(given), Kind::Scene);
}

std::string solveReport(const Fields& fields, const std::vector<std::string>& rotations,
                        const std::optional<std::string>& tol, bool orthonormalize,
                        const std::optional<std::string>& eulerOut) {
  std::optional<EulerSequence> euler;
  if (eulerOut) {
    euler = valueOr(parseEulerSequence(*eulerOut), Kind::Scene, "euler_out");
  }
  const RotationChoice resolved =
      valueOr(resolveRotation(rotationOf(fields, rotations, tol, orthonormalize)), Kind::Scene);
  return solveJson(resolved, euler);
}

// Where a scene comes from: nothing (the default figure), a file, or JSON text (a dict), whose
// relative paths are read from `folder`.
struct Source {
  std::string kind;  // "none", "path", "text"
  std::string text;  // the path, or the JSON
  std::string folder;
};

// The rotation as the keywords give it (rotationOf's arguments).
struct RotationArgs {
  const Fields& fields;
  const std::vector<std::string>& rotations;
  const std::optional<std::string>& tol;
  bool orthonormalize;
};

// A scene resolved with its overrides, drawn on demand; the still is drawn once and kept.
class Scene {
 public:
  Scene(const Source& source, const std::vector<std::pair<std::string, std::string>>& flags,
        const RotationArgs& rotation, const SceneTrust& trust, const std::string& creationTime) {
    std::optional<SceneFile> scene;
    if (source.kind == "path") {
      scene = valueOr(loadSceneFile(source.text, trust), Kind::Scene);
    } else if (source.kind == "text") {
      scene = valueOr(parseScene(source.text, "<dict>", source.folder, trust), Kind::Scene);
    }
    Overrides overrides;
    for (const auto& [flag, text] : flags) {
      if (flag == "--size") {
        std::tie(overrides.image.width, overrides.image.height) =
            valueOr(parseImageSize(text), Kind::Scene, "size");
      } else if (flag == "--crop") {
        overrides.image.crop = text == "true";
      } else {
        Result<void> ok = applyOverrideFlag(overrides, flag, text);
        if (!ok) {
          // "--font-size: …" said as the keyword that gave it ("font_size: …"), which is the
          // error's key where no file holds the value.
          Error error = ok.error();
          if (!error.where.empty() && error.where.front() == flag) {
            std::string name = flag.substr(2);
            for (char& c : name) {
              c = c == '-' ? '_' : c;
            }
            error.where.erase(error.where.begin());
            if (error.where.empty() && error.file.empty() && error.key.empty()) {
              error.key = name;
            } else {
              error = withContext(name, error);
            }
          }
          throw Failure{error, Kind::Scene};
        }
      }
    }
    overrides.rotation =
        rotationOf(rotation.fields, rotation.rotations, rotation.tol, rotation.orthonormalize);
    in_ = valueOr(resolveScene(scene ? &*scene : nullptr, overrides, meshes_), Kind::Scene);
    in_.creationTime = valueOr(parseCreationTime(creationTime), Kind::Scene,
                               "SOURCE_DATE_EPOCH=" + excerpt(creationTime));
  }

  // The still as drawn on the shared GL stack (once; later calls give the same). Drawn and
  // kept under the stack's mutex, so that threads asking at once draw it once.
  const RenderedScene& still() {
    {
      const py::gil_scoped_release unlocked;
      const std::lock_guard<std::mutex> lock(sharedGl().mutex);
      if (still_) {
        return *still_;
      }
    }
    const GlTurn gl;
    if (!still_) {  // another thread may have drawn it while this one waited
      still_ = valueOr(renderScene(in_, *(*gl).renderer, *(*gl).context, ""), Kind::Render);
    }
    return *still_;
  }

  py::bytes png() {
    const RenderedScene& drawn = still();
    std::vector<std::uint8_t> bytes;
    {
      const py::gil_scoped_release unlocked;
      bytes = image::encodePng(drawn.image, in_.compression);
    }
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
  }

  py::array_t<std::uint8_t> image() { return arrayOf(still().image); }

  std::string manifest() { return still().manifest; }

  py::bytes vector(const std::string& format) {
    const render::VectorFormat vectorFormat =
        format == "svg" ? render::VectorFormat::Svg : render::VectorFormat::Pdf;
    std::string bytes;
    {
      // A detailed body's raster layer is drawn on the shared stack where there is one (else
      // on a context made for it).
      const GlTurn gl(false);
      render::Renderer* renderer = gl.stack() != nullptr ? gl.stack()->renderer.get() : nullptr;
      bytes =
          valueOr(renderSceneVector(in_, "", vectorFormat, false, renderer), Kind::Render).bytes;
    }
    return {bytes.data(), bytes.size()};
  }

  // The figure and what goes beside it, written as render writes them: all or none.
  void save(const std::string& path, const std::string& manifest, const std::string& overlay,
            bool latex) {
    ResolvedScene in = in_;
    in.manifest = manifest;
    const StillFiles files{path, overlay, latex};
    // The names checked are the files, not the program's flags: "-o: fig.jpg: …" is said as
    // "fig.jpg: …" (a wrong name is a wrong argument, a ValueError).
    if (Result<void> ok = checkStillFiles(in, files); !ok) {
      Error error = ok.error();
      if (!error.where.empty()) {
        const std::string& flag = error.where.front();
        if (flag == "-o" || flag == "--manifest" || flag == "--overlay") {
          error.where.erase(error.where.begin());
        } else if (flag == "--latex") {
          error.where.front() = "latex";
        }
      }
      throw Failure{error, Kind::Scene};
    }
    // A PNG is drawn on the shared stack; a PDF, SVG, HTML page or glTF on it where there is one.
    const GlTurn gl(drawsWithGl(path));
    (void)valueOr(writeStill(in, files, gl.stack(), false), Kind::Render);
  }

  [[nodiscard]] std::vector<std::string> warnings() const { return figureWarnings(in_); }

  [[nodiscard]] std::string printed() const {
    return valueOr(printScene(in_, in_.scene ? in_.scene->animation : SceneFile::Animation{}),
                   Kind::Scene);
  }

  [[nodiscard]] std::pair<int, int> size() const {
    return {in_.render.width, in_.heightFollows ? followedHeight(in_) : in_.render.height};
  }

  [[nodiscard]] const ResolvedScene& resolved() const { return in_; }

 private:
  MeshStore meshes_;
  ResolvedScene in_;
  std::optional<RenderedScene> still_;
};

// An animation of a scene, planned once over its whole sequence; frame k drawn on request
// exactly as `rotviz animate` draws it.
class Animation {
 public:
  Animation(const Scene& scene, const AnimationOverrides& overrides) : in_(scene.resolved()) {
    values_ = valueOr(
        resolveAnimation(in_.scene ? in_.scene->animation : SceneFile::Animation{}, overrides),
        Kind::Scene);
    const GlTurn gl;
    layout_ = valueOr(frameLayout(in_, *(*gl).renderer), Kind::Render);
    std::vector<int> frames(static_cast<std::size_t>(count()));
    for (int k = 0; k < count(); ++k) {
      frames[static_cast<std::size_t>(k)] = k;
    }
    check(planParts(layout_, in_, values_, *(*gl).renderer, frames), Kind::Render);
  }

  Animation(const Animation&) = delete;
  Animation& operator=(const Animation&) = delete;
  Animation(Animation&&) = delete;
  Animation& operator=(Animation&&) = delete;
  // Its static layers go with it (a still's go at once: Renderer::render); a destructor that
  // cannot let them go leaves them to the next trim.
  ~Animation() {
    try {
      const GlTurn gl(false);
      if (gl.stack() != nullptr) {
        gl.stack()->renderer->trim();
      }
    } catch (...) {  // NOLINT(bugprone-empty-catch): nothing to do
    }
  }

  [[nodiscard]] int count() const { return values_.timeline.totalFrames(); }
  [[nodiscard]] double parameter(int k) const { return values_.timeline.parameter(k); }
  [[nodiscard]] double fps() const { return values_.fps; }

  py::array_t<std::uint8_t> frame(int k) {
    if (k < 0 || k >= count()) {
      throw py::index_error("frame " + std::to_string(k) + " of an animation of " +
                            std::to_string(count()));
    }
    {
      const GlTurn gl;
      (void)valueOr(drawFrame(layout_, in_, values_, k, *(*gl).renderer, frame_, scratch_),
                    Kind::Render);
    }
    return arrayOf(frame_.image);
  }

 private:
  ResolvedScene in_;
  AnimationValues values_;
  FrameLayout layout_;
  render::RenderedImage frame_;
  render::RenderedImage scratch_;
};

// An image to compare: a PNG file's path, or an RGBA array.
using ImageInput = std::variant<std::string, py::array_t<std::uint8_t, py::array::c_style>>;

image::Image imageFrom(const ImageInput& input) {
  if (const auto* path = std::get_if<std::string>(&input)) {
    return valueOr(image::readPng(*path), Kind::Render);
  }
  return imageOf(std::get<1>(input));
}

std::string diffJson(const ImageInput& a, const ImageInput& b, const DiffSettings& settings,
                     const std::optional<ImageInput>& mask, const std::string& diffOut) {
  Result<CheckedDiffSettings> checked = checkDiffSettings(settings);
  if (!checked) {
    throw py::value_error(checked.error().message());  // "threshold: must be within 0..1, …"
  }
  auto [options, tolerance] = std::move(checked).value();
  const image::Image imageA = imageFrom(a);
  const image::Image imageB = imageFrom(b);
  image::Image maskImage;
  if (mask) {
    maskImage = imageFrom(*mask);
    options.mask = &maskImage;
  }
  options.makeDiffImage = !diffOut.empty();
  Comparison comparison;
  {
    const py::gil_scoped_release unlocked;
    comparison = valueOr(compareImagePair(imageA, imageB, options, tolerance,
                                          mask && std::holds_alternative<std::string>(*mask)
                                              ? std::get<std::string>(*mask)
                                              : "the mask"),
                         Kind::Scene);
    if (!diffOut.empty() && !comparison.report.sizeMismatch) {
      check(image::writePng(comparison.report.diffImage, diffOut), Kind::Render, "diff_out");
    }
  }
  return comparisonReport(comparison, settings.threshold, true);
}

}  // namespace
}  // namespace rotviz::python

PYBIND11_MODULE(_rotviz, m) {
  using namespace rotviz;
  using namespace rotviz::python;
  m.doc() = "rotviz's C++ library, as the rotviz package calls it (use the package: import rotviz)";
  m.attr("version") = kVersion;

  // pybind11 takes a translator of this very signature (a function pointer).
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) {
        std::rethrow_exception(thrown);
      }
    } catch (const Failure& failure) {
      raise(failure);
    }
  });

  m.def("_set_errors", [](const py::object& scene, const py::object& render) {
    sceneErrorClass = scene.inc_ref().ptr();
    renderErrorClass = render.inc_ref().ptr();
  });
  m.def("configure_gl", [](const std::string& osmesa, const std::string& egl,
                           const std::string& device, const std::string& backend) {
    render::GlSettings settings;
    settings.osmesaLibrary = osmesa;
    settings.eglLibrary = egl;
    settings.eglDevice = device;
    settings.backend = backend;
    check(render::configureGl(settings), Kind::Render);
  });
  m.def("release_gl", [] {
    const py::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> lock(sharedGl().mutex);
    if (std::optional<GlStack>& stack = sharedGl().stack; stack) {
      (void)stack->context->makeCurrent();  // its objects are deleted on it
      stack.reset();
    }
  });
  m.def("gl_info", [] {
    const GlTurn gl;
    return describeContext(*(*gl).context);
  });
  m.def("override_flags", [] {
    std::vector<std::tuple<std::string, std::optional<std::string>, std::string>> out;
    for (const OverrideFlag& flag : overrideFlags()) {
      out.emplace_back(
          flag.name, flag.value == nullptr ? std::nullopt : std::optional<std::string>(flag.value),
          flag.help);
    }
    return out;
  });
  m.def("solve", &solveReport, py::arg("fields"), py::arg("rotations"), py::arg("tol"),
        py::arg("orthonormalize"), py::arg("euler_out"));

  py::class_<Scene>(m, "Scene")
      .def(py::init([](const std::string& kind, const std::string& text, const std::string& folder,
                       const std::vector<std::pair<std::string, std::string>>& flags,
                       const Fields& fields, const std::vector<std::string>& rotations,
                       const std::optional<std::string>& tol, bool orthonormalize,
                       const std::string& confine, bool rawTex, const std::string& creationTime) {
             return std::make_unique<Scene>(Source{kind, text, folder}, flags,
                                            RotationArgs{fields, rotations, tol, orthonormalize},
                                            SceneTrust{confine, rawTex}, creationTime);
           }),
           py::arg("kind"), py::arg("text"), py::arg("folder"), py::arg("flags"), py::arg("fields"),
           py::arg("rotations"), py::arg("tol"), py::arg("orthonormalize"), py::arg("confine"),
           py::arg("raw_tex"), py::arg("creation_time"))
      .def("png", &Scene::png)
      .def("image", &Scene::image)
      .def("manifest", &Scene::manifest)
      .def("vector", &Scene::vector, py::arg("format"))
      .def("save", &Scene::save, py::arg("path"), py::arg("manifest"), py::arg("overlay"),
           py::arg("latex"))
      .def("warnings", &Scene::warnings)
      .def("print_scene", &Scene::printed)
      .def("size", &Scene::size);

  py::class_<Animation>(m, "Animation")
      .def(py::init([](const Scene& scene, std::optional<int> frames, std::optional<int> holdStart,
                       std::optional<int> holdEnd, const std::optional<std::string>& easing,
                       std::optional<bool> loop, std::optional<double> fps,
                       std::optional<double> orbit) {
             AnimationOverrides overrides;
             overrides.frames = frames;
             overrides.holdStart = holdStart;
             overrides.holdEnd = holdEnd;
             if (easing) {
               overrides.easing = valueOr(parseEasing(*easing), Kind::Scene, "easing");
             }
             overrides.loop = loop;
             overrides.fps = fps;
             overrides.orbitDeg = orbit;
             return std::make_unique<Animation>(scene, overrides);
           }),
           py::arg("scene"), py::arg("frames"), py::arg("hold_start"), py::arg("hold_end"),
           py::arg("easing"), py::arg("loop"), py::arg("fps"), py::arg("orbit"))
      .def("count", &Animation::count)
      .def("parameter", &Animation::parameter, py::arg("k"))
      .def("fps", &Animation::fps)
      .def("frame", &Animation::frame, py::arg("k"));

  m.def("encode_png", [](const py::array_t<std::uint8_t, py::array::c_style>& array) {
    const image::Image image = imageOf(array);
    std::vector<std::uint8_t> bytes;
    {
      const py::gil_scoped_release unlocked;
      bytes = image::encodePng(image, image::PngCompression::Default);
    }
    return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  });
  m.def("decode_png", [](const py::bytes& png) {
    const std::string_view view = png;
    const std::vector<std::uint8_t> bytes(view.begin(), view.end());
    return arrayOf(valueOr(image::decodePng(bytes, "the PNG"), Kind::Scene));
  });
  m.def(
      "diff",
      [](const ImageInput& a, const ImageInput& b, double threshold,
         std::optional<long long> maxDiffPixels, std::optional<double> maxDiffRatio, bool includeAa,
         bool ssim, bool diffMask, const std::string& blend, const std::vector<std::string>& ignore,
         const std::optional<ImageInput>& mask, const std::string& diffOut) {
        DiffSettings settings;
        settings.threshold = threshold;
        settings.maxDiffPixels = maxDiffPixels;
        settings.maxDiffRatio = maxDiffRatio;
        settings.includeAntialiased = includeAa;
        settings.ssim = ssim;
        settings.diffMask = diffMask;
        settings.blend = blend;
        settings.ignore = ignore;
        return diffJson(a, b, settings, mask, diffOut);
      },
      py::arg("a"), py::arg("b"), py::arg("threshold"), py::arg("max_diff_pixels"),
      py::arg("max_diff_ratio"), py::arg("include_aa"), py::arg("ssim"), py::arg("diff_mask"),
      py::arg("blend"), py::arg("ignore"), py::arg("mask"), py::arg("diff_out"));
}
