// The printed scene (--print-scene: a scene file with every default filled in, which loads
// again to the same picture) and the inputs fingerprint, the hash of the printed scene with
// meshes by their content.
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/settings_json.hpp"

namespace rotviz {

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

namespace {

// What a figure or a panel is drawn from: the rotation, v_i, the body, labels, the figure and
// the objects.
// An object's shape keys, as the scene file gives them (`meshName` names a mesh's file).
template <typename MeshName>
void writeShape(JsonWriter& json, const SceneObject::Vector& v, const MeshName& /*meshName*/) {
  json.key("from").vector(v.from);
  json.key("to").vector(v.to);
}
template <typename MeshName>
void writeShape(JsonWriter& json, const SceneObject::Arc& a, const MeshName& /*meshName*/) {
  json.key("at").vector(a.at);
  json.key("normal").vector(a.normal);
  json.key("start").vector(a.start);
  char angle[64];
  std::snprintf(angle, sizeof angle, "%.17grad", a.angleRad);
  json.key("angle").string(angle);
}
template <typename MeshName>
void writeShape(JsonWriter& json, const SceneObject::Disc& d, const MeshName& /*meshName*/) {
  json.key("at").vector(d.at);
  json.key("normal").vector(d.normal);
  if (d.size > 0.0) {
    json.key("size").number(d.size);
  }
}
template <typename MeshName>
void writeShape(JsonWriter& json, const SceneObject::Mesh& m, const MeshName& meshName) {
  json.key("file").string(meshName(*m.data));
  json.key("opacity").number(m.opacity);
  if (m.fit != MeshFit::None) {
    json.key("fit").string(meshFitName(m.fit));
  }
  json.key("scale").number(m.scale);
  if (m.up != 0) {
    json.key("up").string(std::string(1, m.up));
  }
  if (!m.rotate.isIdentity(0.0)) {
    Eigen::VectorXd flat(9);
    for (int k = 0; k < 9; ++k) {
      flat[k] = m.rotate(k / 3, k % 3);
    }
    json.key("rotate").beginObject();
    json.key("matrix").vector(flat);
    json.endObject();
  }
  if (!m.translate.isZero(0.0)) {
    json.key("translate").vector(m.translate);
  }
}
// A point, a label, a triad: where it is, and its size.
template <typename K, typename MeshName>
void writeShape(JsonWriter& json, const K& k, const MeshName& /*meshName*/) {
  json.key("at").vector(k.at);
  if constexpr (requires { k.size; }) {
    if (k.size > 0.0) {
      json.key("size").number(k.size);
    }
  }
}

// An object's label, TeX and line width, for the kinds that take them.
template <typename K>
void writeLetters(JsonWriter& json, const K& k) {
  if constexpr (std::is_base_of_v<SceneObject::Lettered, K>) {
    if (!k.label.empty()) {
      json.key("label").string(k.label);
    }
    if (!k.tex.empty()) {
      json.key("tex").string(k.tex);
    }
  }
  if constexpr (std::is_base_of_v<SceneObject::Stroked, K>) {
    if (k.lineWidth != 1.0) {
      json.key("line_width").number(k.lineWidth);
    }
  }
}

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
      const auto tex = labels.tex.find(key);
      if (tex != labels.tex.end() && !(*text && (*text)->empty())) {
        json.key(key).beginObject();
        if (*text) {
          json.key("text").string(**text);
        }
        json.key("tex").string(tex->second);
        json.endObject();
      } else if (*text) {
        json.key(key);
        (*text)->empty() ? json.boolean(false) : json.string(**text);
      }
    }
    static const char* const kFormats[] = {"degrees", "radians", "pi", "none"};
    if (labels.angleFormat != AngleFormat::Degrees) {
      json.key("angle_format").string(kFormats[static_cast<int>(labels.angleFormat)]);
    }
    if (labels.angleDecimals) {
      json.key("angle_decimals").integer(*labels.angleDecimals);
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
    json.beginObject();
    json.key("type").string(objectTypes()[o.shape.index()]);
    std::visit([&](const auto& k) { writeShape(json, k, meshName); }, o.shape);
    if (o.color) {
      json.key("color").vector(Eigen::Vector4d(double(o.color->r), double(o.color->g),
                                               double(o.color->b), double(o.color->a)));
    }
    std::visit([&](const auto& k) { writeLetters(json, k); }, o.shape);
    json.key("transform").string(o.transformed ? productName(o.factors) : "none");
    json.endObject();
  }
  json.endArray();
}

// The resolved values as the scene file's groups give them, each key that is printed set.
Settings::Image printedImage(const ResolvedScene& in) {
  Settings::Image image;
  if (in.physicalWidth) {  // a length, so that a cropped page keeps it
    image.widthInches = in.render.width / in.render.dpi;
    image.heightInches = in.render.height / in.render.dpi;
  } else {
    image.width = in.render.width;
    image.height = in.render.height;
  }
  if (in.render.dpi > 0.0) {
    image.dpi = in.render.dpi;
  }
  image.samples = in.render.samples;
  image.background = in.render.background;
  image.compression = in.compression == image::PngCompression::Fast    ? "fast"
                      : in.compression == image::PngCompression::Small ? "small"
                                                                       : "default";
  image.crop = in.crop;
  if (in.cropMarginGiven) {
    image.cropMarginPt = in.cropMarginPt;
  }
  return image;
}

Settings::Camera printedCamera(const ResolvedScene& in) {
  Settings::Camera camera;
  const render::Camera& c = in.render.camera;
  if (c.eye) {
    camera.eye = *c.eye;
    camera.target = c.target;
    camera.up = c.up;
  } else {
    camera.azimuthDeg = c.azimuthDeg;
    camera.elevationDeg = c.elevationDeg;
  }
  camera.orthographic = c.orthographic;
  camera.margin = in.render.margin;
  camera.fovDeg = c.fovYDeg;
  return camera;
}

Settings::Style printedStyle(const ResolvedScene& in) {
  Settings::Style style;
  style.theme = in.figure.theme;
  style.fontScale = in.render.fontScale;
  if (in.render.fontSizePt > 0.0) {
    style.fontSizePt = in.render.fontSizePt;
  }
  style.lineWidth = in.lineWidth;
  if (!in.casing) {
    style.casing = false;
  }
  return style;
}

// Every value, the defaults where the animation gives none.
Settings::Animation printedAnimation(const Settings::Animation& animation) {
  const auto whole = [](const NumericOption& option) { return static_cast<int>(option.fallback); };
  Settings::Animation out;
  out.frames = animation.frames.value_or(whole(option::kFrames));
  out.fps = animation.fps.value_or(option::kFps.fallback);
  out.holdStart = animation.holdStart.value_or(whole(option::kHoldStart));
  out.holdEnd = animation.holdEnd.value_or(whole(option::kHoldEnd));
  out.easing = animation.easing.value_or(Easing::Linear);
  out.loop = animation.loop.value_or(false);
  out.orbitDeg = animation.orbitDeg.value_or(option::kOrbit.fallback);
  return out;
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
    writeGroup(json, printedImage(in));
    writeGroup(json, printedStyle(in));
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
      writeGroup(json, printedCamera(panel));
      writeGroup(json, printedStyle(panel));
      if (!scene.panels[i].title.empty()) {
        json.key("title").string(scene.panels[i].title);
      }
      json.endObject();
    }
    json.endArray();
    writeGroup(json, printedAnimation(animation));
    json.endObject();
    return json.str() + "\n";
  }
  writeFigureKeys(json, in, meshNames);
  if (in.scene && !in.scene->title.empty()) {
    json.key("title").string(in.scene->title);
  }
  writeGroup(json, printedImage(in));
  writeGroup(json, printedCamera(in));
  writeGroup(json, printedStyle(in));
  writeGroup(json, printedAnimation(animation));
  json.endObject();
  return json.str() + "\n";
}

Result<std::string> inputsHash(const ResolvedScene& in) {
  ROTVIZ_TRY_ASSIGN(std::string printed,
                    printScene(in, SceneFile::Animation{}, MeshNames::Content));
  return hex(fnv1a(printed.data(), printed.size()));
}
}  // namespace rotviz
