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
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/rotation_spec.hpp"
#include "rotviz/scene/settings.hpp"

namespace rotviz {

// Limits checked before the file is parsed (size) and while it is (nesting).
inline constexpr std::size_t kMaxSceneFileBytes = 4u << 20;
inline constexpr int kMaxSceneDepth = 32;
// The most objects a scene may add, over the top level and all its panels.
inline constexpr std::size_t kMaxSceneObjects = 10000;

// The kinds of a scene's objects, each with its own keys (named as the scene file names them);
// SceneObject holds one of them.
namespace objects {

// The kinds with a label beside them ("label": its markup; "tex": its TeX for --latex, empty:
// the label's own).
struct Lettered {
  std::string label;
  std::string tex;
};
// The kinds drawn as lines, with a factor on the line's thickness ("line_width").
struct Stroked {
  double lineWidth = 1.0;
};
struct Vector : Lettered, Stroked {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();  // its tail
  Eigen::Vector3d to = Eigen::Vector3d::UnitX();   // its tip
};
struct Point : Lettered {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  double size = 0.0;  // its radius (0: the default)
};
struct Label : Lettered {  // `label` is the text, never empty
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
};
struct Disc {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // its centre
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double size = 0.0;  // its radius (0: the default)
};
struct Arc : Lettered, Stroked {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();       // the centre it turns about
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the axis it turns about
  Eigen::Vector3d start = Eigen::Vector3d::UnitX();   // the point it starts from
  double angleRad = 0.0;
};
struct Triad : Lettered, Stroked {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // its origin
  double size = 0.0;                             // its arrows' length (0: the default)
};
// A mesh file, posed before the rotation: p ↦ translate + rotate · scale · (up turned to +z) p.
struct Mesh {
  std::string file;                      // the path, from the scene's folder
  std::string fileKey;                   // where the scene gives it ("objects[2].file")
  std::shared_ptr<const MeshData> data;  // loaded when the scene is resolved
  double opacity = 1.0;
  double scale = 1.0;
  Eigen::Matrix3d rotate = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  char up = 0;  // 'x', 'y', 'z'; 0: the file format's
  // How it is fitted before `rotate` (figure_parts::objectFit): None, as the file has it
  // times `scale`; Uniform, its box centred on the origin with a longest side of `scale`;
  // Stretch, each side `scale`.
  MeshFit fit = MeshFit::None;
};

}  // namespace objects

// An object a scene adds to its figure: one of seven kinds, each with its own keys (named as
// the scene file names them), and what every kind takes: a colour (unset: the theme's) and a
// transform. With `transformed`, it is drawn as T (the scene's rotation) carries it, or the
// product of some of T's factors ("transform": "T2 T1"); in an animation it moves with the pose.
struct SceneObject {
  using Lettered = objects::Lettered;
  using Stroked = objects::Stroked;
  using Vector = objects::Vector;
  using Point = objects::Point;
  using Label = objects::Label;
  using Disc = objects::Disc;
  using Arc = objects::Arc;
  using Triad = objects::Triad;
  using Mesh = objects::Mesh;
  // In the order of objectTypes().
  using Shape = std::variant<Vector, Point, Label, Disc, Arc, Triad, Mesh>;

  Shape shape;
  std::optional<Color> color;
  bool transformed = false;
  // With `transformed`: the factors whose product carries it, as written ("T2 T1": {2, 1}, the
  // rightmost acting first); empty: all of T.
  std::vector<int> factors;
  std::string transformKey;  // where the scene gives the transform ("objects[2].transform")
};

// The objects' "type"s, in the order of SceneObject::Shape: "vector", "point", … "mesh".
const std::vector<std::string>& objectTypes();

// A scene file, or one of its panels: its settings (settings.hpp: what a panel does not give it
// takes from the top level, and the caller's overrides go over both) and what it draws.
struct SceneFile : Settings {
  std::string name;  // the file, as given: messages start with it

  bool rotationFigure = true;  // "figure": "rotation" (the default figure) or "none"
  std::vector<SceneObject> objects;
  std::vector<RotationSpec> rotations;  // empty: not given (the default example)
  // A multi-panel figure: panels side by side or in a grid, each with its own rotation,
  // objects, camera and title; image and animation are the whole figure's.
  std::vector<SceneFile> panels;
  std::string title;                             // a panel's
  int columns = 0;                               // layout.columns; 0: all panels in one row
  double spacingPx = option::kSpacing.fallback;  // layout.spacing, between panels and around them
};

// How far a scene is trusted. With `confine` (a folder), the scene file and every file it names
// must resolve inside it, symbolic links followed: a scene from elsewhere reads nothing outside
// (batch confines each scene to its own folder). Its TeX (a label's "tex") must lie in the
// subset of tex_subset.hpp unless `rawTex` (an author's own scene, --raw-tex).
struct SceneTrust {
  std::string confine;
  bool rawTex = false;
};

// Reads and validates a scene file (size and nesting limits first), trusted as `trust` says.
Result<SceneFile> loadSceneFile(const std::string& path, const SceneTrust& trust = {});

// The files a scene reads when it is resolved, as it names them (relative to the working
// folder): its mesh, its mesh objects', and its panels'. With the scene file itself, what no
// output of the command may overwrite.
std::vector<std::string> filesNamed(const SceneFile& scene);

// The same from text; `name` starts messages, `folder` resolves relative mesh paths.
Result<SceneFile> parseScene(std::string_view text, const std::string& name,
                             const std::string& folder, const SceneTrust& trust = {});

// Panel `index` of a multi-panel scene as it is drawn: its settings over the top level's
// (overlay), and the top level's rotation unless it gives its own. Its objects, its title and
// "figure" are its own.
SceneFile panelScene(const SceneFile& scene, std::size_t index);

// Reads the meshes the scene's objects name (its panels' too) through `meshes`; errors name the
// scene and the key ("fig.json: objects[2].file: …").
Result<void> loadSceneMeshes(SceneFile& scene, MeshStore& meshes);

// "T2 T1" for the factors {2, 1}, "T" for none (all of T): how a transform is written.
std::string productName(const std::vector<int>& factors);

// Checks that every factor the objects' transforms name is one of the rotation's; the error
// names the scene and the key ("fig.json: objects[1].transform: T3 …").
Result<void> checkObjectFactors(const SceneFile& scene, const Composition& rotation);

// The matrix that carries object `o` at t of the rotation's motion (as options.steps plays it):
// the identity without a transform; in a still (t = 1) T, or the product of its factors. In a
// frame, T moves with the pose P(t); a product T_K⋯T_1 of the first K factors, while the
// factors are played one by one, moves with the pose until the K-th is done and then stays;
// any other product (or any product while the net rotation is played) plays its own factors
// one after the other over the whole motion.
Eigen::Matrix3d objectPose(const SceneObject& o, const Composition& rotation,
                           const FigureOptions& options, double t, FigureKind kind);

// Adds a scene's objects to a figure, each carried as objectPose says (in a frame, what is
// carried is marked as moving); `unit` sets the thickness of what is drawn (the length of v_i
// in the rotation figure, 1 without it). A mesh object whose mesh was not loaded
// (loadSceneMeshes) is left out.
void addSceneObjects(Figure& figure, const std::vector<SceneObject>& objects,
                     const Composition& rotation, const FigureOptions& options, double unit,
                     double t, FigureKind kind);

// The keys of the format, as "image.size", "camera.view", …: what docs and schema must name.
const std::vector<std::string>& sceneKeys();

}  // namespace rotviz
