#include "figure_flags.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/values.hpp"
#include "terminal.hpp"

namespace rotviz::cli {

static_assert(option::kSamples.high == render::kMaxSamples);
namespace {

// The largest side any backend draws (OSMesa's and llvmpipe's limit); a context may report
// less, which the renderer checks.
constexpr int kMaxSide = 16384;

Result<std::pair<int, int>> parseSize(const std::string& text) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos) {
    return Error{"expected WxH such as 1600x1200, got " + rotviz::quoted(text)};
  }
  Result<double> w = parseNumber(text.substr(0, x));
  Result<double> h = parseNumber(text.substr(x + 1));
  if (!w || !h || *w != std::floor(*w) || *h != std::floor(*h)) {
    return Error{"expected WxH with whole numbers such as 1600x1200, got " + rotviz::quoted(text)};
  }
  if (*w < 1 || *h < 1) {
    return Error{"width and height must be at least 1, got " + rotviz::quoted(text)};
  }
  if (*w > kMaxSide || *h > kMaxSide) {
    return Error{rotviz::quoted(text) + ": each side may be at most " + std::to_string(kMaxSide) +
                 " pixels"};
  }
  if (*w * *h > static_cast<double>(render::kMaxImagePixels)) {
    return Error{rotviz::quoted(text) + " is " + std::to_string(static_cast<long long>(*w * *h)) +
                 " pixels, more than the limit of " + std::to_string(render::kMaxImagePixels) +
                 " (64 Mpixel, such as 8192x8192)"};
  }
  return std::make_pair(static_cast<int>(*w), static_cast<int>(*h));
}

Result<Color> parseBackground(const std::string& text) {
  if (text == "transparent") {
    return Color{1.0f, 1.0f, 1.0f, 0.0f};
  }
  return parseColor(text);
}

// FNV-1a, 64 bits: a stable hash of the inputs for the PNG's fingerprint (not for security).
std::uint64_t fnv1a(const void* data, std::size_t size,
                    std::uint64_t hash = 14695981039346656037ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    hash = (hash ^ bytes[k]) * 1099511628211ull;
  }
  return hash;
}

std::string hex(std::uint64_t hash) {
  char buffer[20];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

// A mesh as the fingerprint names it: by what is drawn, not by where the file lies.
std::string meshContent(const MeshData& mesh) {
  std::uint64_t hash = fnv1a(mesh.positions.data(), mesh.positions.size() * sizeof(float) * 3);
  hash = fnv1a(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t), hash);
  return "mesh " + hex(hash) + ", " + std::to_string(mesh.triangleCount()) + " triangles";
}

}  // namespace

void FigureFlags::addTo(CLI::App& app, const std::string& defaultSize) {
  size_ = defaultSize;
  rotation_.addTo(app);
  sceneOption_ = app.add_option("--scene", scene_,
                                "a scene file (JSON, docs/scene-format.md); flags given beside it "
                                "override its values")
                     ->type_name("FILE.json");
  app.add_option("--confine", confine_,
                 "the scene file and every file it names must lie inside DIR (symbolic links "
                 "followed): for scenes from elsewhere")
      ->type_name("DIR")
      ->needs(sceneOption_);
  app.add_flag("--print-scene", printScene,
               "print the scene as resolved (defaults filled, rotations decomposed) as JSON, "
               "and render nothing");
  sizeOption_ = app.add_option("--size", size_,
                               "image size (default " + defaultSize + "; each side at most " +
                                   std::to_string(kMaxSide) + ", at most " +
                                   std::to_string(render::kMaxImagePixels) + " pixels = 64 Mpixel)")
                    ->type_name("WxH");
  samplesOption_ =
      app.add_option("--samples", samples_,
                     "anti-aliasing samples per pixel (default 4: 4x MSAA; more supersamples)")
          ->type_name("N");
  backgroundOption_ =
      app.add_option("--background", background_,
                     "the theme's (white by default), transparent, a colour name or #RRGGBB")
          ->type_name("COLOUR");
  themeOption_ =
      app.add_option("--theme", theme_,
                     "colours: document (default, on white), dark, print (greyscale-safe)")
          ->type_name("THEME");
  viewOption_ =
      app.add_option("--view", view_, "camera azimuth,elevation in degrees (default -120,25)")
          ->type_name("AZ,EL");
  orthoOption_ = app.add_flag("--ortho", ortho_, "orthographic projection (default perspective)");
  meshOption_ = app.add_option("--mesh", mesh_,
                               "the body to draw before and after (any format assimp reads; "
                               "default the wedge)")
                    ->type_name("FILE");
  noMeshOption_ = app.add_flag("--no-mesh", noMesh_, "draw no body");
  noLabelsOption_ = app.add_flag("--no-labels", noLabels_, "draw no labels");
  vectorOption_ =
      app.add_option(
             "--vector", vector_,
             "the vector drawn as v_i when the rotation is not given by --from/--to (default "
             "(1,-1,1)/sqrt(3), or one perpendicular to the axis when that lies near it)")
          ->type_name("X,Y,Z");
  manifestOption_ = app.add_option("--manifest", manifest_,
                                   "also write a JSON manifest: view and projection matrices and "
                                   "the world and pixel positions of the anchors")
                        ->type_name("FILE.json");
  fontScaleOption_ =
      app.add_option("--font-scale", fontScale_, "label size factor (default 1)")->type_name("F");
  compressionOption_ =
      app.add_option("--compression", compression_,
                     "PNG deflate effort: fast, default or small (same pixels, other sizes)")
          ->type_name("MODE");
  app.add_flag("--verbose", verbose, "print the GL backend, renderer and version, and timings");
}

Result<FigureFlags::Resolved> FigureFlags::resolve(const SceneFile* preloaded) const {
  Resolved out;
  if (preloaded != nullptr) {
    out.scene = *preloaded;
  } else if (sceneOption_->count() > 0) {
    if (!confine_.empty() && !std::filesystem::is_directory(confine_)) {
      return Error{"--confine: " + confine_ + ": not a folder"};
    }
    Result<SceneFile> scene = loadSceneFile(scene_, confine_);
    if (!scene) {
      return Error{"--scene: " + scene.error().message};
    }
    out.scene = std::move(scene).value();
  }
  const SceneFile empty;
  const SceneFile& file = out.scene ? *out.scene : empty;
  const auto given = [](const CLI::Option* option) { return option->count() > 0; };

  render::RenderOptions& options = out.render;
  if (given(sizeOption_) || !file.image.width) {
    Result<std::pair<int, int>> size = parseSize(size_);
    if (!size) {
      return Error{"--size: " + size.error().message};
    }
    options.width = size->first;
    options.height = size->second;
  } else {
    options.width = *file.image.width;
    options.height = *file.image.height;
    if (static_cast<long long>(options.width) * options.height > render::kMaxImagePixels) {
      return Error{"--scene: " + file.name + ": image.size: " + std::to_string(options.width) +
                   "x" + std::to_string(options.height) + " is more than the limit of " +
                   std::to_string(render::kMaxImagePixels) + " pixels (64 Mpixel)"};
    }
  }
  const int samples = given(samplesOption_) ? samples_ : file.image.samples.value_or(samples_);
  if (Result<double> ok = checkRange(option::kSamples, samples); !ok) {
    return Error{"--samples: " + ok.error().message};
  }
  options.samples = samples;
  out.figure.theme = file.style.theme.value_or(Theme::Document);
  if (given(themeOption_)) {
    Result<Theme> theme = parseTheme(theme_);
    if (!theme) {
      return Error{"--theme: " + theme.error().message};
    }
    out.figure.theme = *theme;
  }
  options.background = paletteFor(out.figure.theme).background;
  if (given(backgroundOption_)) {
    Result<Color> background = parseBackground(background_);
    if (!background) {
      return Error{"--background: " + background.error().message + " (or transparent)"};
    }
    options.background = *background;
    out.backgroundText = background_;
  } else if (file.image.background) {
    options.background = *file.image.background;
  }
  if (viewOption_->count() > 0) {
    Result<std::vector<double>> view = parseNumberList(view_, 2);
    if (!view) {
      return Error{"--view: " + view.error().message + " (azimuth,elevation in degrees)"};
    }
    if (std::abs((*view)[1]) > 90.0) {
      return Error{"--view: elevation must be within -90..90 degrees, got " + view_};
    }
    options.camera.azimuthDeg = (*view)[0];
    options.camera.elevationDeg = (*view)[1];
  } else if (file.camera.azimuthDeg) {
    options.camera.azimuthDeg = *file.camera.azimuthDeg;
    options.camera.elevationDeg = *file.camera.elevationDeg;
  }
  options.camera.orthographic =
      given(orthoOption_) ? ortho_ : file.camera.orthographic.value_or(false);
  options.margin = file.camera.margin.value_or(options.margin);
  if (file.camera.eye && viewOption_->count() == 0) {
    options.camera.eye = file.camera.eye;
    options.camera.target = file.camera.target.value_or(Eigen::Vector3d::Zero());
    options.camera.up = file.camera.up.value_or(Eigen::Vector3d::UnitZ());
  }
  out.lineWidth = file.style.lineWidth.value_or(1.0);
  options.outlinePx *= out.lineWidth;
  options.camera.fovYDeg = file.camera.fovDeg.value_or(options.camera.fovYDeg);
  const double fontScale =
      given(fontScaleOption_) ? fontScale_ : file.style.fontScale.value_or(fontScale_);
  if (Result<double> ok = checkRange(option::kFontScale, fontScale); !ok) {
    return Error{"--font-scale: " + ok.error().message};
  }
  options.fontScale = fontScale;
  const std::string compression =
      given(compressionOption_) ? compression_ : file.image.compression.value_or(compression_);
  out.compressionGiven = given(compressionOption_) || file.image.compression.has_value();
  if (compression == "fast") {
    out.compression = image::PngCompression::Fast;
  } else if (compression == "small") {
    out.compression = image::PngCompression::Small;
  } else if (compression != "default") {
    return Error{"--compression: expected fast, default or small, got " +
                 rotviz::quoted(compression)};
  }
  out.figure.showMesh = given(noMeshOption_) ? !noMesh_ : file.showMesh.value_or(true);
  out.figure.showLabels = given(noLabelsOption_) ? !noLabels_ : file.showLabels.value_or(true);
  if (vectorOption_->count() > 0) {
    Result<Eigen::Vector3d> v = parseVector3(vector_);
    if (!v) {
      return Error{"--vector: " + v.error().message};
    }
    if (v->cwiseAbs().maxCoeff() == 0.0) {
      return Error{"--vector: the zero vector cannot be drawn as v_i"};
    }
    out.figure.vector = *v;
  } else if (file.vector) {
    out.figure.vector = file.vector;
  }
  const bool meshFlag = meshOption_->count() > 0;
  if (meshFlag && given(noMeshOption_) && noMesh_) {
    return Error{"--mesh: conflicts with --no-mesh"};
  }
  if (out.figure.showMesh && (meshFlag || file.meshFile)) {
    const std::string path = meshFlag ? mesh_ : *file.meshFile;
    Result<std::shared_ptr<const MeshData>> mesh = loadMesh(path);
    if (!mesh) {
      return Error{(meshFlag ? "--mesh: " : "--scene: " + file.name + ": mesh: ") +
                   mesh.error().message};
    }
    out.figure.mesh = *mesh;
  }
  Result<RotationOptions::Resolved> rotation = rotation_.resolve(file.rotations);
  if (!rotation) {
    return rotation.error();
  }
  out.rotation = std::move(rotation).value();
  if (manifestOption_->count() > 0) {
    if (Result<bool> ok = checkOutputFolder("--manifest", manifest_); !ok) {
      return ok.error();
    }
    out.manifest = manifest_;
  }
  return out;
}

namespace {

double figureUnit(const FigureFlags::Resolved& in) {
  const bool rotationFigure = !in.scene || in.scene->rotationFigure;
  return rotationFigure ? figureVector(in.rotation.composition, in.figure.vector).norm() : 1.0;
}

}  // namespace

namespace {

// Every line's thickness times style.line_width.
void scaleLines(Figure& figure, double factor) {
  if (factor == 1.0) {
    return;
  }
  for (Arrow& a : figure.arrows) {
    a.shaftRadius *= factor;
  }
  for (Arc& a : figure.arcs) {
    a.tubeRadius *= factor;
  }
}

}  // namespace

Figure sceneFigure(const FigureFlags::Resolved& in) {
  const bool rotationFigure = !in.scene || in.scene->rotationFigure;
  Figure figure =
      rotationFigure ? buildRotationFigure(in.rotation.composition, in.figure) : Figure{};
  if (in.scene) {
    addSceneObjects(figure, in.scene->objects, in.rotation.composition.result.matrix(), in.figure,
                    figureUnit(in), false);
  }
  scaleLines(figure, in.lineWidth);
  return figure;
}

Figure sceneFrame(const FigureFlags::Resolved& in, double t) {
  const bool rotationFigure = !in.scene || in.scene->rotationFigure;
  Figure figure =
      rotationFigure ? buildAnimationFrame(in.rotation.composition, in.figure, t) : Figure{};
  if (in.scene) {
    addSceneObjects(figure, in.scene->objects, poseAt(in.rotation.composition, t).matrix, in.figure,
                    figureUnit(in), true);
  }
  scaleLines(figure, in.lineWidth);
  return figure;
}

namespace {

// What a figure or a panel is drawn from: the rotation, v_i, the body, labels, the figure and
// the objects.
void writeFigureKeys(JsonWriter& json, const FigureFlags::Resolved& in, MeshNames meshNames) {
  const auto meshName = [meshNames](const MeshData& mesh) {
    return meshNames == MeshNames::Content ? meshContent(mesh)
                                           : std::filesystem::absolute(mesh.source).string();
  };
  json.key("rotation").beginArray();
  for (const ResolvedRotation& step : in.rotation.composition.steps) {
    const Orthogonal& t = step.transform;
    json.beginObject();
    if (t.axis()) {
      json.key("axis").vector(*t.axis());
      char angle[64];
      std::snprintf(angle, sizeof angle, "%.17grad", t.angleRad());
      json.key("angle").string(angle);
      json.key("sigma").integer(t.sigma());
    } else {
      Eigen::VectorXd flat(9);
      for (int k = 0; k < 9; ++k) {
        flat[k] = t.matrix()(k / 3, k % 3);
      }
      json.key("matrix").vector(flat);
    }
    json.endObject();
  }
  json.endArray();
  json.key("vector").vector(figureVector(in.rotation.composition, in.figure.vector));
  if (in.figure.showMesh && in.figure.mesh) {
    json.key("mesh").string(meshName(*in.figure.mesh));
  } else if (!in.figure.showMesh) {
    json.key("mesh").boolean(false);
  }
  json.key("labels").boolean(in.figure.showLabels);
  json.key("figure").string(!in.scene || in.scene->rotationFigure ? "rotation" : "none");
  json.key("objects").beginArray();
  for (const SceneObject& o : in.scene ? in.scene->objects : std::vector<SceneObject>{}) {
    static const char* const kinds[] = {"vector", "point", "label", "disc", "arc", "triad", "mesh"};
    const auto kind = static_cast<int>(o.kind);
    json.beginObject();
    json.key("type").string(kinds[kind]);
    switch (o.kind) {
      case SceneObject::Kind::Vector:
        json.key("from").vector(o.from);
        json.key("to").vector(o.to);
        break;
      case SceneObject::Kind::Arc: {
        json.key("at").vector(o.at);
        json.key("normal").vector(o.normal);
        json.key("start").vector(o.start);
        char angle[64];
        std::snprintf(angle, sizeof angle, "%.17grad", o.angleRad);
        json.key("angle").string(angle);
        break;
      }
      case SceneObject::Kind::Disc:
        json.key("at").vector(o.at);
        json.key("normal").vector(o.normal);
        break;
      case SceneObject::Kind::Mesh:
        json.key("file").string(meshName(*o.mesh));
        json.key("opacity").number(o.opacity);
        json.key("scale").number(o.scale);
        break;
      default:
        json.key("at").vector(o.at);
        break;
    }
    if (o.size > 0.0) {
      json.key("size").number(o.size);
    }
    if (o.color) {
      json.key("color").vector(Eigen::Vector4d(double(o.color->r), double(o.color->g),
                                               double(o.color->b), double(o.color->a)));
    }
    if (!o.label.empty()) {
      json.key("label").string(o.label);
    }
    if (o.lineWidth != 1.0) {
      json.key("line_width").number(o.lineWidth);
    }
    json.key("transform").string(o.transformed ? "T" : "none");
    json.endObject();
  }
  json.endArray();
}

void writeImage(JsonWriter& json, const FigureFlags::Resolved& in) {
  json.key("image").beginObject();
  json.key("size").string(std::to_string(in.render.width) + "x" + std::to_string(in.render.height));
  json.key("samples").integer(in.render.samples);
  const Color& bg = in.render.background;
  json.key("background")
      .vector(Eigen::Vector4d(double(bg.r), double(bg.g), double(bg.b), double(bg.a)));
  json.key("compression")
      .string(in.compression == image::PngCompression::Fast    ? "fast"
              : in.compression == image::PngCompression::Small ? "small"
                                                               : "default");
  json.endObject();
}

void writeCamera(JsonWriter& json, const FigureFlags::Resolved& in) {
  json.key("camera").beginObject();
  if (in.render.camera.eye) {
    json.key("eye").vector(*in.render.camera.eye);
    json.key("target").vector(in.render.camera.target);
    json.key("up").vector(in.render.camera.up);
  } else {
    json.key("view").vector(
        Eigen::Vector2d(in.render.camera.azimuthDeg, in.render.camera.elevationDeg));
  }
  json.key("projection").string(in.render.camera.orthographic ? "orthographic" : "perspective");
  json.key("margin").number(in.render.margin);
  json.key("fov").number(in.render.camera.fovYDeg);
  json.endObject();
}

void writeStyle(JsonWriter& json, const FigureFlags::Resolved& in) {
  json.key("style").beginObject();
  json.key("theme").string(themeName(in.figure.theme));
  json.key("font_scale").number(in.render.fontScale);
  json.key("line_width").number(in.lineWidth);
  json.endObject();
}

void writeAnimation(JsonWriter& json, const SceneFile::Animation& animation) {
  json.key("animation").beginObject();
  json.key("frames").integer(animation.frames.value_or(60));
  json.key("fps").number(animation.fps.value_or(30.0));
  json.key("hold_start").integer(animation.holdStart.value_or(0));
  json.key("hold_end").integer(animation.holdEnd.value_or(0));
  json.key("easing").string(animation.easing.value_or(Easing::Linear) == Easing::Smooth ? "smooth"
                                                                                        : "linear");
  json.key("loop").boolean(animation.loop.value_or(false));
  json.key("orbit").number(animation.orbitDeg.value_or(0.0));
  json.endObject();
}

}  // namespace

Result<std::string> resolvedSceneJson(const FigureFlags::Resolved& in,
                                      const SceneFile::Animation& animation, MeshNames meshNames) {
  JsonWriter json;
  json.beginObject();
  if (in.scene && !in.scene->panels.empty()) {
    const SceneFile& scene = *in.scene;
    if (!scene.title.empty()) {
      json.key("title").string(scene.title);
    }
    writeImage(json, in);
    writeStyle(json, in);
    json.key("layout").beginObject();
    json.key("columns").integer(scene.columns > 0 ? scene.columns
                                                  : static_cast<int>(scene.panels.size()));
    json.key("spacing").number(scene.spacingPx);
    json.endObject();
    json.key("panels").beginArray();
    for (std::size_t i = 0; i < scene.panels.size(); ++i) {
      Result<FigureFlags::Resolved> panel = resolvePanel(in, i);
      if (!panel) {
        return panel.error();
      }
      json.beginObject();
      writeFigureKeys(json, *panel, meshNames);
      writeCamera(json, *panel);
      writeStyle(json, *panel);
      if (!scene.panels[i].title.empty()) {
        json.key("title").string(scene.panels[i].title);
      }
      json.endObject();
    }
    json.endArray();
    writeAnimation(json, animation);
    json.endObject();
    return json.str() + "\n";
  }
  writeFigureKeys(json, in, meshNames);
  if (in.scene && !in.scene->title.empty()) {
    json.key("title").string(in.scene->title);
  }
  writeImage(json, in);
  writeCamera(json, in);
  writeStyle(json, in);
  writeAnimation(json, animation);
  json.endObject();
  return json.str() + "\n";
}

Result<FigureFlags::Resolved> resolvePanel(const FigureFlags::Resolved& in, std::size_t index) {
  const SceneFile& scene = *in.scene;
  const SceneFile& own = scene.panels[index];
  const SceneFile panel = panelScene(scene, index);
  CLI::App app;
  FigureFlags flags;
  flags.addTo(app, "64x64");
  app.parse(std::vector<std::string>{});
  Result<FigureFlags::Resolved> resolved = flags.resolve(&panel);
  if (!resolved) {
    return Error{"--scene: " + scene.name + ": panels[" + std::to_string(index) +
                 "]: " + resolved.error().message};
  }
  FigureFlags::Resolved p = std::move(resolved).value();
  p.render.samples = in.render.samples;
  p.render.background = in.render.background;
  // The whole figure's theme and font size (a flag's, else the top level's) unless the panel
  // gives its own.
  if (!own.style.theme) {
    p.figure.theme = in.figure.theme;
  }
  if (!own.style.fontScale) {
    p.render.fontScale = in.render.fontScale;
  }
  return p;
}

Result<GlStack> createGlStack() {
  Result<std::unique_ptr<render::GlContext>> context = render::createContext();
  if (!context) {
    return context.error();
  }
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(**context);
  if (!renderer) {
    return renderer.error();
  }
  return GlStack{std::move(context).value(), std::move(renderer).value()};
}

Result<bool> checkOutputFolder(const std::string& flag, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::filesystem::path folder = parent.empty() ? std::filesystem::path(".") : parent;
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return Error{flag + ": " + path + ": the folder " + folder.string() + " does not exist"};
  }
  if (std::filesystem::is_directory(path, error)) {
    return Error{flag + ": " + path + " is a folder, not a file name"};
  }
  // Found before anything renders (a batch rendered every figure, then failed each).
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    return Error{flag + ": " + path + ": the folder " + folder.string() +
                 " is not writable: " + std::strerror(errno)};
  }
  return true;
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  std::error_code error;
  const std::filesystem::path pa = std::filesystem::weakly_canonical(a, error);
  const std::filesystem::path pb = std::filesystem::weakly_canonical(b, error);
  return !error && pa == pb;
}

Result<bool> checkNotSame(const std::string& outputFlag, const std::string& output,
                          const std::string& otherFlag, const std::string& other) {
  if (!output.empty() && !other.empty() && sameFile(output, other)) {
    return Error{outputFlag + ": " + output + " is the file of " + otherFlag + " (" + other +
                 "): it would be overwritten; give another name"};
  }
  return true;
}

Result<bool> checkImageOutput(const std::string& flag, const std::string& path) {
  if (const image::Status name = image::checkImageFileName(path); !name) {
    return Error{flag + ": " + name.error};
  }
  return checkOutputFolder(flag, path);
}

Result<std::string> inputsHash(const FigureFlags::Resolved& in) {
  Result<std::string> printed = resolvedSceneJson(in, SceneFile::Animation{}, MeshNames::Content);
  if (!printed) {
    return printed.error();
  }
  return hex(fnv1a(printed->data(), printed->size()));
}

std::vector<std::pair<std::string, std::string>> stackFingerprint(const render::GlContext& context,
                                                                  const std::string& inputs,
                                                                  const std::string& extra) {
  return {
      {"Software", "rotviz 0.1.0"},
      {"rotviz-stack", context.backend() + "; " + context.renderer() + "; " + context.version()},
      {"rotviz-inputs",
       extra.empty() ? inputs : hex(fnv1a((inputs + extra).data(), inputs.size() + extra.size()))}};
}

void writeAnchors(JsonWriter& json, const std::map<std::string, render::Anchor>& anchors) {
  json.beginObject();
  for (const auto& [name, anchor] : anchors) {
    json.key(name).beginObject();
    json.key("world").vector(anchor.world);
    json.key("pixel").vector(anchor.pixel);
    json.key("visible").boolean(anchor.visible);
    if (anchor.textBox) {
      json.key("text_box").vector(*anchor.textBox);
    }
    json.endObject();
  }
  json.endObject();
}

int fail(const std::string& message) {
  std::cerr << "rotviz: " << terminalSafe(message) << "\n";
  return 2;
}

}  // namespace rotviz::cli
