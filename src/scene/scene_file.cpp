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

#include "rotviz/scene/options.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

using nlohmann::json;

// A JSON value with its path ("camera.view", "rotation[1].axis") for messages.
struct Node {
  const json& value;
  std::string path;
};

// A value as a message quotes it: JSON text, a short excerpt.
std::string describe(const json& value) {
  return excerpt(value.dump());
}

class Reader {
 public:
  Reader(std::string name, std::string confine)
      : name_(std::move(name)), confine_(std::move(confine)) {}

  // The file a scene names at `node`: relative to the scene's folder, and inside the folder
  // the scene is confined to, if any.
  [[nodiscard]] Result<std::string> file(const Node& node, const std::string& folder) const {
    const std::filesystem::path file = node.value.get<std::string>();
    const std::string path =
        file.is_absolute() || folder.empty() ? file.string() : (folder / file).string();
    if (!confine_.empty()) {
      if (Result<bool> inside = checkInside(path, confine_); !inside) {
        return error(node, inside.error().message);
      }
    }
    return path;
  }

  [[nodiscard]] Error error(const Node& node, const std::string& what) const {
    return Error{name_ + ": " + (node.path.empty() ? "the scene" : node.path) + ": " + what};
  }
  [[nodiscard]] Error expected(const Node& node, const std::string& what) const {
    return error(node, "expected " + what + ", got " + describe(node.value));
  }

  // Every key of the object must be one of `keys`.
  [[nodiscard]] Result<bool> keysOf(const Node& node, const std::vector<std::string>& keys) const {
    if (!node.value.is_object()) {
      return expected(node, "an object");
    }
    for (const auto& [key, value] : node.value.items()) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        const std::string near = closestMatch(key, keys);
        return error(
            child(node, key),
            "unknown key" + (near.empty() ? std::string() : " (did you mean \"" + near + "\"?)"));
      }
    }
    return true;
  }

  [[nodiscard]] static Node child(const Node& node, const std::string& key) {
    return Node{node.value.at(key), node.path.empty() ? key : node.path + "." + key};
  }
  [[nodiscard]] static Node item(const Node& node, std::size_t index) {
    return Node{node.value.at(index), node.path + "[" + std::to_string(index) + "]"};
  }

  [[nodiscard]] Result<double> number(const Node& node) const {
    if (!node.value.is_number() || !std::isfinite(node.value.get<double>())) {
      return expected(node, "a number");
    }
    return node.value.get<double>();
  }
  [[nodiscard]] Result<double> numberIn(const Node& node, const NumericOption& option) const {
    return numberIn(node, option.low, option.high);
  }
  [[nodiscard]] Result<int> integerIn(const Node& node, const NumericOption& option) const {
    return integerIn(node, static_cast<long long>(option.low), static_cast<long long>(option.high));
  }
  [[nodiscard]] Result<double> numberIn(const Node& node, double low, double high) const {
    Result<double> v = number(node);
    if (v && (*v < low || *v > high)) {
      return expected(node, "a number within " + text(low) + ".." + text(high));
    }
    return v;
  }
  [[nodiscard]] Result<int> integerIn(const Node& node, long long low, long long high) const {
    if (!node.value.is_number_integer() || node.value.get<long long>() < low ||
        node.value.get<long long>() > high) {
      return expected(node,
                      "a whole number within " + std::to_string(low) + ".." + std::to_string(high));
    }
    return static_cast<int>(node.value.get<long long>());
  }
  [[nodiscard]] Result<bool> boolean(const Node& node) const {
    if (!node.value.is_boolean()) {
      return expected(node, "true or false");
    }
    return node.value.get<bool>();
  }
  [[nodiscard]] Result<std::string> string(const Node& node) const {
    if (!node.value.is_string()) {
      return expected(node, "a string");
    }
    return node.value.get<std::string>();
  }
  // [x, y, z] or "x,y,z", as text for the spec parser.
  [[nodiscard]] Result<std::string> numbersText(const Node& node, std::size_t count) const {
    if (node.value.is_string()) {
      return node.value.get<std::string>();
    }
    if (!node.value.is_array() || node.value.size() != count) {
      return expected(node, std::to_string(count) + " numbers");
    }
    std::string out;
    for (std::size_t i = 0; i < count; ++i) {
      Result<double> v = number(item(node, i));
      if (!v) {
        return v.error();
      }
      out += (i ? "," : "") + text(*v);
    }
    return out;
  }
  [[nodiscard]] Result<Eigen::Vector3d> vector3(const Node& node) const {
    Result<std::string> t = numbersText(node, 3);
    if (!t) {
      return t.error();
    }
    Result<Eigen::Vector3d> v = parseVector3(*t);
    if (!v) {
      return error(node, v.error().message);
    }
    return v;
  }

  // The shortest text that reads back as v ("0.1", not "0.10000000000000001").
  static std::string text(double v) {
    char buffer[32];
    const std::to_chars_result end = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, end.ptr);
  }

  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::string confine_;
};

// A colour: a name, "#RRGGBB[AA]", or [r, g, b(, a)] in 0..1 (what --print-scene writes,
// exactly); "transparent" too where `transparent` allows it.
Result<Color> colour(const Reader& r, const Node& node, bool transparent) {
  if (node.value.is_array() && (node.value.size() == 3 || node.value.size() == 4)) {
    float channels[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    for (std::size_t i = 0; i < node.value.size(); ++i) {
      Result<double> v = r.numberIn(Reader::item(node, i), 0.0, 1.0);
      if (!v) {
        return v.error();
      }
      channels[i] = static_cast<float>(*v);
    }
    return Color{channels[0], channels[1], channels[2], channels[3]};
  }
  const std::string what = transparent ? "a colour name or \"#RRGGBB\" (or \"transparent\")"
                                       : "a colour name or \"#RRGGBB\"";
  if (!node.value.is_string()) {
    return r.expected(node, what);
  }
  const std::string text = node.value.get<std::string>();
  if (transparent && text == "transparent") {
    return Color{1.0f, 1.0f, 1.0f, 0.0f};
  }
  Result<Color> c = parseColor(text);
  if (!c) {
    return r.expected(node, what);
  }
  return c;
}

const std::vector<std::string> kTopKeys = {"rotation", "vector", "mesh",   "labels", "figure",
                                           "objects",  "image",  "camera", "style",  "animation",
                                           "panels",   "layout", "title"};
// A panel takes what a figure takes, but the image, the animation and panels of its own.
const std::vector<std::string> kPanelKeys = {"rotation", "vector", "mesh",  "labels", "figure",
                                             "objects",  "camera", "style", "title"};
const std::vector<std::string> kLayoutKeys = {"columns", "spacing"};
const std::vector<std::string> kObjectKeys = {
    "type",  "from",  "to",        "at",   "normal",  "start", "angle",     "size",
    "color", "label", "transform", "file", "opacity", "scale", "line_width"};
const std::vector<std::string> kRotationKeys = {"axis", "angle", "sigma",          "improper",
                                                "from", "to",    "half_turn_axis", "matrix",
                                                "quat", "euler"};
const std::vector<std::string> kImageKeys = {"size", "samples", "background", "compression"};
const std::vector<std::string> kCameraKeys = {"view", "projection", "margin", "fov",
                                              "eye",  "target",     "up"};
const std::vector<std::string> kStyleKeys = {"theme", "font_scale", "line_width"};
const std::vector<std::string> kAnimationKeys = {"frames", "fps",  "hold_start", "hold_end",
                                                 "easing", "loop", "orbit"};

Result<RotationSpec> rotationSpec(const Reader& r, const Node& node) {
  if (node.value.is_string()) {
    Result<RotationSpec> spec = parseRotationSpec(node.value.get<std::string>(), node.path);
    if (!spec) {
      return Error{r.name() + ": " + spec.error().message};
    }
    return spec;
  }
  if (Result<bool> ok = r.keysOf(node, kRotationKeys); !ok) {
    return ok.error();
  }
  std::vector<SpecField> fields;
  for (const auto& [key, value] : node.value.items()) {
    const Node field = Reader::child(node, key);
    const std::string label = r.name() + ": " + field.path;
    std::string text;
    if (key == "improper") {
      Result<bool> b = r.boolean(field);
      if (!b) {
        return b.error();
      }
      if (*b) {
        fields.push_back(SpecField{"improper", "", label});
      }
      continue;
    }
    if (key == "angle") {
      if (value.is_number()) {
        Result<double> v = r.number(field);
        if (!v) {
          return v.error();
        }
        text = Reader::text(*v);  // degrees, as on the command line
      } else {
        Result<std::string> s = r.string(field);
        if (!s) {
          return r.expected(field, "an angle: a number of degrees or a string such as \"0.5rad\"");
        }
        text = *s;
      }
    } else if (key == "sigma") {
      Result<int> v = r.integerIn(field, -1, 1);
      if (!v || *v == 0) {
        return r.expected(field, "1 or -1");
      }
      text = std::to_string(*v);
    } else if (key == "euler") {
      Result<std::string> s = r.string(field);
      if (!s) {
        return r.expected(field, "a string such as \"ZYX:30,20,10\"");
      }
      text = *s;
    } else if (key == "matrix") {
      // Nine numbers, row-major, or three rows of three.
      json rows = value;
      if (value.is_array() && value.size() == 3 && value[0].is_array()) {
        rows = json::array();
        for (std::size_t i = 0; i < 3; ++i) {
          const Node row = Reader::item(field, i);
          if (!row.value.is_array() || row.value.size() != 3) {
            return r.expected(row, "a row of 3 numbers");
          }
          for (const json& x : row.value) {
            rows.push_back(x);
          }
        }
      }
      Result<std::string> t = r.numbersText(Node{rows, field.path}, 9);
      if (!t) {
        return r.expected(field, "9 numbers (row-major) or 3 rows of 3");
      }
      text = *t;
    } else {
      const std::size_t count = key == "quat" ? 4 : 3;
      Result<std::string> t = r.numbersText(field, count);
      if (!t) {
        return t.error();
      }
      text = *t;
    }
    fields.push_back(SpecField{key == "half_turn_axis" ? "half-turn-axis" : key, text, label});
  }
  Result<RotationSpec> spec = specFromFields(fields, r.name() + ": " + node.path);
  return spec;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    out += (out.empty() ? "" : ", ") + w;
  }
  return out;
}

Result<SceneObject> sceneObject(const Reader& r, const Node& node, const std::string& folder) {
  if (Result<bool> ok = r.keysOf(node, kObjectKeys); !ok) {
    return ok.error();
  }
  if (!node.value.contains("type")) {
    return r.error(node, "needs a \"type\": vector, point, label, disc, arc, triad or mesh");
  }
  const Node typeNode = Reader::child(node, "type");
  Result<std::string> type = r.string(typeNode);
  struct Kind {
    const char* name;
    SceneObject::Kind kind;
    std::vector<std::string> keys;  // besides type, color, transform
  };
  static const std::vector<Kind> kinds = {
      {"vector", SceneObject::Kind::Vector, {"from", "to", "label", "line_width"}},
      {"point", SceneObject::Kind::Point, {"at", "size", "label"}},
      {"label", SceneObject::Kind::Label, {"at", "label"}},
      {"disc", SceneObject::Kind::Disc, {"at", "normal", "size"}},
      {"arc", SceneObject::Kind::Arc, {"at", "normal", "start", "angle", "label", "line_width"}},
      {"triad", SceneObject::Kind::Triad, {"at", "size", "label", "line_width"}},
      {"mesh", SceneObject::Kind::Mesh, {"file", "opacity", "scale"}},
  };
  const auto kind = std::find_if(kinds.begin(), kinds.end(),
                                 [&](const Kind& k) { return type && *type == k.name; });
  if (kind == kinds.end()) {
    return r.expected(typeNode, "vector, point, label, disc, arc, triad or mesh");
  }
  SceneObject object;
  object.kind = kind->kind;
  for (const auto& [key, value] : node.value.items()) {
    const Node field = Reader::child(node, key);
    if (key == "type") {
      continue;
    }
    if (key != "color" && key != "transform" &&
        std::find(kind->keys.begin(), kind->keys.end(), key) == kind->keys.end()) {
      return r.error(field, std::string("not a key of a ") + kind->name + " (it takes " +
                                joined(kind->keys) + ", color, transform)");
    }
    if (key == "from" || key == "to" || key == "at" || key == "normal" || key == "start") {
      Result<Eigen::Vector3d> v = r.vector3(field);
      if (!v) {
        return v.error();
      }
      if (key == "normal" && v->norm() == 0.0) {
        return r.error(field, "the zero vector has no direction");
      }
      Eigen::Vector3d& target = key == "from"     ? object.from
                                : key == "to"     ? object.to
                                : key == "at"     ? object.at
                                : key == "normal" ? object.normal
                                                  : object.start;
      target = *v;
    } else if (key == "angle") {
      if (value.is_number()) {
        Result<double> v = r.number(field);
        if (!v) {
          return v.error();
        }
        object.angleRad = *v * std::numbers::pi / 180.0;
      } else {
        Result<std::string> t = r.string(field);
        Result<double> a = t ? parseAngleRad(*t) : Result<double>(Error{""});
        if (!a) {
          return r.expected(field, "an angle: a number of degrees or a string such as \"0.5rad\"");
        }
        object.angleRad = *a;
      }
    } else if (key == "size") {
      Result<double> v = r.numberIn(field, 1e-6, 1e6);
      if (!v) {
        return v.error();
      }
      object.size = *v;
    } else if (key == "color") {
      Result<Color> c = colour(r, field, false);
      if (!c) {
        return c.error();
      }
      object.color = *c;
    } else if (key == "label") {
      Result<std::string> t = r.string(field);
      if (!t) {
        return t.error();
      }
      if (characterCount(*t) > kMaxLabelLength) {
        return r.error(
            field, "longer than the limit of " + std::to_string(kMaxLabelLength) + " characters");
      }
      object.label = *t;
    } else if (key == "transform") {
      Result<std::string> t = r.string(field);
      if (!t || (*t != "none" && *t != "T")) {
        return r.expected(field, "\"none\" or \"T\" (drawn as the scene's rotation carries it)");
      }
      object.transformed = *t == "T";
    } else if (key == "file") {
      Result<std::string> t = r.string(field);
      if (!t || t->empty()) {
        return r.expected(field, "a mesh file name");
      }
      Result<std::string> path = r.file(field, folder);
      if (!path) {
        return path.error();
      }
      object.file = *path;  // read when the scene is resolved (a MeshStore)
      object.fileKey = field.path;
    } else if (key == "opacity") {
      Result<double> v = r.numberIn(field, 0.0, 1.0);
      if (!v) {
        return v.error();
      }
      object.opacity = *v;
    } else if (key == "scale") {
      Result<double> v = r.numberIn(field, 1e-6, 1e6);
      if (!v) {
        return v.error();
      }
      object.scale = *v;
    } else if (key == "line_width") {
      Result<double> v = r.numberIn(field, 0.1, 10.0);
      if (!v) {
        return v.error();
      }
      object.lineWidth = *v;
    }
  }
  if (object.kind == SceneObject::Kind::Vector && (object.to - object.from).norm() == 0.0) {
    return r.error(node, "a vector needs \"to\" away from \"from\"");
  }
  if (object.kind == SceneObject::Kind::Label && object.label.empty()) {
    return r.error(node, "a label needs \"label\": its text");
  }
  if (object.kind == SceneObject::Kind::Mesh && object.file.empty()) {
    return r.error(node, "a mesh needs \"file\"");
  }
  return object;
}

Result<SceneFile> readNode(const Reader& r, const Node& top, const std::string& name,
                           const std::string& folder, bool panel);

Result<SceneFile> readScene(const json& root, const std::string& name, const std::string& folder,
                            const std::string& confine) {
  const Reader r(name, confine);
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
  if (Result<bool> ok = r.keysOf(top, panel ? kPanelKeys : kTopKeys); !ok) {
    return ok.error();
  }
  SceneFile scene;
  scene.name = name;
  const auto has = [](const Node& node, const char* key) { return node.value.contains(key); };
  if (has(top, "rotation")) {
    const Node rotation = Reader::child(top, "rotation");
    if (rotation.value.is_array()) {
      if (rotation.value.empty()) {
        return r.expected(rotation, "at least one rotation");
      }
      for (std::size_t i = 0; i < rotation.value.size(); ++i) {
        Result<RotationSpec> spec = rotationSpec(r, Reader::item(rotation, i));
        if (!spec) {
          return spec.error();
        }
        scene.rotations.push_back(std::move(spec).value());
      }
    } else {
      Result<RotationSpec> spec = rotationSpec(r, rotation);
      if (!spec) {
        return spec.error();
      }
      scene.rotations.push_back(std::move(spec).value());
    }
  }
  if (has(top, "vector")) {
    Result<Eigen::Vector3d> v = r.vector3(Reader::child(top, "vector"));
    if (!v) {
      return v.error();
    }
    if (v->cwiseAbs().maxCoeff() == 0.0) {
      return r.error(Reader::child(top, "vector"), "the zero vector cannot be drawn as v_i");
    }
    scene.vector = *v;
  }
  if (has(top, "mesh")) {
    const Node mesh = Reader::child(top, "mesh");
    if (mesh.value.is_boolean() && !mesh.value.get<bool>()) {
      scene.showMesh = false;
    } else if (mesh.value.is_string() && !mesh.value.get<std::string>().empty()) {
      Result<std::string> path = r.file(mesh, folder);
      if (!path) {
        return path.error();
      }
      scene.meshFile = *path;
    } else {
      return r.expected(mesh, "a mesh file name, or false for no body");
    }
  }
  if (has(top, "title")) {
    Result<std::string> t = r.string(Reader::child(top, "title"));
    if (!t) {
      return t.error();
    }
    if (characterCount(*t) > kMaxLabelLength) {
      return r.error(Reader::child(top, "title"),
                     "longer than the limit of " + std::to_string(kMaxLabelLength) + " characters");
    }
    scene.title = *t;
  }
  if (has(top, "panels")) {
    const Node panels = Reader::child(top, "panels");
    if (!panels.value.is_array() || panels.value.empty() || panels.value.size() > 64) {
      return r.expected(panels, "an array of 1 to 64 panels");
    }
    for (std::size_t i = 0; i < panels.value.size(); ++i) {
      Result<SceneFile> p = readNode(r, Reader::item(panels, i), name, folder, true);
      if (!p) {
        return p.error();
      }
      scene.panels.push_back(std::move(p).value());
    }
  }
  if (has(top, "layout")) {
    const Node layout = Reader::child(top, "layout");
    if (Result<bool> ok = r.keysOf(layout, kLayoutKeys); !ok) {
      return ok.error();
    }
    if (has(layout, "columns")) {
      Result<int> c = r.integerIn(Reader::child(layout, "columns"), option::kColumns);
      if (!c) {
        return c.error();
      }
      scene.columns = *c;
    }
    if (has(layout, "spacing")) {
      Result<double> v = r.numberIn(Reader::child(layout, "spacing"), option::kSpacing);
      if (!v) {
        return v.error();
      }
      scene.spacingPx = *v;
    }
  }
  if (has(top, "figure")) {
    const Node node = Reader::child(top, "figure");
    Result<std::string> f = r.string(node);
    if (!f || (*f != "rotation" && *f != "none")) {
      return r.expected(node, "\"rotation\" (the rotation's figure) or \"none\" (objects only)");
    }
    scene.rotationFigure = *f == "rotation";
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
    Result<bool> b = r.boolean(Reader::child(top, "labels"));
    if (!b) {
      return b.error();
    }
    scene.showLabels = *b;
  }
  if (has(top, "image")) {
    const Node image = Reader::child(top, "image");
    if (Result<bool> ok = r.keysOf(image, kImageKeys); !ok) {
      return ok.error();
    }
    if (has(image, "size")) {
      const Node size = Reader::child(image, "size");
      int w = 0;
      int h = 0;
      if (size.value.is_string()) {
        char x = 0;
        char rest = 0;
        if (std::sscanf(size.value.get<std::string>().c_str(), "%d%c%d%c", &w, &x, &h, &rest) !=
                3 ||
            (x != 'x' && x != 'X')) {
          return r.expected(size, "\"WxH\" or [W, H]");
        }
      } else if (size.value.is_array() && size.value.size() == 2) {
        Result<int> rw = r.integerIn(Reader::item(size, 0), 1, 16384);
        Result<int> rh = r.integerIn(Reader::item(size, 1), 1, 16384);
        if (!rw || !rh) {
          return rw ? rh.error() : rw.error();
        }
        w = *rw;
        h = *rh;
      } else {
        return r.expected(size, "\"WxH\" or [W, H]");
      }
      if (w < 1 || h < 1 || w > 16384 || h > 16384) {
        return r.expected(size, "a width and height within 1..16384");
      }
      scene.image.width = w;
      scene.image.height = h;
    }
    if (has(image, "samples")) {
      Result<int> v = r.integerIn(Reader::child(image, "samples"), option::kSamples);
      if (!v) {
        return v.error();
      }
      scene.image.samples = *v;
    }
    if (has(image, "background")) {
      Result<Color> c = colour(r, Reader::child(image, "background"), true);
      if (!c) {
        return c.error();
      }
      scene.image.background = *c;
    }
    if (has(image, "compression")) {
      const Node node = Reader::child(image, "compression");
      Result<std::string> s = r.string(node);
      if (!s || (*s != "fast" && *s != "default" && *s != "small")) {
        return r.expected(node, "\"fast\", \"default\" or \"small\"");
      }
      scene.image.compression = *s;
    }
  }
  if (has(top, "camera")) {
    const Node camera = Reader::child(top, "camera");
    if (Result<bool> ok = r.keysOf(camera, kCameraKeys); !ok) {
      return ok.error();
    }
    if (has(camera, "view")) {
      const Node view = Reader::child(camera, "view");
      if (!view.value.is_array() || view.value.size() != 2) {
        return r.expected(view, "[azimuth, elevation] in degrees");
      }
      Result<double> az = r.number(Reader::item(view, 0));
      Result<double> el = r.numberIn(Reader::item(view, 1), -90.0, 90.0);
      if (!az || !el) {
        return az ? el.error() : az.error();
      }
      scene.camera.azimuthDeg = *az;
      scene.camera.elevationDeg = *el;
    }
    if (has(camera, "projection")) {
      const Node node = Reader::child(camera, "projection");
      Result<std::string> s = r.string(node);
      if (!s || (*s != "perspective" && *s != "orthographic")) {
        return r.expected(node, "\"perspective\" or \"orthographic\"");
      }
      scene.camera.orthographic = *s == "orthographic";
    }
    if (has(camera, "margin")) {
      Result<double> v = r.numberIn(Reader::child(camera, "margin"), option::kMargin);
      if (!v) {
        return v.error();
      }
      scene.camera.margin = *v;
    }
    for (const auto& [key, field] :
         {std::pair<const char*, std::optional<Eigen::Vector3d>*>{"eye", &scene.camera.eye},
          {"target", &scene.camera.target},
          {"up", &scene.camera.up}}) {
      if (has(camera, key)) {
        Result<Eigen::Vector3d> v = r.vector3(Reader::child(camera, key));
        if (!v) {
          return v.error();
        }
        *field = *v;
      }
    }
    if ((scene.camera.target || scene.camera.up) && !scene.camera.eye) {
      return r.error(camera, "target and up go with eye (an explicit camera)");
    }
    if (scene.camera.eye) {
      const Eigen::Vector3d target = scene.camera.target.value_or(Eigen::Vector3d::Zero());
      const Eigen::Vector3d up = scene.camera.up.value_or(Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d look = target - *scene.camera.eye;
      if (look.norm() == 0.0) {
        return r.error(Reader::child(camera, "eye"), "the eye is at the target");
      }
      if (look.normalized().cross(up).norm() < 1e-6) {
        return r.error(camera, "up is along the line of sight");
      }
      if (has(camera, "view")) {
        return r.error(Reader::child(camera, "view"), "conflicts with eye: give one of them");
      }
    }
    if (has(camera, "fov")) {
      Result<double> v = r.numberIn(Reader::child(camera, "fov"), option::kFov);
      if (!v) {
        return v.error();
      }
      scene.camera.fovDeg = *v;
    }
  }
  if (has(top, "style")) {
    const Node style = Reader::child(top, "style");
    if (Result<bool> ok = r.keysOf(style, kStyleKeys); !ok) {
      return ok.error();
    }
    if (has(style, "theme")) {
      const Node node = Reader::child(style, "theme");
      Result<std::string> s = r.string(node);
      Result<Theme> theme = s ? parseTheme(*s) : Result<Theme>(Error{""});
      if (!theme) {
        return r.expected(node, "\"document\", \"dark\" or \"print\"");
      }
      scene.style.theme = *theme;
    }
    if (has(style, "line_width")) {
      Result<double> v = r.numberIn(Reader::child(style, "line_width"), option::kLineWidth);
      if (!v) {
        return v.error();
      }
      scene.style.lineWidth = *v;
    }
    if (has(style, "font_scale")) {
      Result<double> v = r.numberIn(Reader::child(style, "font_scale"), option::kFontScale);
      if (!v) {
        return v.error();
      }
      scene.style.fontScale = *v;
    }
  }
  if (has(top, "animation")) {
    const Node animation = Reader::child(top, "animation");
    if (Result<bool> ok = r.keysOf(animation, kAnimationKeys); !ok) {
      return ok.error();
    }
    const auto count = [&](const char* key, const NumericOption& option,
                           std::optional<int>& out) -> Result<bool> {
      if (has(animation, key)) {
        Result<int> v = r.integerIn(Reader::child(animation, key), option);
        if (!v) {
          return v.error();
        }
        out = *v;
      }
      return true;
    };
    for (const auto& [key, option, field] :
         {std::tuple<const char*, NumericOption, std::optional<int>*>{"frames", option::kFrames,
                                                                      &scene.animation.frames},
          {"hold_start", option::kHoldStart, &scene.animation.holdStart},
          {"hold_end", option::kHoldEnd, &scene.animation.holdEnd}}) {
      if (Result<bool> ok = count(key, option, *field); !ok) {
        return ok.error();
      }
    }
    if (has(animation, "fps")) {
      Result<double> v = r.numberIn(Reader::child(animation, "fps"), option::kFps);
      if (!v) {
        return v.error();
      }
      scene.animation.fps = *v;
    }
    if (has(animation, "easing")) {
      const Node node = Reader::child(animation, "easing");
      Result<std::string> s = r.string(node);
      Result<Easing> e = s ? parseEasing(*s) : Result<Easing>(Error{""});
      if (!e) {
        return r.expected(node, "\"linear\" or \"smooth\"");
      }
      scene.animation.easing = *e;
    }
    if (has(animation, "loop")) {
      Result<bool> b = r.boolean(Reader::child(animation, "loop"));
      if (!b) {
        return b.error();
      }
      scene.animation.loop = *b;
    }
    if (has(animation, "orbit")) {
      Result<double> v = r.numberIn(Reader::child(animation, "orbit"), option::kOrbit);
      if (!v) {
        return v.error();
      }
      scene.animation.orbitDeg = *v;
    }
  }
  return scene;
}

}  // namespace

Result<SceneFile> parseScene(std::string_view text, const std::string& name,
                             const std::string& folder, const std::string& confine) {
  if (text.size() > kMaxSceneFileBytes) {
    return Error{name + ": " + std::to_string(text.size()) +
                 " bytes, more than the scene file limit of " + std::to_string(kMaxSceneFileBytes)};
  }
  bool tooDeep = false;
  const json::parser_callback_t limitDepth = [&](int depth, json::parse_event_t, json&) {
    tooDeep = tooDeep || depth > kMaxSceneDepth;
    return !tooDeep;
  };
  json root;
  try {
    root = json::parse(text.begin(), text.end(), limitDepth);
  } catch (const json::parse_error& e) {
    if (tooDeep) {
      return Error{name + ": nested more than " + std::to_string(kMaxSceneDepth) +
                   " levels deep, the limit"};
    }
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
    return Error{name + ": line " + std::to_string(line) + ", column " + std::to_string(column) +
                 ": not valid JSON: " + what};
  } catch (const json::exception& e) {
    // A number beyond the range of double (found by fuzz/scene_fuzz), and the like.
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    what = bracket == std::string::npos ? what : what.substr(bracket + 2);
    return Error{name + ": not valid JSON: " + what};
  }
  if (tooDeep) {
    return Error{name + ": nested more than " + std::to_string(kMaxSceneDepth) +
                 " levels deep, the limit"};
  }
  return readScene(root, name, folder, confine);
}

Result<SceneFile> loadSceneFile(const std::string& path, const std::string& confine) {
  if (!confine.empty()) {
    if (Result<bool> inside = checkInside(path, confine); !inside) {
      return inside.error();
    }
  }
  if (Result<std::uintmax_t> size = checkInputFile(path, kMaxSceneFileBytes, "scene file"); !size) {
    return size.error();
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return Error{path + ": cannot open"};
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parseScene(text.str(), path, std::filesystem::path(path).parent_path().string(), confine);
}

namespace {

bool anyCameraKey(const SceneFile::Camera& c) {
  return c.azimuthDeg || c.elevationDeg || c.orthographic || c.margin || c.fovDeg || c.eye ||
         c.target || c.up;
}

}  // namespace

SceneFile panelScene(const SceneFile& scene, std::size_t index) {
  SceneFile panel = scene.panels.at(index);
  if (panel.rotations.empty()) {
    panel.rotations = scene.rotations;
  }
  if (!panel.vector) {
    panel.vector = scene.vector;
  }
  if (!panel.meshFile && !panel.showMesh) {
    panel.meshFile = scene.meshFile;
    panel.showMesh = scene.showMesh;
  }
  if (!panel.showLabels) {
    panel.showLabels = scene.showLabels;
  }
  if (!anyCameraKey(panel.camera)) {
    panel.camera = scene.camera;
  }
  if (!panel.style.theme) {
    panel.style.theme = scene.style.theme;
  }
  if (!panel.style.fontScale) {
    panel.style.fontScale = scene.style.fontScale;
  }
  if (!panel.style.lineWidth) {
    panel.style.lineWidth = scene.style.lineWidth;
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
    add("image", kImageKeys);
    add("camera", kCameraKeys);
    add("style", kStyleKeys);
    add("animation", kAnimationKeys);
    return out;
  }();
  return keys;
}

}  // namespace rotviz
