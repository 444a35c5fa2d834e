#include "rotviz/scene/scene_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <tuple>

#include "rotviz/base/limits.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/values.hpp"
#include "scene_reader.hpp"

namespace rotviz {
namespace {

using namespace scene_reader;  // NOLINT(google-build-using-namespace): the reader's own parts
Result<SceneFile> readNode(const Reader& r, const Node& top, const std::string& name,
                           const std::string& folder, bool panel);

// "labels": {...}: each built-in label renamed (a text) or off (false), and θ's format.
Result<BuiltInLabels> builtInLabels(const Reader& r, const Node& node) {
  ROTVIZ_TRY(r.keysOf(node, kLabelKeys));
  BuiltInLabels labels;
  const auto has = [](const Node& at, const char* key) { return at.value.contains(key); };
  const auto text = [&](const char* key, std::optional<std::string>& out) -> Result<void> {
    if (!has(node, key)) {
      return {};
    }
    const Node value = Reader::child(node, key);
    if (value.value.is_boolean()) {
      if (!value.value.get<bool>()) {
        out = std::string();  // drawn without this label
      }
      return {};
    }
    if (value.value.is_object()) {
      // {"text": …, "tex": …}: its text (the default's when left out) and its own TeX.
      if (Result<void> ok = r.keysOf(value, {"text", "tex"}); !ok) {
        return ok;
      }
      if (!has(value, "text") && !has(value, "tex")) {
        return r.expected(value, "an object with \"text\" (label markup) and \"tex\" (TeX)");
      }
      if (has(value, "text")) {
        ROTVIZ_TRY_ASSIGN(std::string given, r.labelText(Reader::child(value, "text")));
        out = given;
      }
      if (has(value, "tex")) {
        ROTVIZ_TRY_ASSIGN(std::string tex, r.labelText(Reader::child(value, "tex"), true));
        labels.tex[key] = tex;
      }
      return {};
    }
    if (!value.value.is_string() || value.value.get<std::string>().empty()) {
      return r.expected(value, "the label's text, {\"text\": …, \"tex\": …}, or false for none");
    }
    ROTVIZ_TRY_ASSIGN(std::string given, r.labelText(value));
    out = given;
    return {};
  };
  for (const auto& [key, out] :
       {std::pair{"v_i", &labels.vi}, std::pair{"v_f", &labels.vf}, std::pair{"axis", &labels.axis},
        std::pair{"angle", &labels.angle}}) {
    ROTVIZ_TRY(text(key, *out));
  }
  if (has(node, "angle_format")) {
    const Node format = Reader::child(node, "angle_format");
    const std::string value = format.value.is_string() ? format.value.get<std::string>() : "";
    if (value == "degrees") {
      labels.angleFormat = AngleFormat::Degrees;
    } else if (value == "radians") {
      labels.angleFormat = AngleFormat::Radians;
    } else if (value == "pi") {
      labels.angleFormat = AngleFormat::Pi;
    } else if (value == "none") {
      labels.angleFormat = AngleFormat::None;
    } else {
      return r.expected(format, "\"degrees\", \"radians\", \"pi\" or \"none\"");
    }
  }
  if (has(node, "angle_decimals")) {
    ROTVIZ_TRY_ASSIGN(int decimals, r.integerIn(Reader::child(node, "angle_decimals"), 0, 10));
    labels.angleDecimals = decimals;
  }
  if (has(node, "axes")) {
    ROTVIZ_TRY_ASSIGN(bool axes, r.boolean(Reader::child(node, "axes")));
    labels.axes = axes;
  }
  return labels;
}

bool hasKey(const Node& node, const char* key) {
  return node.value.contains(key);
}

// "image": the picture's size (pixels, or a length with dpi), samples, background,
// compression, crop and margin.
Result<void> readImage(const Reader& r, const Node& image, SceneFile::Image& out) {
  ROTVIZ_TRY(r.keysOf(image, kImageKeys));
  if (hasKey(image, "size")) {
    const Node size = Reader::child(image, "size");
    int w = 0;
    int h = 0;
    if (size.value.is_string()) {
      char x = 0;
      char rest = 0;
      if (std::sscanf(size.value.get<std::string>().c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 ||
          (x != 'x' && x != 'X')) {
        return r.expected(size, "\"WxH\" or [W, H]");
      }
    } else if (size.value.is_array() && size.value.size() == 2) {
      Result<int> rw = r.integerIn(Reader::item(size, 0), 1, kMaxImageSide);
      Result<int> rh = r.integerIn(Reader::item(size, 1), 1, kMaxImageSide);
      if (!rw || !rh) {
        return rw ? rh.error() : rw.error();
      }
      w = *rw;
      h = *rh;
    } else {
      return r.expected(size, "\"WxH\" or [W, H]");
    }
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
      return r.expected(size, "a width and height within 1.." + std::to_string(kMaxImageSide));
    }
    out.width = w;
    out.height = h;
  }
  for (const char* key : {"width", "height"}) {
    if (!hasKey(image, key)) {
      continue;
    }
    const Node node = Reader::child(image, key);
    ROTVIZ_TRY_ASSIGN(double inches, length(r, node));
    (std::string(key) == "width" ? out.widthInches : out.heightInches) = inches;
  }
  if (out.widthInches && out.width) {
    return r.expected(Reader::child(image, "width"),
                      "either \"size\" (pixels) or \"width\" (a length), not both");
  }
  if (out.heightInches && !out.widthInches) {
    return r.expected(Reader::child(image, "height"), "a \"width\" beside it");
  }
  if (hasKey(image, "dpi")) {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(image, "dpi"), option::kDpi));
    out.dpi = v;
  }
  if (hasKey(image, "samples")) {
    ROTVIZ_TRY_ASSIGN(int v, r.integerIn(Reader::child(image, "samples"), option::kSamples));
    out.samples = v;
  }
  if (hasKey(image, "background")) {
    ROTVIZ_TRY_ASSIGN(Color c, colour(r, Reader::child(image, "background"), true));
    out.background = c;
  }
  if (hasKey(image, "compression")) {
    const Node node = Reader::child(image, "compression");
    Result<std::string> s = r.string(node);
    if (!s || (*s != "fast" && *s != "default" && *s != "small")) {
      return r.expected(node, "\"fast\", \"default\" or \"small\"");
    }
    out.compression = *s;
  }
  if (hasKey(image, "crop")) {
    const Node node = Reader::child(image, "crop");
    if (!node.value.is_boolean()) {
      return r.expected(node, "true or false");
    }
    out.crop = node.value.get<bool>();
  }
  if (hasKey(image, "margin")) {
    const Node node = Reader::child(image, "margin");
    ROTVIZ_TRY_ASSIGN(double inches, length(r, node, true));
    if (inches * 72.0 > option::kMaxCropMarginBp) {
      return r.expected(node, "a margin of at most 10in");
    }
    out.cropMarginPt = inches * 72.0;
  }
  return {};
}

// "camera": the view, or an eye with a target and up; projection, margin and field of view.
Result<void> readCamera(const Reader& r, const Node& camera, SceneFile::Camera& out) {
  ROTVIZ_TRY(r.keysOf(camera, kCameraKeys));
  if (hasKey(camera, "view")) {
    const Node view = Reader::child(camera, "view");
    if (!view.value.is_array() || view.value.size() != 2) {
      return r.expected(view, "[azimuth, elevation] in degrees");
    }
    Result<double> az = r.number(Reader::item(view, 0));
    Result<double> el = r.numberIn(Reader::item(view, 1), -90.0, 90.0);
    if (!az || !el) {
      return az ? el.error() : az.error();
    }
    out.azimuthDeg = *az;
    out.elevationDeg = *el;
  }
  if (hasKey(camera, "projection")) {
    const Node node = Reader::child(camera, "projection");
    Result<std::string> s = r.string(node);
    if (!s || (*s != "perspective" && *s != "orthographic")) {
      return r.expected(node, "\"perspective\" or \"orthographic\"");
    }
    out.orthographic = *s == "orthographic";
  }
  if (hasKey(camera, "margin")) {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(camera, "margin"), option::kMargin));
    out.margin = v;
  }
  for (const auto& [key, field] :
       {std::pair<const char*, std::optional<Eigen::Vector3d>*>{"eye", &out.eye},
        {"target", &out.target},
        {"up", &out.up}}) {
    if (hasKey(camera, key)) {
      ROTVIZ_TRY_ASSIGN(Eigen::Vector3d v, r.vector3(Reader::child(camera, key)));
      *field = v;
    }
  }
  if ((out.target || out.up) && !out.eye) {
    return r.error(camera, "target and up go with eye (an explicit camera)");
  }
  if (out.eye) {
    const Eigen::Vector3d target = out.target.value_or(Eigen::Vector3d::Zero());
    const Eigen::Vector3d up = out.up.value_or(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d look = target - *out.eye;
    if (look.norm() == 0.0) {
      return r.error(Reader::child(camera, "eye"), "the eye is at the target");
    }
    if (look.normalized().cross(up).norm() < 1e-6) {
      return r.error(camera, "up is along the line of sight");
    }
    if (hasKey(camera, "view")) {
      return r.error(Reader::child(camera, "view"), "conflicts with eye: give one of them");
    }
  }
  if (hasKey(camera, "fov")) {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(camera, "fov"), option::kFov));
    out.fovDeg = v;
  }
  return {};
}

// "style": the theme, line width and font size or scale.
Result<void> readStyle(const Reader& r, const Node& style, SceneFile::Style& out) {
  ROTVIZ_TRY(r.keysOf(style, kStyleKeys));
  if (hasKey(style, "theme")) {
    const Node node = Reader::child(style, "theme");
    Result<std::string> s = r.string(node);
    Result<Theme> theme = s ? parseTheme(*s) : Result<Theme>(Error{""});
    if (!theme) {
      return r.expected(node, "\"document\", \"dark\" or \"print\"");
    }
    out.theme = *theme;
  }
  if (hasKey(style, "line_width")) {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(style, "line_width"), option::kLineWidth));
    out.lineWidth = v;
  }
  if (hasKey(style, "font_size")) {
    const Node node = Reader::child(style, "font_size");
    ROTVIZ_TRY(length(r, node));
    const double pt = *parseLengthPoints(node.value.get<std::string>());
    if (pt < option::kMinFontSizePt || pt > option::kMaxFontSizePt) {
      return r.expected(node, "a font size of 1pt to 500pt");
    }
    out.fontSizePt = pt;
  }
  if (hasKey(style, "font_scale")) {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(style, "font_scale"), option::kFontScale));
    out.fontScale = v;
  }
  return {};
}

// "animation": frames, holds, fps, easing, loop and orbit.
Result<void> readAnimation(const Reader& r, const Node& animation, SceneFile::Animation& out) {
  ROTVIZ_TRY(r.keysOf(animation, kAnimationKeys));
  const auto count = [&](const char* key, const NumericOption& option,
                         std::optional<int>& into) -> Result<void> {
    if (hasKey(animation, key)) {
      ROTVIZ_TRY_ASSIGN(int v, r.integerIn(Reader::child(animation, key), option));
      into = v;
    }
    return {};
  };
  for (const auto& [key, option, field] :
       {std::tuple<const char*, NumericOption, std::optional<int>*>{"frames", option::kFrames,
                                                                    &out.frames},
        {"hold_start", option::kHoldStart, &out.holdStart},
        {"hold_end", option::kHoldEnd, &out.holdEnd}}) {
    ROTVIZ_TRY(count(key, option, *field));
  }
  if (hasKey(animation, "fps")) {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(animation, "fps"), option::kFps));
    out.fps = v;
  }
  if (hasKey(animation, "easing")) {
    const Node node = Reader::child(animation, "easing");
    Result<std::string> s = r.string(node);
    Result<Easing> e = s ? parseEasing(*s) : Result<Easing>(Error{""});
    if (!e) {
      return r.expected(node, "\"linear\" or \"smooth\"");
    }
    out.easing = *e;
  }
  if (hasKey(animation, "loop")) {
    ROTVIZ_TRY_ASSIGN(bool b, r.boolean(Reader::child(animation, "loop")));
    out.loop = b;
  }
  if (hasKey(animation, "orbit")) {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(animation, "orbit"), option::kOrbit));
    out.orbitDeg = v;
  }
  return {};
}

Result<SceneFile> readScene(const json& root, const std::string& name, const std::string& folder,
                            const SceneTrust& trust) {
  const Reader r(name, trust.confine, trust.rawTex);
  // The objects of the scene and of all its panels, counted before any is read.
  const auto objectsOf = [](const json& node) -> std::size_t {
    const auto at = node.is_object() ? node.find("objects") : node.end();
    return at != node.end() && at->is_array() ? at->size() : 0;
  };
  std::size_t objects = objectsOf(root);
  if (root.is_object() && root.contains("panels") && root["panels"].is_array()) {
    for (const json& panel : root["panels"]) {
      objects += objectsOf(panel);
    }
  }
  if (objects > kMaxSceneObjects) {
    return r.error(Node{root, ""}, std::to_string(objects) +
                                       " objects (panels included), more than the limit of " +
                                       std::to_string(kMaxSceneObjects));
  }
  return readNode(r, Node{root, ""}, name, folder, false);
}

Result<SceneFile> readNode(const Reader& r, const Node& top, const std::string& name,
                           const std::string& folder, bool panel) {
  ROTVIZ_TRY(r.keysOf(top, panel ? kPanelKeys : kTopKeys));
  SceneFile scene;
  scene.name = name;
  const auto has = hasKey;
  if (has(top, "rotation")) {
    const Node rotation = Reader::child(top, "rotation");
    if (rotation.value.is_array()) {
      if (rotation.value.empty()) {
        return r.expected(rotation, "at least one rotation");
      }
      for (std::size_t i = 0; i < rotation.value.size(); ++i) {
        ROTVIZ_TRY_ASSIGN(RotationSpec spec, rotationSpec(r, Reader::item(rotation, i)));
        scene.rotations.push_back(std::move(spec));
      }
    } else {
      ROTVIZ_TRY_ASSIGN(RotationSpec spec, rotationSpec(r, rotation));
      scene.rotations.push_back(std::move(spec));
    }
  }
  if (has(top, "vector")) {
    ROTVIZ_TRY_ASSIGN(Eigen::Vector3d v, r.vector3(Reader::child(top, "vector")));
    if (v.cwiseAbs().maxCoeff() == 0.0) {
      return r.error(Reader::child(top, "vector"), "the zero vector cannot be drawn as v_i");
    }
    scene.vector = v;
  }
  if (has(top, "mesh")) {
    ROTVIZ_TRY(bodyMesh(r, Reader::child(top, "mesh"), folder, scene));
  }
  if (has(top, "title")) {
    ROTVIZ_TRY_ASSIGN(std::string t, r.labelText(Reader::child(top, "title")));
    scene.title = t;
  }
  if (has(top, "panels")) {
    const Node panels = Reader::child(top, "panels");
    if (!panels.value.is_array() || panels.value.empty() || panels.value.size() > 64) {
      return r.expected(panels, "an array of 1 to 64 panels");
    }
    for (std::size_t i = 0; i < panels.value.size(); ++i) {
      ROTVIZ_TRY_ASSIGN(SceneFile p, readNode(r, Reader::item(panels, i), name, folder, true));
      scene.panels.push_back(std::move(p));
    }
  }
  if (has(top, "layout")) {
    const Node layout = Reader::child(top, "layout");
    ROTVIZ_TRY(r.keysOf(layout, kLayoutKeys));
    if (has(layout, "columns")) {
      ROTVIZ_TRY_ASSIGN(int c, r.integerIn(Reader::child(layout, "columns"), option::kColumns));
      scene.columns = c;
    }
    if (has(layout, "spacing")) {
      ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::child(layout, "spacing"), option::kSpacing));
      scene.spacingPx = v;
    }
  }
  if (has(top, "figure")) {
    const Node node = Reader::child(top, "figure");
    if (node.value.is_object()) {
      // The rotation's figure, drawn as its keys say.
      ROTVIZ_TRY(r.keysOf(node, kFigureKeys));
      if (has(node, "steps")) {
        const Node steps = Reader::child(node, "steps");
        Result<std::string> text = r.string(steps);
        Result<StepsMode> mode = text ? parseSteps(*text) : Result<StepsMode>(text.error());
        if (!mode) {
          return r.expected(steps, "\"auto\", \"factors\", \"net\" or \"both\"");
        }
        scene.steps = *mode;
      }
    } else {
      Result<std::string> f = r.string(node);
      if (!f || (*f != "rotation" && *f != "none")) {
        return r.expected(node,
                          "\"rotation\" (the rotation's figure), \"none\" (objects only) or an "
                          "object of the rotation's figure's keys (steps)");
      }
      scene.rotationFigure = *f == "rotation";
    }
  }
  if (has(top, "objects")) {
    const Node objects = Reader::child(top, "objects");
    if (!objects.value.is_array()) {
      return r.expected(objects, "an array of objects");
    }
    for (std::size_t i = 0; i < objects.value.size(); ++i) {
      Result<SceneObject> object = sceneObject(r, Reader::item(objects, i), folder);
      if (!object) {
        return object.error();
      }
      scene.objects.push_back(std::move(object).value());
    }
  }
  if (has(top, "labels")) {
    const Node labels = Reader::child(top, "labels");
    if (labels.value.is_object()) {
      ROTVIZ_TRY_ASSIGN(BuiltInLabels given, builtInLabels(r, labels));
      scene.showLabels = true;
      scene.labels = given;
    } else if (labels.value.is_boolean()) {
      scene.showLabels = labels.value.get<bool>();
    } else {
      return r.expected(labels, "true, false or an object naming the built-in labels");
    }
  }
  if (has(top, "image")) {
    ROTVIZ_TRY(readImage(r, Reader::child(top, "image"), scene.image));
  }
  if (has(top, "camera")) {
    ROTVIZ_TRY(readCamera(r, Reader::child(top, "camera"), scene.camera));
  }
  if (has(top, "style")) {
    ROTVIZ_TRY(readStyle(r, Reader::child(top, "style"), scene.style));
  }
  if (has(top, "animation")) {
    ROTVIZ_TRY(readAnimation(r, Reader::child(top, "animation"), scene.animation));
  }
  return scene;
}

}  // namespace

Result<SceneFile> parseScene(std::string_view text, const std::string& name,
                             const std::string& folder, const SceneTrust& trust) {
  if (text.size() > kMaxSceneFileBytes) {
    return errorAt(name, "",
                   std::to_string(text.size()) + " bytes, more than the scene file limit of " +
                       std::to_string(kMaxSceneFileBytes));
  }
  // The depth first, in one pass: nlohmann's parser with a depth callback takes time quadratic
  // in the values (300,000 empty objects: 55 s), and a value too deep overflows the stack of
  // whatever walks it.
  if (jsonNestingDepth(text) > kMaxSceneDepth) {
    return errorAt(
        name, "", "nested more than " + std::to_string(kMaxSceneDepth) + " levels deep, the limit");
  }
  if (const std::optional<std::string> twice = duplicateJsonKey(text)) {
    return errorAt(name, *twice, "given twice (a JSON object takes each key once)");
  }
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // The line and column of the byte where parsing stopped.
    const std::size_t at = std::min(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      column = text[i] == '\n' ? 1 : column + 1;
      line += text[i] == '\n' ? 1 : 0;
    }
    // What the parser says, without what it last read: a file that is not JSON (one a scene
    // from elsewhere named, say) is never quoted.
    std::string what = e.what();
    what = what.substr(0, what.find("; last read"));
    const std::size_t colon = what.rfind(": ");
    what = colon == std::string::npos ? what : what.substr(colon + 2);
    Error error = errorAt(name, "",
                          "line " + std::to_string(line) + ", column " + std::to_string(column) +
                              ": not valid JSON: " + what);
    error.line = static_cast<int>(line);
    error.column = static_cast<int>(column);
    return error;
  } catch (const json::exception& e) {
    // A number beyond the range of double (found by fuzz/scene_fuzz), and the like.
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    what = bracket == std::string::npos ? what : what.substr(bracket + 2);
    return Error{name + ": not valid JSON: " + what};
  }
  return readScene(root, name, folder, trust);
}

std::vector<std::string> filesNamed(const SceneFile& scene) {
  std::vector<std::string> files;
  if (scene.meshFile && !scene.meshFile->empty()) {
    files.push_back(*scene.meshFile);
  }
  for (const SceneObject& object : scene.objects) {
    if (const auto* mesh = std::get_if<SceneObject::Mesh>(&object.shape)) {
      files.push_back(mesh->file);
    }
  }
  for (const SceneFile& panel : scene.panels) {
    const std::vector<std::string> more = filesNamed(panel);
    files.insert(files.end(), more.begin(), more.end());
  }
  return files;
}

Result<SceneFile> loadSceneFile(const std::string& path, const SceneTrust& trust) {
  if (!trust.confine.empty()) {
    ROTVIZ_TRY(checkInside(path, trust.confine));
  }
  ROTVIZ_TRY(checkInputFile(path, kMaxSceneFileBytes, "scene file"));
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return Error{path + ": cannot open"};
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parseScene(text.str(), path, std::filesystem::path(path).parent_path().string(), trust);
}

SceneFile panelScene(const SceneFile& scene, std::size_t index) {
  const SceneFile& own = scene.panels.at(index);
  SceneFile panel = own;
  static_cast<Settings&>(panel) = overlay(scene, own);
  if (panel.rotations.empty()) {
    panel.rotations = scene.rotations;
  }
  return panel;
}

const std::vector<std::string>& sceneKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out = kTopKeys;
    const auto add = [&](const std::string& prefix, const std::vector<std::string>& sub) {
      for (const std::string& k : sub) {
        out.push_back(prefix + "." + k);
      }
    };
    add("rotation", kRotationKeys);
    add("objects", kObjectKeys);
    add("panels", kPanelKeys);
    add("layout", kLayoutKeys);
    add("figure", kFigureKeys);
    add("mesh", kMeshKeys);
    add("labels", kLabelKeys);
    add("image", kImageKeys);
    add("camera", kCameraKeys);
    add("style", kStyleKeys);
    add("animation", kAnimationKeys);
    return out;
  }();
  return keys;
}

}  // namespace rotviz
