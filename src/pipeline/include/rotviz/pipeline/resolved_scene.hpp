// A scene as it is drawn: a scene file (or none) with the caller's overrides (the command
// line's flags) merged over it, every default filled and every panel's inheritance done. The
// one place where what was read and what was given come together; the CLI only turns its flags
// into an Overrides value, a library user fills one directly.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotviz/base/limits.hpp"
#include "rotviz/base/result.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/layout.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/rotation_spec.hpp"
#include "rotviz/scene/scene_file.hpp"
#include "rotviz/scene/settings.hpp"

namespace rotviz {

// The rotation as given from outside the scene: specs (empty: none given, the scene's or the
// default example is used) and how matrices are checked.
struct RotationOverrides {
  std::vector<RotationSpec> specs;
  bool composition = false;  // given as a list of factors (--rotation), even of one
  MatrixOptions matrix;
};

// The rotation a figure draws.
struct RotationChoice {
  Composition composition;
  bool isDefaultExample = false;
  bool isComposition = false;  // given as factors, or a scene's list of more than one
};

// `given` when it has specs, else `fallback` (a scene's rotations), else the default example.
Result<RotationChoice> resolveRotation(const RotationOverrides& given,
                                       const std::vector<RotationSpec>& fallback = {});

// What the caller sets over a scene file: its settings go over the file's and every panel's
// (settings.hpp), each one not given leaves the scene's or the default. Values are already
// parsed and checked (parseImageSize and the others below give the messages for text).
struct Overrides : Settings {
  RotationOverrides rotation;                   // over the scene's and every panel's
  std::pair<int, int> defaultSize{1600, 1200};  // when neither gives a size
  std::string manifest;                         // where to write the manifest; empty: none
};

struct ResolvedScene {
  RotationChoice rotation;
  render::RenderOptions render;
  FigureOptions figure;
  image::PngCompression compression = image::PngCompression::Default;
  bool compressionGiven = false;  // by an override or the scene
  // A PDF or SVG page cropped to what it draws, with this margin (big points) round it;
  // `crop` unset: cropped (a PNG keeps its size).
  std::optional<bool> crop;
  double cropMarginPt = option::kCropMarginBp;
  // A PDF's creation date (seconds since 1970, UTC) for files that are the same at every run;
  // none: the time it is written. Not a value of the scene: the CLI sets it from
  // SOURCE_DATE_EPOCH.
  std::optional<long long> creationTime;
  bool cropMarginGiven = false;
  bool physicalWidth = false;      // --width or image.width: a cropped page keeps that width
  std::string manifest;            // empty: none
  std::optional<SceneFile> scene;  // the file it was read from, if any
  double lineWidth = 1.0;          // style.line_width
  bool casing = true;              // style.casing
  // Each panel of a multi-panel scene as it is drawn: panelScene's settings with the overrides
  // over them, and the whole figure's image (its samples, background and dpi).
  std::vector<ResolvedScene> panels;
  // --width (or image.width) without a height: a PNG still's height follows the figure (see
  // followedHeight), unless crop is false.
  bool heightFollows = false;
};

// The scene (`file` may be null: the default figure) with `overrides` over it, its meshes (the
// body, the objects', the panels') read through `meshes`. Errors name the override's flag
// (--mesh: …) or the file and its key ("fig.json: panels[1]: mesh: …").
Result<ResolvedScene> resolveScene(const SceneFile* file, const Overrides& overrides,
                                   MeshStore& meshes);

// The still figure: the rotation's (unless the scene says "figure": "none") with the scene's
// objects, those with "transform": "T" carried by T.
Figure sceneFigure(const ResolvedScene& in);
// Frame t of the animation: the rotation's frame and the objects, "T" ones at the pose P(t).
Figure sceneFrame(const ResolvedScene& in, double t);
// What the scene's rotation figures cannot show (figureWarning), each prefixed with its panel
// ("panels[1]: …") in a multi-panel scene; empty when they show their turns.
std::vector<std::string> sceneWarnings(const ResolvedScene& in);

// How a printed scene names its meshes: by absolute path (a file that loads again), or by a
// hash of their vertices and triangles (the inputs fingerprint: the same picture gets the same
// hash wherever its files are).
enum class MeshNames { Path, Content };

// The scene as resolved (defaults filled, rotations decomposed to axis and angle) as JSON that
// loads again to the same picture; `animation` holds the animation's values. A multi-panel
// scene prints each panel resolved (with what it takes from the top level).
Result<std::string> printScene(const ResolvedScene& in, const SceneFile::Animation& animation,
                               MeshNames meshNames = MeshNames::Path);

// The hash of the PNG fingerprint's rotviz-inputs: of the scene printed by printScene (meshes
// by content, animation values at their defaults: a frame adds its own), so that every value
// that decides the picture is in it by construction.
Result<std::string> inputsHash(const ResolvedScene& in);

// FNV-1a, 64 bits, as 16 hex digits: a stable hash for fingerprints (not for security).
std::string fingerprintHash(const std::string& text);

// Text as flags and other callers give it, parsed and checked; the message names no input
// (the caller prefixes it).
Result<std::pair<int, int>> parseImageSize(const std::string& text);      // "WxH"
Result<image::PngCompression> parseCompression(const std::string& text);  // fast|default|small
// A PDF's creation date as SOURCE_DATE_EPOCH gives it (reproducible-builds.org): whole seconds
// since 1970-01-01T00:00:00Z, up to the year 9999; empty text: none.
Result<std::optional<long long>> parseCreationTime(std::string_view text);

}  // namespace rotviz
