#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "rotviz/scene/values.hpp"
#include "scene_reader.hpp"
#include "setting_fields.hpp"

namespace rotviz::scene_reader {
namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    out += (out.empty() ? "" : ", ") + w;
  }
  return out;
}

}  // namespace

Result<double> length(const Reader& r, const Node& node, bool zero) {
  if (!node.value.is_string()) {
    return r.expected(node, "a length with its unit, such as \"3.3in\", \"85mm\" or \"9pt\"");
  }
  Result<double> inches = parseLength(node.value.get<std::string>(), zero);
  if (!inches) {
    const std::string message = inches.error().message();
    return r.expected(node, message.rfind("expected ", 0) == 0 ? message.substr(9) : message);
  }
  return inches;
}

Result<Color> colour(const Reader& r, const Node& node, bool transparent) {
  if (node.value.is_array() && (node.value.size() == 3 || node.value.size() == 4)) {
    float channels[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    for (std::size_t i = 0; i < node.value.size(); ++i) {
      ROTVIZ_TRY_ASSIGN(double v, r.numberIn(Reader::item(node, i), 0.0, 1.0));
      channels[i] = static_cast<float>(v);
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

Result<RotationSpec> rotationSpec(const Reader& r, const Node& node) {
  if (node.value.is_string()) {
    Result<RotationSpec> spec = parseRotationSpec(node.value.get<std::string>(), node.path);
    if (!spec) {
      return Error{r.name() + ": " + spec.error().message()};
    }
    return spec;
  }
  ROTVIZ_TRY(r.keysOf(node, kRotationKeys));
  std::vector<SpecField> fields;
  for (const auto& [key, value] : node.value.items()) {
    const Node field = Reader::child(node, key);
    const std::string label = r.name() + ": " + field.path;
    std::string text;
    if (key == "improper") {
      ROTVIZ_TRY_ASSIGN(bool b, r.boolean(field));
      if (b) {
        fields.push_back(SpecField{"improper", "", label});
      }
      continue;
    }
    if (key == "angle") {
      if (value.is_number()) {
        ROTVIZ_TRY_ASSIGN(double v, r.number(field));
        text = Reader::text(v);  // degrees, as on the command line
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
      ROTVIZ_TRY_ASSIGN(std::string t, r.numbersText(field, count));
      text = t;
    }
    fields.push_back(SpecField{key == "half_turn_axis" ? "half-turn-axis" : key, text, label});
  }
  Result<RotationSpec> spec = specFromFields(fields, r.name() + ": " + node.path);
  return spec;
}

namespace {

// "T" (all of T: no factors), or a product of factors "T2 T1", "T_2T_1", "T3": the factors'
// numbers as written (1..kMaxProductFactor); nullopt for anything else.
constexpr int kMaxProductFactor = 1000;
std::optional<std::vector<int>> parseProduct(const std::string& text) {
  if (text == "T") {
    return std::vector<int>{};
  }
  std::vector<int> factors;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    if (text[i] != 'T') {
      return std::nullopt;
    }
    ++i;
    if (i < text.size() && text[i] == '_') {
      ++i;
    }
    int k = 0;
    const std::size_t digits = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9' && k <= kMaxProductFactor) {
      k = 10 * k + (text[i] - '0');
      ++i;
    }
    if (i == digits || k < 1 || k > kMaxProductFactor) {
      return std::nullopt;
    }
    factors.push_back(k);
  }
  if (factors.empty()) {
    return std::nullopt;
  }
  return factors;
}

}  // namespace

namespace {

// A mesh file's name, taken from `folder`.
Result<std::string> meshPath(const Reader& r, const Node& node, const std::string& folder) {
  Result<std::string> text = r.string(node);
  if (!text || text->empty()) {
    return r.expected(node, "a mesh file name");
  }
  return r.file(node, folder);
}

// A string read by `parse`, or the error that names the node and what it expected.
template <typename T>
Result<T> parsedString(const Reader& r, const Node& node, Result<T> (*parse)(std::string_view),
                       const char* expectation) {
  Result<std::string> text = r.string(node);
  Result<T> value = text ? parse(*text) : Result<T>(text.error());
  if (!value) {
    return r.expected(node, expectation);
  }
  return value;
}

// An up axis: "x", "y" or "z".
Result<char> upAxis(const Reader& r, const Node& node) {
  return parsedString(r, node, parseUpAxis, "\"x\", \"y\" or \"z\"");
}

// How a mesh is fitted: "uniform", "stretch" or "none".
Result<MeshFit> meshFit(const Reader& r, const Node& node) {
  return parsedString(r, node, parseMeshFit, "\"uniform\", \"stretch\" or \"none\"");
}

}  // namespace

Result<void> bodyMesh(const Reader& r, const Node& mesh, const std::string& folder,
                      SceneFile& scene) {
  const auto has = [](const Node& node, const char* key) { return node.value.contains(key); };
  if (mesh.value.is_boolean() && !mesh.value.get<bool>()) {
    scene.showMesh = false;
  } else if (mesh.value.is_string() && !mesh.value.get<std::string>().empty()) {
    ROTVIZ_TRY_ASSIGN(std::string path, r.file(mesh, folder));
    scene.meshFile = path;
    scene.showMesh = true;  // over a top level's false
  } else if (mesh.value.is_object()) {
    // {"file", "fit", "up", "scale"}: the body (the wedge without a file) and how it is fitted.
    ROTVIZ_TRY(r.keysOf(mesh, meshKeys()));
    scene.meshFile = std::string();  // the wedge, whatever the top level's body is
    scene.showMesh = true;
    if (has(mesh, "file")) {
      ROTVIZ_TRY_ASSIGN(std::string path, meshPath(r, Reader::child(mesh, "file"), folder));
      scene.meshFile = path;
    }
    for (const Field<Settings>& field : bodyFields().fields) {
      if (has(mesh, field.key.c_str())) {
        ROTVIZ_TRY(field.read(r, Reader::child(mesh, field.key), scene));
      }
    }
  } else {
    return r.expected(mesh,
                      "a mesh file name, false for no body, or an object of the body's "
                      "keys (file, fit, up, scale)");
  }
  return {};
}

namespace {

// The kinds of object, in the order of SceneObject::Shape, with their keys besides type, color
// and transform.
struct ObjectKind {
  const char* name;
  std::vector<std::string> keys;
};
const std::vector<ObjectKind>& objectKinds() {
  static const std::vector<ObjectKind> kinds = {
      {"vector", {"from", "to", "label", "tex", "line_width"}},
      {"point", {"at", "size", "label", "tex"}},
      {"label", {"at", "label", "tex"}},
      {"disc", {"at", "normal", "size"}},
      {"arc", {"at", "normal", "start", "angle", "label", "tex", "line_width"}},
      {"triad", {"at", "size", "label", "tex", "line_width"}},
      {"mesh", {"file", "opacity", "fit", "scale", "up", "rotate", "translate"}},
  };
  return kinds;
}

// The shape of the kind at `index` of SceneObject::Shape, with its defaults.
template <std::size_t... I>
SceneObject::Shape shapeAt(std::size_t index, std::index_sequence<I...> /*kinds*/) {
  SceneObject::Shape shape;
  ((index == I ? (shape = std::variant_alternative_t<I, SceneObject::Shape>{}, 0) : 0), ...);
  return shape;
}

// An angle: a number of degrees or a string such as "0.5rad".
Result<double> angleOf(const Reader& r, const Node& field) {
  if (field.value.is_number()) {
    ROTVIZ_TRY_ASSIGN(double v, r.number(field));
    return v * std::numbers::pi / 180.0;
  }
  Result<std::string> t = r.string(field);
  Result<double> a = t ? parseAngleRad(*t) : Result<double>(Error{""});
  if (!a) {
    return r.expected(field, "an angle: a number of degrees or a string such as \"0.5rad\"");
  }
  return *a;
}

// A mesh object's key into `mesh`.
Result<void> readMeshKey(const Reader& r, const Node& field, const std::string& key,
                         const std::string& folder, SceneObject::Mesh& mesh) {
  if (key == "file") {
    ROTVIZ_TRY_ASSIGN(std::string path, meshPath(r, field, folder));
    mesh.file = path;  // read when the scene is resolved (a MeshStore)
    mesh.fileKey = field.path;
  } else if (key == "opacity") {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(field, 0.0, 1.0));
    mesh.opacity = v;
  } else if (key == "scale") {
    ROTVIZ_TRY_ASSIGN(double v, r.numberIn(field, option::kMeshScale));
    mesh.scale = v;
  } else if (key == "fit") {
    ROTVIZ_TRY_ASSIGN(MeshFit fit, meshFit(r, field));
    mesh.fit = fit;
  } else if (key == "up") {
    ROTVIZ_TRY_ASSIGN(char up, upAxis(r, field));
    mesh.up = up;
  } else if (key == "translate") {
    ROTVIZ_TRY_ASSIGN(Eigen::Vector3d v, r.vector3(field));
    mesh.translate = v;
  } else if (key == "rotate") {
    // Any rotation a scene's "rotation" takes, one of them (proper or improper).
    ROTVIZ_TRY_ASSIGN(RotationSpec spec, rotationSpec(r, field));
    Result<Composition> turned = resolveComposition({spec});
    if (!turned) {
      return r.error(field, turned.error().message());
    }
    mesh.rotate = turned->result.matrix();
  }
  return {};
}

// What an object's keys must say together: a vector's length, a label's text, a mesh's file;
// a TeX without a label's markup is the label where the markup can draw it.
Result<SceneObject> checkObject(const Reader& r, const Node& node, SceneObject object) {
  if (const auto* v = std::get_if<SceneObject::Vector>(&object.shape);
      v != nullptr && (v->to - v->from).norm() == 0.0) {
    return r.error(node, "a vector needs \"to\" away from \"from\"");
  }
  Result<void> ok = std::visit(
      [&](auto& k) -> Result<void> {
        if constexpr (std::is_base_of_v<SceneObject::Lettered, std::decay_t<decltype(k)>>) {
          if (!k.tex.empty() && k.label.empty()) {
            // The image draws the TeX itself where the markup can.
            if (Result<Markup> markup = parseMarkup(k.tex); !markup) {
              return r.error(Reader::child(node, "tex"),
                             markup.error().message() +
                                 " in the image's labels: give the image's text as \"label\" "
                                 "beside it");
            }
            k.label = k.tex;
          }
        }
        return {};
      },
      object.shape);
  ROTVIZ_TRY(ok);
  if (const auto* l = std::get_if<SceneObject::Label>(&object.shape);
      l != nullptr && l->label.empty()) {
    return r.error(node, "a label needs \"label\": its text");
  }
  if (const auto* m = std::get_if<SceneObject::Mesh>(&object.shape);
      m != nullptr && m->file.empty()) {
    return r.error(node, "a mesh needs \"file\"");
  }
  return object;
}

// Key `key` of the object (one its kind takes) into `k`, its shape.
template <typename K>
Result<void> readShapeKey(const Reader& r, const Node& field, const std::string& key,
                          const std::string& folder, K& k) {
  const auto vector = [&](Eigen::Vector3d& into) -> Result<void> {
    ROTVIZ_TRY_ASSIGN(Eigen::Vector3d v, r.vector3(field));
    if (key == "normal" && v.norm() == 0.0) {
      return r.error(field, "the zero vector has no direction");
    }
    into = v;
    return {};
  };
  if constexpr (requires { k.from; }) {
    if (key == "from" || key == "to") {
      return vector(key == "from" ? k.from : k.to);
    }
  }
  if constexpr (requires { k.at; }) {
    if (key == "at") {
      return vector(k.at);
    }
  }
  if constexpr (requires { k.normal; }) {
    if (key == "normal") {
      return vector(k.normal);
    }
  }
  if constexpr (requires { k.start; }) {
    if (key == "start") {
      return vector(k.start);
    }
    if (key == "angle") {
      ROTVIZ_TRY_ASSIGN(double v, angleOf(r, field));
      k.angleRad = v;
      return {};
    }
  }
  if constexpr (requires { k.size; }) {
    if (key == "size") {
      ROTVIZ_TRY_ASSIGN(double v, r.numberIn(field, 1e-6, 1e6));
      k.size = v;
      return {};
    }
  }
  if constexpr (std::is_base_of_v<SceneObject::Lettered, K>) {
    if (key == "label" || key == "tex") {
      ROTVIZ_TRY_ASSIGN(std::string t, r.labelText(field, key == "tex"));
      (key == "tex" ? k.tex : k.label) = t;
      return {};
    }
  }
  if constexpr (std::is_base_of_v<SceneObject::Stroked, K>) {
    if (key == "line_width") {
      ROTVIZ_TRY_ASSIGN(double v, r.numberIn(field, 0.1, 10.0));
      k.lineWidth = v;
      return {};
    }
  }
  if constexpr (std::is_same_v<K, SceneObject::Mesh>) {
    return readMeshKey(r, field, key, folder, k);
  }
  return {};
}

}  // namespace

Result<SceneObject> sceneObject(const Reader& r, const Node& node, const std::string& folder) {
  ROTVIZ_TRY(r.keysOf(node, kObjectKeys));
  if (!node.value.contains("type")) {
    return r.error(node, "needs a \"type\": vector, point, label, disc, arc, triad or mesh");
  }
  const Node typeNode = Reader::child(node, "type");
  Result<std::string> type = r.string(typeNode);
  const std::vector<ObjectKind>& kinds = objectKinds();
  const auto kind = std::find_if(kinds.begin(), kinds.end(),
                                 [&](const ObjectKind& k) { return type && *type == k.name; });
  if (kind == kinds.end()) {
    return r.expected(typeNode, "vector, point, label, disc, arc, triad or mesh");
  }
  SceneObject object;
  object.shape = shapeAt(static_cast<std::size_t>(kind - kinds.begin()),
                         std::make_index_sequence<std::variant_size_v<SceneObject::Shape>>());
  for (const auto& [key, value] : node.value.items()) {
    const Node field = Reader::child(node, key);
    if (key == "type") {
      continue;
    }
    if (key == "color") {
      ROTVIZ_TRY_ASSIGN(Color c, colour(r, field, false));
      object.color = c;
    } else if (key == "transform") {
      Result<std::string> t = r.string(field);
      std::optional<std::vector<int>> factors;
      if (t && *t != "none") {
        factors = parseProduct(*t);
      }
      if (!t || (*t != "none" && !factors)) {
        return r.expected(field,
                          "\"none\", \"T\" (drawn as the scene's rotation carries it) or a "
                          "product of its factors (\"T1\", \"T2 T1\")");
      }
      object.transformed = factors.has_value();
      object.factors = factors.value_or(std::vector<int>{});
      object.transformKey = field.path;
    } else if (std::find(kind->keys.begin(), kind->keys.end(), key) == kind->keys.end()) {
      return r.error(field, std::string("not a key of a ") + kind->name + " (it takes " +
                                joined(kind->keys) + ", color, transform)");
    } else {
      const std::string& name = key;  // a lambda in clang 15 cannot capture a binding
      ROTVIZ_TRY(std::visit([&](auto& k) { return readShapeKey(r, field, name, folder, k); },
                            object.shape));
    }
  }
  return checkObject(r, node, std::move(object));
}

}  // namespace rotviz::scene_reader

namespace rotviz {

const std::vector<std::string>& objectTypes() {
  static const std::vector<std::string> types = [] {
    std::vector<std::string> out;
    for (const scene_reader::ObjectKind& kind : scene_reader::objectKinds()) {
      out.emplace_back(kind.name);
    }
    return out;
  }();
  return types;
}

}  // namespace rotviz
