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
namespace {

// FNV-1a, 64 bits.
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

std::string fingerprintHash(const std::string& text) {
  return hex(fnv1a(text.data(), text.size()));
}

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
    std::string message = resolved.error().message;
    if (message.starts_with(file + "panels[")) {
      return Error{message};
    }
    if (message.starts_with(file)) {
      message.erase(0, file.size());
    }
    return Error{file + "panels[" + std::to_string(index) + "]: " + message};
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
    if (w < 1 || h < 1 || w > 16384 || h > 16384) {
      return Error{where + ": " + std::to_string(static_cast<long long>(w)) + "x" +
                   std::to_string(static_cast<long long>(h)) + " pixels at " +
                   std::to_string(static_cast<int>(options.dpi)) +
                   " dpi, outside 1..16384 a side (a smaller --dpi gives fewer)"};
    }
    options.width = static_cast<int>(w);
    options.height = static_cast<int>(h);
    out.physicalWidth = true;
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
      return Error{file.name + ": image.compression: " + compression.error().message};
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
    if (Result<bool> ok = loadSceneMeshes(*out.scene, meshes); !ok) {
      return ok.error();
    }
  }
  Result<RotationChoice> rotation = resolveRotation(overrides.rotation, file.rotations);
  if (!rotation) {
    return rotation.error();
  }
  out.rotation = std::move(rotation).value();
  if (out.scene) {
    if (Result<bool> ok = checkObjectFactors(*out.scene, out.rotation.composition); !ok) {
      return ok.error();
    }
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

// The shortest text that reads back as `value`.
std::string lengthText(double value) {
  char buffer[64];
  const std::to_chars_result written = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, written.ptr);
}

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
  const auto tooSmall = [&](const std::string& what, const MeshData& mesh, double scale) {
    const double across = scale * static_cast<double>(mesh.bounds().sizes().norm());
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
    tooSmall("mesh: the body", in.figure.mesh ? *in.figure.mesh : *wedgeMesh(),
             in.figure.body.scale);
  }
  for (std::size_t i = 0; in.scene && i < in.scene->objects.size(); ++i) {
    const SceneObject& o = in.scene->objects[i];
    if (o.kind == SceneObject::Kind::Mesh && o.mesh) {
      tooSmall("objects[" + std::to_string(i) + "]: the mesh", *o.mesh, o.scale);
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
  return figure;
}

namespace {

// What a figure or a panel is drawn from: the rotation, v_i, the body, labels, the figure and
// the objects.
void writeFigureKeys(JsonWriter& json, const ResolvedScene& in, MeshNames meshNames) {
  const auto meshName = [meshNames](const MeshData& mesh) {
    return meshNames == MeshNames::Content ? meshContent(mesh)
                                           : std::filesystem::absolute(mesh.source).string();
  };
  json.key("rotation").beginArray();
  for (const ResolvedRotation& step : in.rotation.composition.steps) {
    const Orthogonal& t = step.transform;
    json.beginObject();
    if (t.axis()) {
      // Normalised as a read axis is, so that the printed scene prints the same again.
      json.key("axis").vector(t.axis()->normalized());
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
  if (!in.figure.showMesh) {
    json.key("mesh").boolean(false);
  } else if (!(in.figure.body == BodyFit{})) {
    const BodyFit& body = in.figure.body;
    json.key("mesh").beginObject();
    if (in.figure.mesh) {
      json.key("file").string(meshName(*in.figure.mesh));
    }
    json.key("fit").string(meshFitName(body.fit));
    if (body.up != 0) {
      json.key("up").string(std::string(1, body.up));
    }
    if (body.scale != 1.0) {
      json.key("scale").number(body.scale);
    }
    json.endObject();
  } else if (in.figure.mesh) {
    json.key("mesh").string(meshName(*in.figure.mesh));
  }
  if (const BuiltInLabels& labels = in.figure.labels;
      in.figure.showLabels && !(labels == BuiltInLabels{})) {
    // The keys that differ from the defaults; false for a label switched off.
    json.key("labels").beginObject();
    for (const auto& [key, text] :
         {std::pair{"v_i", &labels.vi}, std::pair{"v_f", &labels.vf},
          std::pair{"axis", &labels.axis}, std::pair{"angle", &labels.angle}}) {
      if (*text) {
        json.key(key);
        (*text)->empty() ? json.boolean(false) : json.string(**text);
      }
    }
    static const char* const kFormats[] = {"degrees", "radians", "pi", "none"};
    if (labels.angleFormat != AngleFormat::Degrees) {
      json.key("angle_format").string(kFormats[static_cast<int>(labels.angleFormat)]);
    }
    if (labels.angleDecimals != BuiltInLabels{}.angleDecimals) {
      json.key("angle_decimals").integer(labels.angleDecimals);
    }
    if (!labels.axes) {
      json.key("axes").boolean(false);
    }
    json.endObject();
  } else {
    json.key("labels").boolean(in.figure.showLabels);
  }
  if (in.scene && !in.scene->rotationFigure) {
    json.key("figure").string("none");
  } else if (in.rotation.composition.steps.size() > 1) {
    json.key("figure").beginObject();
    json.key("steps").string(stepsName(effectiveSteps(in.rotation.composition, in.figure.steps)));
    json.endObject();
  } else {
    json.key("figure").string("rotation");
  }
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
      case SceneObject::Kind::Mesh: {
        json.key("file").string(meshName(*o.mesh));
        json.key("opacity").number(o.opacity);
        json.key("scale").number(o.scale);
        if (o.up != 0) {
          json.key("up").string(std::string(1, o.up));
        }
        if (!o.rotate.isIdentity(0.0)) {
          Eigen::VectorXd flat(9);
          for (int k = 0; k < 9; ++k) {
            flat[k] = o.rotate(k / 3, k % 3);
          }
          json.key("rotate").beginObject();
          json.key("matrix").vector(flat);
          json.endObject();
        }
        if (!o.translate.isZero(0.0)) {
          json.key("translate").vector(o.translate);
        }
        break;
      }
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
    if (!o.tex.empty()) {
      json.key("tex").string(o.tex);
    }
    if (o.lineWidth != 1.0) {
      json.key("line_width").number(o.lineWidth);
    }
    json.key("transform").string(o.transformed ? productName(o.factors) : "none");
    json.endObject();
  }
  json.endArray();
}

void writeImage(JsonWriter& json, const ResolvedScene& in) {
  json.key("image").beginObject();
  if (in.physicalWidth) {  // a length, so that a cropped page keeps it
    json.key("width").string(lengthText(in.render.width / in.render.dpi) + "in");
    json.key("height").string(lengthText(in.render.height / in.render.dpi) + "in");
  } else {
    json.key("size").string(std::to_string(in.render.width) + "x" +
                            std::to_string(in.render.height));
  }
  if (in.render.dpi > 0.0) {
    json.key("dpi").number(in.render.dpi);
  }
  json.key("samples").integer(in.render.samples);
  const Color& bg = in.render.background;
  json.key("background")
      .vector(Eigen::Vector4d(double(bg.r), double(bg.g), double(bg.b), double(bg.a)));
  json.key("compression")
      .string(in.compression == image::PngCompression::Fast    ? "fast"
              : in.compression == image::PngCompression::Small ? "small"
                                                               : "default");
  if (in.crop) {
    json.key("crop").boolean(*in.crop);
  }
  if (in.cropMarginGiven) {
    json.key("margin").string(lengthText(in.cropMarginPt) + "bp");
  }
  json.endObject();
}

void writeCamera(JsonWriter& json, const ResolvedScene& in) {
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

void writeStyle(JsonWriter& json, const ResolvedScene& in) {
  json.key("style").beginObject();
  json.key("theme").string(themeName(in.figure.theme));
  json.key("font_scale").number(in.render.fontScale);
  if (in.render.fontSizePt > 0.0) {
    json.key("font_size").string(lengthText(in.render.fontSizePt) + "pt");
  }
  json.key("line_width").number(in.lineWidth);
  json.endObject();
}

void writeAnimation(JsonWriter& json, const SceneFile::Animation& animation) {
  json.key("animation").beginObject();
  const auto whole = [](const NumericOption& option) { return static_cast<int>(option.fallback); };
  json.key("frames").integer(animation.frames.value_or(whole(option::kFrames)));
  json.key("fps").number(animation.fps.value_or(option::kFps.fallback));
  json.key("hold_start").integer(animation.holdStart.value_or(whole(option::kHoldStart)));
  json.key("hold_end").integer(animation.holdEnd.value_or(whole(option::kHoldEnd)));
  json.key("easing").string(animation.easing.value_or(Easing::Linear) == Easing::Smooth ? "smooth"
                                                                                        : "linear");
  json.key("loop").boolean(animation.loop.value_or(false));
  json.key("orbit").number(animation.orbitDeg.value_or(option::kOrbit.fallback));
  json.endObject();
}

}  // namespace

Result<std::string> printScene(const ResolvedScene& in, const SceneFile::Animation& animation,
                               MeshNames meshNames) {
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
      const ResolvedScene& panel = in.panels[i];
      json.beginObject();
      writeFigureKeys(json, panel, meshNames);
      writeCamera(json, panel);
      writeStyle(json, panel);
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

Result<std::string> inputsHash(const ResolvedScene& in) {
  Result<std::string> printed = printScene(in, SceneFile::Animation{}, MeshNames::Content);
  if (!printed) {
    return printed.error();
  }
  return hex(fnv1a(printed->data(), printed->size()));
}

}  // namespace rotviz
