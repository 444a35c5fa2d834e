// The scene reader's parts shared by its units (private to rotviz::scene): a JSON value with its
// path, the Reader that turns values into typed ones with messages naming the file and the path,
// the keys of each object of the format, and the readers of colours, rotations and objects.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rotviz/scene/markup.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/scene_file.hpp"
#include "rotviz/scene/tex_subset.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::scene_reader {

using nlohmann::json;

// A JSON value with its path ("camera.view", "rotation[1].axis") for messages.
struct Node {
  const json& value;
  std::string path;
};

// A value as a message quotes it: JSON text, a short excerpt.
inline std::string describe(const json& value) {
  return excerpt(value.dump());
}

class Reader {
 public:
  Reader(std::string name, std::string confine, bool rawTex = false)
      : name_(std::move(name)), confine_(std::move(confine)), rawTex_(rawTex) {}

  // The file a scene names at `node`: relative to the scene's folder, and inside the folder
  // the scene is confined to, if any.
  [[nodiscard]] Result<std::string> file(const Node& node, const std::string& folder) const {
    const std::filesystem::path file = node.value.get<std::string>();
    const std::string path =
        file.is_absolute() || folder.empty() ? file.string() : (folder / file).string();
    if (!confine_.empty()) {
      if (Result<void> inside = checkInside(path, confine_); !inside) {
        return error(node, inside.error().message());
      }
    }
    return path;
  }

  [[nodiscard]] Error error(const Node& node, const std::string& what) const {
    // The scene as a whole is named so in the line, and has no key.
    return errorAt(name_, node.path, node.path.empty() ? "the scene: " + what : what);
  }
  [[nodiscard]] Error expected(const Node& node, const std::string& what) const {
    return error(node, "expected " + what + ", got " + describe(node.value));
  }

  // Every key of the object must be one of `keys`.
  [[nodiscard]] Result<void> keysOf(const Node& node, const std::vector<std::string>& keys) const {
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
    return {};
  }

  [[nodiscard]] static Node child(const Node& node, const std::string& key) {
    return Node{node.value.at(key), node.path.empty() ? key : node.path + "." + key};
  }
  [[nodiscard]] static Node item(const Node& node, std::size_t index) {
    return Node{node.value.at(index), node.path + "[" + std::to_string(index) + "]"};
  }

  // A label's or a title's text: a string of at most kMaxLabelLength characters, in the labels'
  // markup unless `tex` (TeX for --latex: in the subset of tex_subset.hpp, or with raw TeX
  // trusted, anything whose braces match).
  [[nodiscard]] Result<std::string> labelText(const Node& node, bool tex = false) const {
    if (!node.value.is_string() || node.value.get<std::string>().empty()) {
      return expected(node, tex ? "the label's TeX, a string" : "the label's text, a string");
    }
    const std::string text = node.value.get<std::string>();
    if (characterCount(text) > kMaxLabelLength) {
      return error(node,
                   "longer than the limit of " + std::to_string(kMaxLabelLength) + " characters");
    }
    if (const std::optional<std::string> control = controlCharacter(text)) {
      return error(node, "holds the control character " + *control +
                             ", which neither a figure nor a document can carry");
    }
    if (tex && !rawTex_) {
      if (Result<void> ok = checkTexSubset(text); !ok) {
        return error(node, ok.error().message());
      }
    } else if (tex) {
      long depth = 0;
      for (std::size_t i = 0; i < text.size() && depth >= 0; ++i) {
        depth += text[i] == '{' ? 1 : text[i] == '}' ? -1 : 0;
        i += text[i] == '\\' ? 1 : 0;
      }
      if (depth != 0) {
        return error(node, "its braces do not match");
      }
    } else if (Result<Markup> markup = parseMarkup(text); !markup) {
      return error(node, markup.error().message());
    }
    return text;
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
      return error(node, v.error().message());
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
  bool rawTex_ = false;
};

inline const std::vector<std::string> kTopKeys = {
    "rotation", "vector", "mesh",      "labels", "figure", "objects", "image",
    "camera",   "style",  "animation", "panels", "layout", "title"};
// A panel takes what a figure takes, but the image, the animation and panels of its own.
inline const std::vector<std::string> kPanelKeys = {
    "rotation", "vector", "mesh", "labels", "figure", "objects", "camera", "style", "title"};
inline const std::vector<std::string> kLayoutKeys = {"columns", "spacing"};
inline const std::vector<std::string> kFigureKeys = {"steps"};
inline const std::vector<std::string> kLabelKeys = {
    "v_i", "v_f", "axis", "angle", "angle_format", "angle_decimals", "axes"};
inline const std::vector<std::string> kObjectKeys = {
    "type",  "from",       "to",    "at",     "normal",    "start", "angle",
    "size",  "color",      "label", "tex",    "transform", "file",  "opacity",
    "scale", "line_width", "up",    "rotate", "translate", "fit"};
inline const std::vector<std::string> kRotationKeys = {
    "axis", "angle",          "sigma",  "improper", "from",
    "to",   "half_turn_axis", "matrix", "quat",     "euler"};
// A colour: a name, "#RRGGBB[AA]", or [r, g, b(, a)] in 0..1 (what --print-scene writes,
// exactly); "transparent" too where `transparent` allows it.
Result<Color> colour(const Reader& r, const Node& node, bool transparent);
// A length string ("3.3in", "9pt"), in inches.
Result<double> length(const Reader& r, const Node& node, bool zero = false);
// A rotation: an object of spec keys, or a spec string.
Result<RotationSpec> rotationSpec(const Reader& r, const Node& node);
// The top level's or a panel's "mesh": a file, false, or {file, fit, up, scale}, into `scene`.
Result<void> bodyMesh(const Reader& r, const Node& mesh, const std::string& folder,
                      SceneFile& scene);
// An object of "objects"; files it names are taken from `folder`.
Result<SceneObject> sceneObject(const Reader& r, const Node& node, const std::string& folder);

}  // namespace rotviz::scene_reader
