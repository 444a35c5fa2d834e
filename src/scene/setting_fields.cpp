#include "setting_fields.hpp"

#include <cstdio>
#include <type_traits>
#include <utility>

#include "rotviz/base/limits.hpp"
#include "rotviz/scene/setting_flags.hpp"
#include "rotviz/scene/settings_json.hpp"

namespace rotviz::scene_reader {
namespace {

using Image = Settings::Image;
using Camera = Settings::Camera;
using Style = Settings::Style;
using Animation = Settings::Animation;

// A row of one value: `read(r, node)` gives it (or the error), `write(json, value)` writes it
// after its key, and `parse(text)` gives it from the flag's text (none: no flag reads it).
template <typename Group, typename T, typename Read, typename Write>
Field<Group> valueField(
    std::string key, std::string flag, std::optional<T> Group::*member, Read read, Write write,
    std::type_identity_t<std::function<Result<T>(const std::string&)>> parse = {}) {
  std::function<Result<void>(const std::string&, Group&)> fromFlag;
  if (parse) {
    fromFlag = [member, parse](const std::string& text, Group& out) -> Result<void> {
      ROTVIZ_TRY_ASSIGN(T v, parse(text));
      out.*member = std::move(v);
      return {};
    };
  }
  return {key, std::move(flag),
          [member, read](const Reader& r, const Node& node, Group& out) -> Result<void> {
            ROTVIZ_TRY_ASSIGN(T v, read(r, node));
            out.*member = std::move(v);
            return {};
          },
          [key, member, write](JsonWriter& json, const Group& in) {
            if (const std::optional<T>& v = in.*member) {
              write(json.key(key), *v);
            }
          },
          fromFlag};
}

// A number within `option`'s range (a whole one for an int); its flag is the option's.
template <typename Group, typename T>
Field<Group> rangedField(std::string key, std::optional<T> Group::*member,
                         const NumericOption& option) {
  constexpr bool kWhole = std::is_same_v<T, int>;
  return valueField(
      std::move(key), std::string(option.flag), member,
      [&option](const Reader& r, const Node& node) -> Result<T> {
        if constexpr (kWhole) {
          return r.integerIn(node, option);
        } else {
          return r.numberIn(node, option);
        }
      },
      [](JsonWriter& json, T v) {
        if constexpr (kWhole) {
          json.integer(v);
        } else {
          json.number(v);
        }
      },
      [&option](const std::string& text) -> Result<T> {
        ROTVIZ_TRY_ASSIGN(double v, parseNumber(text));
        ROTVIZ_TRY_ASSIGN(double checked, checkRange(option, v));
        return static_cast<T>(checked);
      });
}

template <typename Group>
Field<Group> booleanField(std::string key, std::string flag, std::optional<bool> Group::*member) {
  return valueField(
      std::move(key), std::move(flag), member,
      [](const Reader& r, const Node& node) { return r.boolean(node); },
      [](JsonWriter& json, bool v) { json.boolean(v); });
}

template <typename Group>
Field<Group> vectorField(std::string key, std::string flag,
                         std::optional<Eigen::Vector3d> Group::*member) {
  return valueField(
      std::move(key), std::move(flag), member,
      [](const Reader& r, const Node& node) { return r.vector3(node); },
      [](JsonWriter& json, const Eigen::Vector3d& v) { json.vector(v); });
}

// One of the names `parse` takes (`expected` lists them) and `name` gives.
template <typename Group, typename T>
Field<Group> choiceField(std::string key, std::string flag, std::optional<T> Group::*member,
                         std::function<Result<T>(std::string_view)> parse,
                         std::function<std::string(const T&)> name, std::string expected) {
  return valueField(
      std::move(key), std::move(flag), member,
      [parse, expected = std::move(expected)](const Reader& r, const Node& node) -> Result<T> {
        Result<T> v =
            node.value.is_string() ? parse(node.value.get<std::string>()) : Result<T>(Error{""});
        if (!v) {
          return r.expected(node, expected);
        }
        return v;
      },
      [name](JsonWriter& json, const T& v) { json.string(name(v)); },
      [parse](const std::string& text) { return parse(text); });
}

// How a length is kept: in units of which an inch holds `perInch`, written with `unit`; zero
// allowed where `zero`; at most `high` of those units, as `range` says.
struct LengthIn {
  double perInch;
  std::string unit;
  bool zero;
  double high;
  std::string range;
};

// A length ("3.3in").
template <typename Group>
Field<Group> lengthField(std::string key, std::string flag, std::optional<double> Group::*member,
                         const LengthIn& in) {
  return valueField(
      std::move(key), std::move(flag), member,
      [in](const Reader& r, const Node& node) -> Result<double> {
        ROTVIZ_TRY_ASSIGN(double inches, length(r, node, in.zero));
        if (inches * in.perInch > in.high) {
          return r.expected(node, in.range);
        }
        return inches * in.perInch;
      },
      [unit = in.unit](JsonWriter& json, double v) { json.string(Reader::text(v) + unit); },
      [in](const std::string& text) -> Result<double> {
        Result<double> inches = parseLength(text, in.zero);
        if (!inches || *inches * in.perInch > in.high) {
          return Error{text + ": " + (inches ? "expected " + in.range : inches.error().message())};
        }
        return *inches * in.perInch;
      });
}

Result<std::string> parseCompression(std::string_view text) {
  if (text == "fast" || text == "default" || text == "small") {
    return std::string(text);
  }
  return Error{"expected fast, default or small, got " + rotviz::quoted(text)};
}

// "size": "WxH" or [W, H], in pixels.
Field<Image> sizeField() {
  const auto read = [](const Reader& r, const Node& size, Image& out) -> Result<void> {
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
    return {};
  };
  const auto write = [](JsonWriter& json, const Image& in) {
    if (in.width && in.height) {
      json.key("size").string(std::to_string(*in.width) + "x" + std::to_string(*in.height));
    }
  };
  return {"size", "--size", read, write, {}};  // --size: the command line's own
}

// "background": a colour, or "transparent"; written as [r, g, b, a].
Field<Image> backgroundField() {
  return valueField(
      "background", "--background", &Image::background,
      [](const Reader& r, const Node& node) { return colour(r, node, true); },
      [](JsonWriter& json, const Color& c) {
        json.vector(Eigen::Vector4d(double(c.r), double(c.g), double(c.b), double(c.a)));
      },
      [](const std::string& text) { return parseBackground(text); });
}

// "view": [azimuth, elevation] in degrees.
Field<Camera> viewField() {
  const auto read = [](const Reader& r, const Node& view, Camera& out) -> Result<void> {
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
    return {};
  };
  const auto write = [](JsonWriter& json, const Camera& in) {
    if (in.azimuthDeg && in.elevationDeg) {
      json.key("view").vector(Eigen::Vector2d(*in.azimuthDeg, *in.elevationDeg));
    }
  };
  // "AZ,EL". Where the eye is, as a whole: overlay drops a scene's explicit eye under it.
  const auto parse = [](const std::string& text, Camera& out) -> Result<void> {
    ROTVIZ_TRY_ASSIGN(Eigen::Vector2d view, parseView(text));
    out.azimuthDeg = view.x();
    out.elevationDeg = view.y();
    return {};
  };
  return {"view", "--view", read, write, parse};
}

// "projection": "perspective" or "orthographic".
Field<Camera> projectionField() {
  const auto read = [](const Reader& r, const Node& node, Camera& out) -> Result<void> {
    Result<std::string> s = r.string(node);
    if (!s || (*s != "perspective" && *s != "orthographic")) {
      return r.expected(node, "\"perspective\" or \"orthographic\"");
    }
    out.orthographic = *s == "orthographic";
    return {};
  };
  const auto write = [](JsonWriter& json, const Camera& in) {
    if (in.orthographic) {
      json.key("projection").string(*in.orthographic ? "orthographic" : "perspective");
    }
  };
  // --ortho, a switch.
  const auto parse = [](const std::string& /*text*/, Camera& out) -> Result<void> {
    out.orthographic = true;
    return {};
  };
  return {"projection", "--ortho", read, write, parse};
}

// "font_size": a length, kept in TeX points, within 1pt..500pt.
Field<Style> fontSizeField() {
  static const std::string kRange = "a font size of 1pt to 500pt";
  const auto inRange = [](double pt) {
    return pt >= option::kMinFontSizePt && pt <= option::kMaxFontSizePt;
  };
  const auto read = [inRange](const Reader& r, const Node& node, Style& out) -> Result<void> {
    ROTVIZ_TRY(length(r, node));
    const double pt = *parseLengthPoints(node.value.get<std::string>());
    if (!inRange(pt)) {
      return r.expected(node, kRange);
    }
    out.fontSizePt = pt;
    return {};
  };
  const auto parse = [inRange](const std::string& text, Style& out) -> Result<void> {
    Result<double> pt = parseLengthPoints(text);
    if (!pt || !inRange(*pt)) {
      return Error{text + ": " + (pt ? "expected " + kRange : pt.error().message())};
    }
    out.fontSizePt = *pt;
    return {};
  };
  const auto write = [](JsonWriter& json, const Style& in) {
    if (in.fontSizePt) {
      json.key("font_size").string(Reader::text(*in.fontSizePt) + "pt");
    }
  };
  return {"font_size", "--font-size", read, write, parse};
}

// A size given as a length needs its width; pixels and a length are one or the other.
Result<void> checkImage(const Reader& r, const Node& image, const Image& out) {
  if (out.widthInches && out.width) {
    return r.expected(Reader::child(image, "width"),
                      "either \"size\" (pixels) or \"width\" (a length), not both");
  }
  if (out.heightInches && !out.widthInches) {
    return r.expected(Reader::child(image, "height"), "a \"width\" beside it");
  }
  return {};
}

// An eye with its target and up, or a view: one of them, and an eye that sees.
Result<void> checkCamera(const Reader& r, const Node& camera, const Camera& out) {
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
    if (out.azimuthDeg) {
      return r.error(Reader::child(camera, "view"), "conflicts with eye: give one of them");
    }
  }
  return {};
}

template <typename Group>
void writeFields(JsonWriter& json, const GroupFields<Group>& group, const Group& in) {
  json.key(group.name).beginObject();
  for (const Field<Group>& field : group.fields) {
    field.write(json, in);
  }
  json.endObject();
}

std::string same(const std::string& text) {
  return text;
}

}  // namespace

const GroupFields<Image>& imageFields() {
  // The size in inches (length() bounds it already); the crop's margin in big points.
  static const LengthIn kInches{1.0, "in", false, option::kMaxLengthInches,
                                "a length of at most 200in"};
  static const LengthIn kBigPoints{72.0, "bp", true, option::kMaxCropMarginBp,
                                   "a margin of at most 10in"};
  static const GroupFields<Image> group{
      "image",
      {sizeField(), lengthField<Image>("width", "--width", &Image::widthInches, kInches),
       lengthField<Image>("height", "--height", &Image::heightInches, kInches),
       rangedField<Image, double>("dpi", &Image::dpi, option::kDpi),
       rangedField<Image, int>("samples", &Image::samples, option::kSamples), backgroundField(),
       choiceField<Image, std::string>("compression", "--compression", &Image::compression,
                                       parseCompression, same,
                                       "\"fast\", \"default\" or \"small\""),
       booleanField<Image>("crop", "--crop", &Image::crop),
       lengthField<Image>("margin", "--margin", &Image::cropMarginPt, kBigPoints)},
      checkImage};
  return group;
}

const GroupFields<Camera>& cameraFields() {
  static const GroupFields<Camera> group{
      "camera",
      {viewField(), vectorField<Camera>("eye", "", &Camera::eye),
       vectorField<Camera>("target", "", &Camera::target),
       vectorField<Camera>("up", "", &Camera::up), projectionField(),
       rangedField<Camera, double>("margin", &Camera::margin, option::kMargin),
       rangedField<Camera, double>("fov", &Camera::fovDeg, option::kFov)},
      checkCamera};
  return group;
}

const GroupFields<Style>& styleFields() {
  static const GroupFields<Style> group{
      "style",
      {choiceField<Style, Theme>("theme", "--theme", &Style::theme, parseTheme, themeName,
                                 "\"document\", \"dark\" or \"print\""),
       rangedField<Style, double>("font_scale", &Style::fontScale, option::kFontScale),
       fontSizeField(),
       rangedField<Style, double>("line_width", &Style::lineWidth, option::kLineWidth),
       booleanField<Style>("casing", "", &Style::casing)},
      {}};
  return group;
}

const GroupFields<Animation>& animationFields() {
  static const GroupFields<Animation> group{
      "animation",
      {rangedField<Animation, int>("frames", &Animation::frames, option::kFrames),
       rangedField<Animation, double>("fps", &Animation::fps, option::kFps),
       rangedField<Animation, int>("hold_start", &Animation::holdStart, option::kHoldStart),
       rangedField<Animation, int>("hold_end", &Animation::holdEnd, option::kHoldEnd),
       choiceField<Animation, Easing>(
           "easing", "--easing", &Animation::easing,
           [](std::string_view text) { return parseEasing(std::string(text)); },
           [](const Easing& e) { return std::string(e == Easing::Smooth ? "smooth" : "linear"); },
           "\"linear\" or \"smooth\""),
       booleanField<Animation>("loop", "--loop", &Animation::loop),
       rangedField<Animation, double>("orbit", &Animation::orbitDeg, option::kOrbit)},
      {}};
  return group;
}

const GroupFields<Settings>& bodyFields() {
  static const GroupFields<Settings> group{
      "mesh",
      {choiceField<Settings, MeshFit>(
           "fit", "--mesh-fit", &Settings::meshFit, parseMeshFit,
           [](const MeshFit& fit) { return std::string(meshFitName(fit)); },
           "\"uniform\", \"stretch\" or \"none\""),
       choiceField<Settings, char>(
           "up", "--mesh-up", &Settings::meshUp, parseUpAxis,
           [](const char& up) { return std::string(1, up); }, "\"x\", \"y\" or \"z\""),
       rangedField<Settings, double>("scale", &Settings::meshScale, option::kMeshScale)},
      {}};
  return group;
}

const std::vector<std::string>& meshKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out = {"file"};
    for (const std::string& key : bodyFields().keys()) {
      out.push_back(key);
    }
    return out;
  }();
  return keys;
}

}  // namespace rotviz::scene_reader

namespace rotviz {

using scene_reader::writeFields;

namespace {

// The row of `group` that reads `flag`, run on `text`.
template <typename Group>
std::optional<Result<void>> readFlagOf(const scene_reader::GroupFields<Group>& group,
                                       std::string_view flag, const std::string& text,
                                       Group& into) {
  for (const scene_reader::Field<Group>& field : group.fields) {
    if (field.parse && field.flag == flag) {
      return field.parse(text, into);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Result<void>> readSettingFlag(std::string_view flag, const std::string& text,
                                            Settings& into) {
  if (auto read = readFlagOf(scene_reader::imageFields(), flag, text, into.image)) {
    return read;
  }
  if (auto read = readFlagOf(scene_reader::cameraFields(), flag, text, into.camera)) {
    return read;
  }
  if (auto read = readFlagOf(scene_reader::styleFields(), flag, text, into.style)) {
    return read;
  }
  if (auto read = readFlagOf(scene_reader::bodyFields(), flag, text, into)) {
    return read;
  }
  return readFlagOf(scene_reader::animationFields(), flag, text, into.animation);
}

void writeGroup(JsonWriter& json, const Settings::Image& image) {
  writeFields(json, scene_reader::imageFields(), image);
}
void writeGroup(JsonWriter& json, const Settings::Camera& camera) {
  writeFields(json, scene_reader::cameraFields(), camera);
}
void writeGroup(JsonWriter& json, const Settings::Style& style) {
  writeFields(json, scene_reader::styleFields(), style);
}
void writeGroup(JsonWriter& json, const Settings::Animation& animation) {
  writeFields(json, scene_reader::animationFields(), animation);
}

}  // namespace rotviz
