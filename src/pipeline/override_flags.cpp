#include "rotviz/pipeline/override_flags.hpp"

#include <algorithm>

#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/render/layout.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/setting_flags.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

// `into` set from `parsed`, or the error.
template <typename T, typename U>
Result<void> setFrom(std::optional<T>& into, const Result<U>& parsed) {
  if (!parsed) {
    return parsed.error();
  }
  into = static_cast<T>(*parsed);
  return {};
}

// A switch: the override `Member` set to `Value`, whatever the text.
template <auto Member, bool Value>
Result<void> setSwitch(Overrides& out, const std::string& /*text*/) {
  out.*Member = Value;
  return {};
}

std::vector<OverrideFlag> makeFlags() {
  using O = Overrides;
  using S = const std::string&;
  return {
      {"--width", "LEN",
       "the width in a document's units instead of --size: 3.3in, 8.5cm, 85mm, 240pt; the pixels "
       "are this at --dpi, and the labels 9pt unless --font-size",
       nullptr},
      {"--height", "LEN",
       "the height with --width (default: the figure's, as high as it needs to fill the width; an "
       "animation's: the width's share of the default size)",
       nullptr},
      {"--dpi", "N", flagHelp(option::kDpi), nullptr},
      {"--font-size", "LEN",
       "the labels' size in a document's units, such as 9pt, at --dpi (default with --width 9pt, "
       "else a share of the height)",
       nullptr},
      {"--margin", "LEN", "round the cropped page, a length such as 4pt, 2mm or 0pt (default 4bp)",
       nullptr},
      {"--samples", "N", flagHelp(option::kSamples), nullptr},
      {"--background", "COLOUR",
       "the theme's (white by default), transparent, a colour name or #RRGGBB", nullptr},
      {"--theme", "THEME", "colours: document (default, on white), dark, print (greyscale-safe)",
       nullptr},
      {"--view", "AZ,EL", "camera azimuth,elevation in degrees (default -120,25)", nullptr},
      {"--ortho", nullptr, "orthographic projection (default perspective)", nullptr},
      {"--mesh", "FILE",
       "the body to draw before and after (any format assimp reads; default the wedge)",
       [](O& o, S t) -> Result<void> {
         o.meshFile = t;
         return {};
       }},
      {"--no-mesh", nullptr, "draw no body", &setSwitch<&Overrides::showMesh, false>},
      {"--mesh-fit", "FIT",
       "how the body is fitted: uniform (default: its box evenly onto the unit cube, turned onto "
       "v_i), stretch (each side onto the cube's) or none (as the file has it, times "
       "--mesh-scale)",
       nullptr},
      {"--mesh-up", "AXIS",
       "the mesh file's up axis, turned to +z: x, y or z (default the format's: y for glTF and "
       "COLLADA, z for the others)",
       nullptr},
      {"--mesh-scale", "F", flagHelp(option::kMeshScale), nullptr},
      {"--no-labels", nullptr,
       "draw none of the built-in labels (a scene's own labels stay); their places are kept and "
       "the manifest reports them",
       &setSwitch<&Overrides::showLabels, false>},
      {"--steps", "MODE",
       "how a composition is drawn: factors (step by step: v_i, T1 v_i, ..., each factor's arc "
       "and angle), net (the product's axis and angle), both, or auto (default: both for two "
       "factors, factors for more)",
       [](O& o, S t) { return setFrom(o.steps, parseSteps(t)); }},
      {"--vector", "X,Y,Z",
       "the vector drawn as v_i when the rotation is not given by --from/--to (default "
       "(1,-1,1)/sqrt(3), or one perpendicular to the axis when that lies near it)",
       [](O& o, S t) -> Result<void> {
         Result<Eigen::Vector3d> v = parseVector3(t);
         if (v && v->cwiseAbs().maxCoeff() == 0.0) {
           return Error{"the zero vector cannot be drawn as v_i"};
         }
         return setFrom(o.vector, v);
       }},
      {"--manifest", "FILE.json",
       "also write a JSON manifest: view and projection matrices and the world and pixel "
       "positions of the anchors",
       [](O& o, S t) -> Result<void> {
         if (Result<void> ok = checkOutputFolder("--manifest", t); !ok) {
           return ok;
         }
         o.manifest = t;
         return {};
       }},
      {"--font-scale", "F", flagHelp(option::kFontScale), nullptr},
      {"--compression", "MODE",
       "PNG deflate effort: fast, default or small (same pixels, other sizes)", nullptr},
  };
}

}  // namespace

const std::vector<OverrideFlag>& overrideFlags() {
  static const std::vector<OverrideFlag> flags = makeFlags();
  return flags;
}

Result<void> applyOverrideFlag(Overrides& out, std::string_view name, const std::string& text) {
  const std::vector<OverrideFlag>& flags = overrideFlags();
  const auto flag = std::find_if(flags.begin(), flags.end(),
                                 [&](const OverrideFlag& f) { return name == f.name; });
  if (flag == flags.end()) {
    return Error{std::string(name) + ": not a flag of a figure"};
  }
  std::optional<Result<void>> read = flag->apply
                                         ? std::optional<Result<void>>(flag->apply(out, text))
                                         : readSettingFlag(flag->name, text, out);
  if (!read) {
    return Error{std::string(name) + ": no row of the settings tables reads it"};
  }
  Result<void> ok = std::move(*read);
  if (!ok) {
    // --manifest's check names its flag already (withContext names it once).
    return withContext(flag->name, ok.error());
  }
  return {};
}

const std::vector<RotationFlag>& rotationFlags() {
  static const std::vector<RotationFlag> flags = {
      {"axis", "--axis", "X,Y,Z", "rotation axis X,Y,Z (any nonzero length), with --angle"},
      {"angle", "--angle", "ANGLE", "rotation angle: 30deg, 0.5rad, or a bare number in degrees"},
      {"sigma", "--sigma", "1|-1", "1 (proper, default) or -1 (improper) for --axis/--angle"},
      {"from", "--from", "X,Y,Z", "initial vector v_i X,Y,Z, with --to"},
      {"to", "--to", "X,Y,Z",
       "final vector v_f X,Y,Z: the rotation takes v_i's direction to v_f's"},
      {"half-turn-axis", "--half-turn-axis", "X,Y,Z",
       "axis X,Y,Z (perpendicular to v_i) used when --from and --to are antiparallel"},
      {"matrix", "--matrix", "A11,...,A33",
       "a11,a12,a13,a21,...,a33 row-major; orthogonal within --tol"},
      {"quat", "--quat", "W,X,Y,Z", "quaternion W,X,Y,Z (normalised; zero is an error)"},
      {"euler", "--euler", "SEQ:A,B,C",
       "SEQ:A,B,C Euler angles; ZYX upper case intrinsic, xyz lower case extrinsic"},
  };
  return flags;
}

Result<RotationOverrides> rotationOverrides(const RotationFlagValues& given) {
  RotationOverrides out;
  out.matrix.orthonormalize = given.orthonormalize;
  if (given.tol) {
    Result<double> tol = parseNumber(*given.tol);
    if (!tol) {
      return withContext(given.tolName, tol.error());
    }
    if (*tol < 0.0) {
      return Error{given.tolName + ": must not be negative, got " + rotviz::quoted(*given.tol)};
    }
    out.matrix.tol = *tol;
  }
  out.composition = !given.rotations.empty();
  if (!given.rotations.empty()) {
    if (!given.fields.empty()) {
      return Error{"conflicting options " + given.fields.front().label + " and " +
                   given.rotationName + ": give the rotation either as flags or as " +
                   given.rotationName + " specs"};
    }
    for (std::size_t i = 0; i < given.rotations.size(); ++i) {
      Result<RotationSpec> spec =
          parseRotationSpec(given.rotations[i], given.rotationName + " " + std::to_string(i + 1) +
                                                    " " + rotviz::quoted(given.rotations[i]));
      if (!spec) {
        return spec.error();
      }
      out.specs.push_back(std::move(spec).value());
    }
    return out;
  }
  if (given.fields.empty()) {
    return out;  // the caller's default
  }
  // The spec named by its flags, so that "--matrix: matrix is not orthogonal …" says which.
  std::string label;
  for (const SpecField& field : given.fields) {
    label += (label.empty() ? "" : "/") + field.label;
  }
  Result<RotationSpec> spec = specFromFields(given.fields, label);
  if (!spec) {
    return spec.error();
  }
  out.specs.push_back(std::move(spec).value());
  return out;
}

}  // namespace rotviz
