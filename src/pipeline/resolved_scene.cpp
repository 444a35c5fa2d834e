#include "rotviz/pipeline/resolved_scene.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "rotviz/pipeline/json_writer.hpp"
#include "rotviz/scene/animation.hpp"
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

Result<Color> parseBackground(const std::string& text) {
  if (text == "transparent") {
    return Color{1.0f, 1.0f, 1.0f, 0.0f};
  }
  Result<Color> color = parseColor(text);
  if (!color) {
    return Error{color.error().message + " (or transparent)"};
  }
  return color;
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

Result<Eigen::Vector2d> parseView(const std::string& text) {
  Result<std::vector<double>> view = parseNumberList(text, 2);
  if (!view) {
    return Error{view.error().message + " (azimuth,elevation in degrees)"};
  }
  if (std::abs((*view)[1]) > 90.0) {
    return Error{"elevation must be within -90..90 degrees, got " + text};
  }
  return Eigen::Vector2d((*view)[0], (*view)[1]);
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

// Panel `index` of in.scene resolved: panelScene's keys, the whole figure's samples and
// background, its theme and font scale unless the panel gives its own.
Result<ResolvedScene> resolvePanel(const ResolvedScene& in, std::size_t index, MeshStore& meshes) {
  const SceneFile& scene = *in.scene;
  const SceneFile& own = scene.panels[index];
  const SceneFile panel = panelScene(scene, index);
  Overrides none;
  none.defaultSize = {64, 64};  // each panel is sized to its cell when it is drawn
  Result<ResolvedScene> resolved = resolveScene(&panel, none, meshes);
  if (!resolved) {
    // Named once: the file, then the panel (unless the message's key already is the panel's).
    const std::string file = scene.name + ": ";
    const std::string at = "panels[" + std::to_string(index) + "]";
    Error error = resolved.error();
    if (error.message.starts_with(file + "panels[")) {
      return error;
    }
    if (error.message.starts_with(file)) {
      error.message.erase(0, file.size());
    }
    error.message = file + at + ": " + error.message;
    error.file = scene.name;
    error.key = error.key.empty() ? at : at + "." + error.key;
    return error;
  }
  ResolvedScene p = std::move(resolved).value();
  p.render.samples = in.render.samples;
  p.render.background = in.render.background;
  p.render.dpi = in.render.dpi;
  if (!own.style.fontSizePt) {
    p.render.fontSizePt = in.render.fontSizePt;
  }
  // The whole figure's theme and font size (an override's, else the top level's) unless the
  // panel gives its own.
  if (!own.style.theme) {
    p.figure.theme = in.figure.theme;
  }
  if (!own.style.fontScale) {
    p.render.fontScale = in.render.fontScale;
  }
  if (!own.steps) {
    p.figure.steps = in.figure.steps;
  }
  return p;
}

}  // namespace

Result<ResolvedScene> resolveScene(const SceneFile* given, const Overrides& overrides,
                                   MeshStore& meshes) {
  ResolvedScene out;
  if (given != nullptr) {
    out.scene = *given;
  }
  const SceneFile empty;
  const SceneFile& file = out.scene ? *out.scene : empty;

  render::RenderOptions& options = out.render;
  // A physical width (a flag's, else the file's unless a pixel size is given) sets the pixels
  // at the dpi; the labels are then 9 pt unless a font size is given.
  const std::optional<double> widthInches =
      overrides.widthInches ? overrides.widthInches
                            : (overrides.size ? std::nullopt : file.image.widthInches);
  const std::optional<double> heightInches =
      overrides.widthInches ? overrides.heightInches
                            : (overrides.size ? std::nullopt : file.image.heightInches);
  const std::optional<double> fontSizePt =
      overrides.fontSizePt ? overrides.fontSizePt : file.style.fontSizePt;
  const bool physical = widthInches || fontSizePt || overrides.dpi || file.image.dpi;
  options.dpi =
      physical ? overrides.dpi.value_or(file.image.dpi.value_or(option::kDpi.fallback)) : 0.0;
  options.fontSizePt = fontSizePt.value_or(widthInches ? option::kDocumentFontSizePt : 0.0);
  if (widthInches) {
    const std::string where = overrides.widthInches ? "--width" : file.name + ": image.width";
    const double w = std::round(*widthInches * options.dpi);
    const double h =
        heightInches ? std::round(*heightInches * options.dpi)
                     : std::round(w * overrides.defaultSize.second / overrides.defaultSize.first);
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
      return Error{where + ": " + std::to_string(static_cast<long long>(w)) + "x" +
                   std::to_string(static_cast<long long>(h)) + " pixels at " +
                   std::to_string(static_cast<int>(options.dpi)) + " dpi, outside 1.." +
                   std::to_string(kMaxImageSide) + " a side (a smaller --dpi gives fewer)"};
    }
    options.width = static_cast<int>(w);
    options.height = static_cast<int>(h);
    out.physicalWidth = true;
    out.heightFollows = !heightInches;
  } else if (overrides.size || !file.image.width) {
    std::tie(options.width, options.height) = overrides.size.value_or(overrides.defaultSize);
  } else {
    options.width = *file.image.width;
    options.height = *file.image.height;
  }
  if (static_cast<long long>(options.width) * options.height > render::kMaxImagePixels) {
    return Error{(widthInches ? (overrides.widthInches ? "--width" : file.name + ": image.width")
                              : file.name + ": image.size") +
                 ": " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                 " is more than the limit of " + std::to_string(render::kMaxImagePixels) +
                 " pixels (64 Mpixel)"};
  }
  options.samples = overrides.samples.value_or(
      file.image.samples.value_or(static_cast<int>(option::kSamples.fallback)));
  out.figure.theme = overrides.theme.value_or(file.style.theme.value_or(Theme::Document));
  options.background = paletteFor(out.figure.theme).background;
  if (overrides.background) {
    options.background = *overrides.background;
  } else if (file.image.background) {
    options.background = *file.image.background;
  }
  if (overrides.view) {
    options.camera.azimuthDeg = overrides.view->x();
    options.camera.elevationDeg = overrides.view->y();
  } else if (file.camera.azimuthDeg) {
    options.camera.azimuthDeg = *file.camera.azimuthDeg;
    options.camera.elevationDeg = *file.camera.elevationDeg;
  }
  options.camera.orthographic =
      overrides.orthographic.value_or(file.camera.orthographic.value_or(false));
  options.margin = file.camera.margin.value_or(option::kMargin.fallback);
  if (file.camera.eye && !overrides.view) {
    options.camera.eye = file.camera.eye;
    options.camera.target = file.camera.target.value_or(Eigen::Vector3d::Zero());
    options.camera.up = file.camera.up.value_or(Eigen::Vector3d::UnitZ());
  }
  out.lineWidth = file.style.lineWidth.value_or(option::kLineWidth.fallback);
  options.outlinePx *= out.lineWidth;
  options.camera.fovYDeg = file.camera.fovDeg.value_or(option::kFov.fallback);
  options.fontScale =
      overrides.fontScale.value_or(file.style.fontScale.value_or(option::kFontScale.fallback));
  if (overrides.compression) {
    out.compression = *overrides.compression;
  } else if (file.image.compression) {
    Result<image::PngCompression> compression = parseCompression(*file.image.compression);
    if (!compression) {
      return errorAt(file.name, "image.compression", compression.error().message);
    }
    out.compression = *compression;
  }
  out.compressionGiven = overrides.compression.has_value() || file.image.compression.has_value();
  out.crop = overrides.crop ? overrides.crop : file.image.crop;
  out.cropMarginGiven = overrides.cropMarginPt || file.image.cropMarginPt;
  out.cropMarginPt =
      overrides.cropMarginPt.value_or(file.image.cropMarginPt.value_or(option::kCropMarginBp));
  out.figure.showMesh = overrides.showMesh.value_or(file.showMesh.value_or(true));
  out.figure.showLabels = overrides.showLabels.value_or(file.showLabels.value_or(true));
  out.figure.labels = file.labels.value_or(BuiltInLabels{});
  out.figure.steps = overrides.steps.value_or(file.steps.value_or(StepsMode::Auto));
  out.figure.body = file.bodyFit.value_or(BodyFit{});
  if (overrides.meshFit) {
    out.figure.body.fit = *overrides.meshFit;
  }
  if (overrides.meshUp) {
    out.figure.body.up = *overrides.meshUp;
  }
  if (overrides.meshScale) {
    out.figure.body.scale = *overrides.meshScale;
  }
  if (overrides.vector) {
    out.figure.vector = overrides.vector;
  } else if (file.vector) {
    out.figure.vector = file.vector;
  }
  if (overrides.mesh && overrides.showMesh == false) {
    return Error{"--mesh: conflicts with --no-mesh"};
  }
  if (out.figure.showMesh && (overrides.mesh || file.meshFile)) {
    const std::string path = overrides.mesh ? *overrides.mesh : *file.meshFile;
    Result<std::shared_ptr<const MeshData>> mesh = meshes.load(path);
    if (!mesh) {
      return Error{(overrides.mesh ? "--mesh: " : file.name + ": mesh: ") + mesh.error().message};
    }
    out.figure.mesh = *mesh;
  }
  if (out.scene) {
    ROTVIZ_TRY(loadSceneMeshes(*out.scene, meshes));
  }
  Result<RotationChoice> rotation = resolveRotation(overrides.rotation, file.rotations);
  if (!rotation) {
    return rotation.error();
  }
  out.rotation = std::move(rotation).value();
  if (out.scene) {
    ROTVIZ_TRY(checkObjectFactors(*out.scene, out.rotation.composition));
  }
  // A view nobody gave keeps what the figure is about off the line of sight.
  if (!overrides.view && !file.camera.azimuthDeg && !file.camera.eye &&
      (!out.scene || out.scene->rotationFigure)) {
    const Eigen::Vector2d view =
        figureView(out.rotation.composition, out.figure,
                   Eigen::Vector2d(options.camera.azimuthDeg, options.camera.elevationDeg));
    options.camera.azimuthDeg = view.x();
    options.camera.elevationDeg = view.y();
  }
  out.manifest = overrides.manifest;
  if (out.scene) {
    for (std::size_t i = 0; i < out.scene->panels.size(); ++i) {
      Result<ResolvedScene> panel = resolvePanel(out, i, meshes);
      if (!panel) {
        return panel.error();
      }
      out.panels.push_back(std::move(panel).value());
    }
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
    const SceneObject& o = in.scene->objects[i];
    if (o.kind == SceneObject::Kind::Mesh && o.mesh) {
      tooSmall("objects[" + std::to_string(i) + "]: the mesh",
               o.fit == MeshFit::None ? static_cast<double>(o.mesh->bounds().sizes().norm()) : 1.0,
               o.scale);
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
