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
#include "setting_fields.hpp"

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
    ROTVIZ_TRY(readGroup(r, Reader::child(top, "image"), imageFields(), scene.image));
  }
  if (has(top, "camera")) {
    ROTVIZ_TRY(readGroup(r, Reader::child(top, "camera"), cameraFields(), scene.camera));
  }
  if (has(top, "style")) {
    ROTVIZ_TRY(readGroup(r, Reader::child(top, "style"), styleFields(), scene.style));
  }
  if (has(top, "animation")) {
    ROTVIZ_TRY(readGroup(r, Reader::child(top, "animation"), animationFields(), scene.animation));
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
    add("mesh", meshKeys());
    add("labels", kLabelKeys);
    add("image", imageFields().keys());
    add("camera", cameraFields().keys());
    add("style", styleFields().keys());
    add("animation", animationFields().keys());
    return out;
  }();
  return keys;
}

}  // namespace rotviz
