// Scene files: a figure (or an animation) described in JSON next to the text it illustrates,
// read into plain values that the CLI merges with its flags (flags win). The format is
// documented key by key in docs/scene-format.md and described by schemas/scene.schema.json.
//
// Every error names the file, the JSON path and what was expected:
//   fig.json: image.background: expected a colour name or "#RRGGBB", got "blu"
//   fig.json: camera.veiw: unknown key (did you mean "view"?)
// Nothing is used from a scene that did not validate.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/core/result.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/rotation_spec.hpp"

namespace rotviz {

// Limits checked before the file is parsed (size) and while it is (nesting).
inline constexpr std::size_t kMaxSceneFileBytes = 4u << 20;
inline constexpr int kMaxSceneDepth = 32;

struct SceneFile {
  std::string name;  // the file, as given: messages start with it

  std::vector<RotationSpec> rotations;  // empty: not given (the default example)
  std::optional<Eigen::Vector3d> vector;
  std::optional<std::string> meshFile;  // relative paths taken from the scene file's folder
  std::optional<bool> showMesh;
  std::optional<bool> showLabels;

  struct Image {
    std::optional<int> width;
    std::optional<int> height;
    std::optional<int> samples;
    std::optional<Color> background;
    std::optional<std::string> compression;  // fast, default, small
  } image;
  struct Camera {
    std::optional<double> azimuthDeg;
    std::optional<double> elevationDeg;
    std::optional<bool> orthographic;
    std::optional<double> margin;  // of the half-extent, each side
    std::optional<double> fovDeg;  // perspective
  } camera;
  struct Style {
    std::optional<Theme> theme;
    std::optional<double> fontScale;
  } style;
  struct Animation {
    std::optional<int> frames;
    std::optional<double> fps;
    std::optional<int> holdStart;
    std::optional<int> holdEnd;
    std::optional<Easing> easing;
    std::optional<bool> loop;
    std::optional<double> orbitDeg;
  } animation;
};

// Reads and validates a scene file (size and nesting limits first).
Result<SceneFile> loadSceneFile(const std::string& path);

// The same from text; `name` starts messages, `folder` resolves relative mesh paths.
Result<SceneFile> parseScene(std::string_view text, const std::string& name,
                             const std::string& folder);

// The keys of the format, as "image.size", "camera.view", …: what docs and schema must name.
const std::vector<std::string>& sceneKeys();

}  // namespace rotviz
