#include "rotviz/pipeline/resolved_scene.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {

static_assert(option::kSamples.high == render::kMaxSamples);

Result<std::pair<int, int>> parseImageSize(const std::string& text) {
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
  if (*w > kMaxImageSide || *h > kMaxImageSide) {
    return Error{rotviz::quoted(text) + ": each side may be at most " +
                 std::to_string(kMaxImageSide) + " pixels"};
  }
  if (*w * *h > static_cast<double>(render::kMaxImagePixels)) {
    return Error{rotviz::quoted(text) + " is " + std::to_string(static_cast<long long>(*w * *h)) +
                 " pixels, more than the limit of " + std::to_string(render::kMaxImagePixels) +
                 " (64 Mpixel, such as 8192x8192)"};
  }
  return std::make_pair(static_cast<int>(*w), static_cast<int>(*h));
}

Result<image::PngCompression> parseCompression(const std::string& text) {
  if (text == "fast") {
    return image::PngCompression::Fast;
  }
  if (text == "small") {
    return image::PngCompression::Small;
  }
  if (text != "default") {
    return Error{"expected fast, default or small, got " + rotviz::quoted(text)};
  }
  return image::PngCompression::Default;
}

Result<RotationChoice> resolveRotation(const RotationOverrides& given,
                                       const std::vector<RotationSpec>& fallback) {
  RotationChoice resolved;
  std::vector<RotationSpec> list = given.specs;
  resolved.isComposition = given.composition;
  if (list.empty() && !fallback.empty()) {
    list = fallback;
    resolved.isComposition = fallback.size() > 1;
  }
  if (list.empty()) {
    list.push_back(defaultExampleSpec());
    resolved.isDefaultExample = true;
  }
  Result<Composition> composition = resolveComposition(list, given.matrix);
  if (!composition) {
    return composition.error();
  }
  resolved.composition = std::move(composition).value();
  return resolved;
}

namespace {

// The scene's figure drawn with `settings` (the file's with the overrides over them, or a
// panel's): every default filled, the body and the objects' meshes read. Messages name a value's
// flag where `overrides` gives it, else the file and its key.
Result<ResolvedScene> resolveFigure(const SceneFile& file, const Settings& settings,
                                    const Overrides& overrides, MeshStore& meshes) {
  ResolvedScene out;
  out.scene = file;
  const Settings& s = settings;
  const std::string imageWidth =
      overrides.image.widthInches ? "--width" : file.name + ": image.width";

  render::RenderOptions& options = out.render;
  // A physical width sets the pixels at the dpi; the labels are then 9 pt unless a font size is
  // given.
  const std::optional<double>& widthInches = s.image.widthInches;
  const bool physical = widthInches || s.style.fontSizePt || s.image.dpi;
  options.dpi = physical ? s.image.dpi.value_or(option::kDpi.fallback) : 0.0;
  options.fontSizePt = s.style.fontSizePt.value_or(widthInches ? option::kDocumentFontSizePt : 0.0);
  if (widthInches) {
    const double w = std::round(*widthInches * options.dpi);
    const double h =
        s.image.heightInches
            ? std::round(*s.image.heightInches * options.dpi)
            : std::round(w * overrides.defaultSize.second / overrides.defaultSize.first);
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
      return Error{imageWidth + ": " + std::to_string(static_cast<long long>(w)) + "x" +
                   std::to_string(static_cast<long long>(h)) + " pixels at " +
                   std::to_string(static_cast<int>(options.dpi)) + " dpi, outside 1.." +
                   std::to_string(kMaxImageSide) + " a side (a smaller --dpi gives fewer)"};
    }
    options.width = static_cast<int>(w);
    options.height = static_cast<int>(h);
    out.physicalWidth = true;
    out.heightFollows = !s.image.heightInches;
  } else if (s.image.width) {
    options.width = *s.image.width;
    options.height = s.image.height.value_or(*s.image.width);
  } else {
    std::tie(options.width, options.height) = overrides.defaultSize;
  }
  if (static_cast<long long>(options.width) * options.height > render::kMaxImagePixels) {
    return Error{(widthInches ? imageWidth : file.name + ": image.size") + ": " +
                 std::to_string(options.width) + "x" + std::to_string(options.height) +
                 " is more than the limit of " + std::to_string(render::kMaxImagePixels) +
                 " pixels (64 Mpixel)"};
  }
  options.samples = s.image.samples.value_or(static_cast<int>(option::kSamples.fallback));
  out.figure.theme = s.style.theme.value_or(Theme::Document);
  options.background = s.image.background.value_or(paletteFor(out.figure.theme).background);
  const Settings::Camera& camera = s.camera;
  if (camera.azimuthDeg) {
    options.camera.azimuthDeg = *camera.azimuthDeg;
    options.camera.elevationDeg = camera.elevationDeg.value_or(options.camera.elevationDeg);
  }
  options.camera.orthographic = camera.orthographic.value_or(false);
  options.margin = camera.margin.value_or(option::kMargin.fallback);
  if (camera.eye) {
    options.camera.eye = camera.eye;
    options.camera.target = camera.target.value_or(Eigen::Vector3d::Zero());
    options.camera.up = camera.up.value_or(Eigen::Vector3d::UnitZ());
  }
  out.lineWidth = s.style.lineWidth.value_or(option::kLineWidth.fallback);
  out.casing = s.style.casing.value_or(true);
  options.outlinePx *= out.lineWidth;
  options.camera.fovYDeg = camera.fovDeg.value_or(option::kFov.fallback);
  options.fontScale = s.style.fontScale.value_or(option::kFontScale.fallback);
  if (s.image.compression) {
    Result<image::PngCompression> compression = parseCompression(*s.image.compression);
    if (!compression) {
      return overrides.image.compression
                 ? withContext("--compression", compression.error())
                 : errorAt(file.name, "image.compression", compression.error().message());
    }
    out.compression = *compression;
  }
  out.compressionGiven = s.image.compression.has_value();
  out.crop = s.image.crop;
  out.cropMarginGiven = s.image.cropMarginPt.has_value();
  out.cropMarginPt = s.image.cropMarginPt.value_or(option::kCropMarginBp);
  out.figure.showMesh = s.showMesh.value_or(true);
  out.figure.showLabels = s.showLabels.value_or(true);
  out.figure.labels = s.labels.value_or(BuiltInLabels{});
  out.figure.steps = s.steps.value_or(StepsMode::Auto);
  const BodyFit fit;
  out.figure.body = {s.meshFit.value_or(fit.fit), s.meshUp.value_or(fit.up),
                     s.meshScale.value_or(fit.scale)};
  out.figure.vector = s.vector;
  if (overrides.meshFile && overrides.showMesh == false) {
    return withContext("--mesh", Error{"conflicts with --no-mesh"});
  }
  if (out.figure.showMesh && s.meshFile && !s.meshFile->empty()) {
    Result<std::shared_ptr<const MeshData>> mesh = meshes.load(*s.meshFile);
    if (!mesh) {
      return overrides.meshFile ? withContext("--mesh", mesh.error())
                                : errorAt(file.name, "mesh", mesh.error().message());
    }
    out.figure.mesh = *mesh;
  }
  ROTVIZ_TRY(loadSceneMeshes(*out.scene, meshes));
  Result<RotationChoice> rotation = resolveRotation(overrides.rotation, file.rotations);
  if (!rotation) {
    return rotation.error();
  }
  out.rotation = std::move(rotation).value();
  ROTVIZ_TRY(checkObjectFactors(*out.scene, out.rotation.composition));
  // A view nobody gave keeps what the figure is about off the line of sight.
  if (!givesEye(camera) && file.rotationFigure) {
    const Eigen::Vector2d view =
        figureView(out.rotation.composition, out.figure,
                   Eigen::Vector2d(options.camera.azimuthDeg, options.camera.elevationDeg));
    options.camera.azimuthDeg = view.x();
    options.camera.elevationDeg = view.y();
  }
  out.manifest = overrides.manifest;
  return out;
}

// Panel `index` of in.scene resolved: panelScene's settings with the overrides over them, in
// a cell of the whole figure's image (its background, dpi and, unless given, font size).
Result<ResolvedScene> resolvePanel(const ResolvedScene& in, std::size_t index,
                                   const Overrides& overrides, MeshStore& meshes) {
  const SceneFile& scene = *in.scene;
  const SceneFile panel = panelScene(scene, index);
  Settings settings = overlay(panel, overrides);
  settings.image.width = settings.image.height = std::nullopt;  // sized to its cell when drawn
  settings.image.widthInches = settings.image.heightInches = std::nullopt;
  Overrides cell = overrides;
  cell.defaultSize = {64, 64};
  cell.manifest.clear();
  Result<ResolvedScene> resolved = resolveFigure(panel, settings, cell, meshes);
  if (!resolved) {
    // Named once: the file, then the panel, then the value in it (unless the error names the
    // panel already, as a panel's object does).
    const Error& error = resolved.error();
    const bool inFile = error.file == scene.name && error.where.empty();
    if (inFile && error.key.starts_with("panels[")) {
      return error;
    }
    const std::string at = "panels[" + std::to_string(index) + "]";
    if (!inFile) {
      return errorAt(scene.name, at, error.message());
    }
    Error named = error;
    named.key = error.key.empty() ? at : at + "." + error.key;
    return named;
  }
  // Its samples are the whole figure's already (a panel has no image keys); its background
  // and dpi would follow its own theme and font size, so they are taken from the whole figure.
  ResolvedScene p = std::move(resolved).value();
  p.render.background = in.render.background;
  p.render.dpi = in.render.dpi;
  if (!settings.style.fontSizePt) {
    p.render.fontSizePt = in.render.fontSizePt;
  }
  return p;
}

}  // namespace

Result<ResolvedScene> resolveScene(const SceneFile* given, const Overrides& overrides,
                                   MeshStore& meshes) {
  const SceneFile empty;
  const SceneFile& file = given != nullptr ? *given : empty;
  ROTVIZ_TRY_ASSIGN(ResolvedScene out,
                    resolveFigure(file, overlay(file, overrides), overrides, meshes));
  if (given == nullptr) {
    out.scene.reset();
  }
  for (std::size_t i = 0; i < file.panels.size(); ++i) {
    ROTVIZ_TRY_ASSIGN(ResolvedScene panel, resolvePanel(out, i, overrides, meshes));
    out.panels.push_back(std::move(panel));
  }
  return out;
}

namespace {

double figureUnit(const ResolvedScene& in) {
  const bool rotationFigure = !in.scene || in.scene->rotationFigure;
  return rotationFigure ? figureVector(in.rotation.composition, in.figure.vector).norm() : 1.0;
}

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

Figure sceneFigure(const ResolvedScene& in) {
  const bool rotationFigure = !in.scene || in.scene->rotationFigure;
  Figure figure =
      rotationFigure ? buildRotationFigure(in.rotation.composition, in.figure) : Figure{};
  if (in.scene) {
    addSceneObjects(figure, in.scene->objects, in.rotation.composition, in.figure, figureUnit(in),
                    1.0, FigureKind::Still);
  }
  scaleLines(figure, in.lineWidth);
  makeLegible(figure, in.figure.theme);
  if (!in.casing) {
    figure.casing = Color{0.0f, 0.0f, 0.0f, 0.0f};  // none
  }
  return figure;
}

std::vector<std::string> sceneWarnings(const ResolvedScene& in) {
  std::vector<std::string> warnings;
  if (!in.panels.empty()) {
    for (std::size_t i = 0; i < in.panels.size(); ++i) {
      for (const std::string& warning : sceneWarnings(in.panels[i])) {
        warnings.push_back("panels[" + std::to_string(i) + "]: " + warning);
      }
    }
    return warnings;
  }
  if (!in.scene || in.scene->rotationFigure) {
    if (std::string warning = figureWarning(in.rotation.composition, in.figure); !warning.empty()) {
      warnings.push_back(std::move(warning));
    }
  }
  // A mesh scaled so small that it cannot show: across less than about a pixel of the image
  // (the figure spans some 3 |v_i| of the image's height).
  const double pixel = 3.0 * figureUnit(in) / std::max(1, in.render.height);
  // `unscaled`: how far across the mesh is at scale 1 (its box's diagonal; fitted, 1).
  const auto tooSmall = [&](const std::string& what, double unscaled, double scale) {
    const double across = scale * unscaled;
    if (across < pixel) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "%s is %.3g across at scale %g, under a pixel of the %dx%d image: it will "
                    "not show",
                    what.c_str(), across, scale, in.render.width, in.render.height);
      warnings.emplace_back(text);
    }
  };
  if (in.figure.showMesh && in.figure.body.fit == MeshFit::None) {
    const MeshData& body = in.figure.mesh ? *in.figure.mesh : *wedgeMesh();
    tooSmall("mesh: the body", static_cast<double>(body.bounds().sizes().norm()),
             in.figure.body.scale);
  }
  for (std::size_t i = 0; in.scene && i < in.scene->objects.size(); ++i) {
    const auto* m = std::get_if<SceneObject::Mesh>(&in.scene->objects[i].shape);
    if (m != nullptr && m->data) {
      tooSmall(
          "objects[" + std::to_string(i) + "]: the mesh",
          m->fit == MeshFit::None ? static_cast<double>(m->data->bounds().sizes().norm()) : 1.0,
          m->scale);
    }
  }
  return warnings;
}

Figure sceneFrame(const ResolvedScene& in, double t) {
  const bool rotationFigure = !in.scene || in.scene->rotationFigure;
  Figure figure =
      rotationFigure ? buildAnimationFrame(in.rotation.composition, in.figure, t) : Figure{};
  if (in.scene) {
    addSceneObjects(figure, in.scene->objects, in.rotation.composition, in.figure, figureUnit(in),
                    t, FigureKind::Frame);
  }
  scaleLines(figure, in.lineWidth);
  makeLegible(figure, in.figure.theme);
  if (!in.casing) {
    figure.casing = Color{0.0f, 0.0f, 0.0f, 0.0f};  // none
  }
  return figure;
}

Result<std::optional<long long>> parseCreationTime(std::string_view text) {
  if (text.empty()) {
    return std::optional<long long>();
  }
  long long seconds = 0;
  const auto [end, failed] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  // 253402300799: 9999-12-31T23:59:59Z, the last date a PDF's date string can hold.
  constexpr long long kLastSecond = 253402300799LL;
  if (failed != std::errc() || end != text.data() + text.size() || seconds < 0 ||
      seconds > kLastSecond) {
    return Error{"not a whole number of seconds since 1970-01-01T00:00:00Z (at most " +
                 std::to_string(kLastSecond) + ")"};
  }
  return std::optional<long long>(seconds);
}

}  // namespace rotviz
