// rotviz::Figure — what a picture of a rotation shows, as a plain value: arrows, arcs, meshes,
// discs and labels in world coordinates (z up), plus the named anchors the manifest reports.
// Built from a rotation by buildRotationFigure (or in code); drawn by rotviz::render. It can be
// built, inspected and tested without a GL context.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/mesh.hpp"
#include "rotviz/scene/rotation_spec.hpp"

namespace rotviz {

// Straight (not premultiplied) RGBA, each in [0, 1].
struct Color {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;
  bool operator==(const Color&) const = default;
};

// "#RRGGBB", "#RRGGBBAA", or a name (white, black, red, green, blue, gray, orange, …).
Result<Color> parseColor(std::string_view text);
// A colour, or "transparent" (white with alpha 0): an image's background.
Result<Color> parseBackground(std::string_view text);

// An arrow from `from` to `to`: a cylindrical shaft and a cone head. Radii are in world units.
struct Arrow {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::UnitX();
  Color color;
  double shaftRadius = 0.012;
  bool head = true;
  bool moves = false;  // see Figure: false for what stays the same in every frame
  // false: drawn without the figure's casing (the coordinate axes, thin reference lines).
  bool cased = true;
  // The vector the figure is about (v_f, the moving v): where a body hides it, it is drawn at
  // full strength with its casing, not faintly.
  bool emphasised = false;
  // What the part is, for the outputs that name their parts (a glTF node: "v_i", "axis",
  // "arc:theta", "body_before", …); empty: unnamed.
  std::string part{};
};

// The arc of a point's path about an axis: from `start` (a point) by angleRad about the unit
// `axis` through `center`, as a tube, with an arrowhead at the end.
struct Arc {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d start = Eigen::Vector3d::UnitX();
  double angleRad = 0.0;
  Color color;
  double tubeRadius = 0.008;
  bool head = true;
  bool moves = false;
  bool cased = true;   // as Arrow::cased
  std::string part{};  // as Arrow::part
};

struct MeshInstance {
  std::shared_ptr<const MeshData> mesh;
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();  // may be improper
  Color color;
  bool outline = true;  // dark feature edges, technical-illustration style
  bool moves = false;
  std::string part{};  // as Arrow::part
};

// A flat disc (the mirror plane of an improper transformation).
struct Disc {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double radius = 1.0;
  Color color;
  bool moves = false;
  std::string part{};  // as Arrow::part
};

// A point, drawn as a small sphere.
struct Point {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.02;
  Color color;
  bool moves = false;
  std::string part{};  // as Arrow::part
};

// The most characters (UTF-8 code points) of a label's or a title's markup.
inline constexpr std::size_t kMaxLabelLength = 200;

// A text label by a 3D anchor. The text uses a small markup: `v_i` or `v_{ab}` subscripts,
// `x^2` superscripts, `\theta`, `\sigma`, `\lambda`, `\pi` and `\deg` (°); single Latin letters
// and Greek ones are set in italic, as mathematical variables.
struct Label {
  std::string name;  // the anchor name in the manifest ("label:v_i")
  std::string text;  // in the labels' markup (rotviz/scene/markup.hpp)
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  // The label is placed beside the anchor, on the side away from this point (the arrow's tail,
  // the arc's centre) as seen on screen, so that it does not cover what it names.
  Eigen::Vector3d awayFrom = Eigen::Vector3d::Zero();
  Color color{0.1f, 0.1f, 0.1f, 1.0f};
  std::string tex{};  // TeX math for --latex, as it is; empty: the text's (labelTex)
  // false: laid out and reported (the manifest's anchor and text box) but not drawn, its place
  // kept free: the built-in labels under --no-labels, for an author's own overlay.
  bool drawn = true;
  // A thin rim around the glyphs in this colour (alpha 0: none), the background's, so that a
  // label reads over a body or a line as it does over the background.
  Color halo{0.0f, 0.0f, 0.0f, 0.0f};
};

// The frames of an animation are figures too. What is marked `moves` differs from frame to
// frame; the rest (the coordinate axes, v_i, the axis, the body before) is the same in every
// frame of a sequence, and a renderer may draw it once for all of them. Labels are always drawn
// afresh.
struct Figure {
  std::vector<Arrow> arrows;
  std::vector<Arc> arcs;
  std::vector<MeshInstance> meshes;
  std::vector<Disc> discs;
  std::vector<Point> points;
  std::vector<Label> labels;
  // World positions the manifest reports: origin, vi_tip, vf_tip, axis_tip, …
  std::map<std::string, Eigen::Vector3d> anchors;
  // The rim drawn around every opaque arrow and arc that is `cased` (alpha 0: none), a pixel or
  // so wide, in a tone that stands apart from the bodies and the background: a vector lying on
  // a body of its own hue (v_f on the body after) still reads against it.
  Color casing{0.0f, 0.0f, 0.0f, 0.0f};
};

// The colours of a figure. `document` on white (the default), `dark` for slides on a dark
// background, `print` in tones that stay apart in greyscale.
enum class Theme { Document, Dark, Print };

Result<Theme> parseTheme(std::string_view text);
const char* themeName(Theme theme);

struct Palette {
  Color background;
  Color coordinateAxes;
  Color vi;         // v_i and the body before it: cool
  Color vf;         // v_f and the body after it: warm
  Color axis;       // the rotation axis (red, as in Tseng's figure)
  Color faintAxis;  // each factor's axis of a composition
  Color arc;        // the swept arc, its angle, the mirror drop
  Color bodyBefore;
  Color bodyAfter;
  Color mirror;
  Color triad[3];
  Color casing;  // Figure::casing
};
const Palette& paletteFor(Theme theme);

// The WCAG contrast ratio (L1 + 0.05) / (L2 + 0.05) of two opaque colours' relative
// luminances; with `greyscale`, of the grey levels a greyscale conversion gives them (Rec. 601
// luma of the sRGB values).
double contrastRatio(const Color& a, const Color& b, bool greyscale = false);
// `color` darkened (on a light background) or lightened (on a dark one), its hue kept, just
// enough to stand `ratio`:1 against `background` (in greyscale too when `greyscale`); as it is
// when it already does.
Color legibleOn(const Color& color, const Color& background, double ratio, bool greyscale);

// The contrast every label's colour stands against the background: WCAG's level AA for text
// (4.5:1) with room for the anti-aliasing of small glyphs, whose cores come out a little
// lighter than their colour.
inline constexpr double kLabelContrast = 6.0;

// What makes a figure read in its theme: the theme's casing, each label's colour made to stand
// kLabelContrast:1 against the background (in greyscale for `print` too), and its halo in the
// background's colour. Done by the figure builders;
// again after adding objects to a figure is harmless.
void makeLegible(Figure& figure, Theme theme);

// How the built-in angle label gives θ's value: `θ = 125.26°`, `θ = 2.1863`, `θ = 2π/3` (a
// rational multiple of π within 1e-12, with a denominator up to 12; other angles in degrees),
// or `θ` alone.
enum class AngleFormat { Degrees, Radians, Pi, None };

// The built-in labels of the rotation's figure, each renamed or switched off alone. A text is
// label markup (`\mathbf{a}`, `v_i`, …); an empty text draws no label. Unset texts are the
// defaults: v_i, v_f, p (proper) or n (improper), and θ with its value.
struct BuiltInLabels {
  std::optional<std::string> vi;
  std::optional<std::string> vf;
  std::optional<std::string> axis;
  std::optional<std::string> angle;  // replaces the whole `θ = …` label
  AngleFormat angleFormat = AngleFormat::Degrees;
  // 0..10; unset: 2, or none for a rotation whose angle is round at 2 (θ = 90°), so that an
  // animation of it counts in whole degrees (angleDecimalsFor).
  std::optional<int> angleDecimals;
  bool axes = true;  // the coordinate axes' x, y, z
  // Their TeX for --latex and --overlay, each as it is, by key ("v_i", "v_f", "axis", "angle");
  // a label without one is its text's (labelTex). The angle's replaces the whole `θ = …`.
  std::map<std::string, std::string> tex{};
  bool operator==(const BuiltInLabels&) const = default;
};

// Gives the built-in labels of `figure` the TeX `labels` has for them: v_i, v_f (and an
// animation's moving v once it is v_f), the axis, and the single rotation's angle.
void applyBuiltInTex(Figure& figure, const BuiltInLabels& labels);

// The decimals of the angle labels of a rotation by `wholeRadians`: those `labels` gives, else 2,
// or 0 where the value at 2 decimals is a whole number in `labels`' unit (90.00° is 90°).
int angleDecimalsFor(double wholeRadians, const BuiltInLabels& labels);

// `name = value` for the angle label, as `format` and `decimals` say (`name` alone for None).
std::string angleLabelText(double radians, const std::string& name, AngleFormat format,
                           int decimals);

// How a composition's figure shows it. `Factors`: step by step, v_i, T₁v_i, T₂T₁v_i, …, each
// factor's arc about its own axis from where the last one left v, with its angle θ_k; `Net`: the
// product alone (its axis, its arc and θ; the factors' axes faint), and an animation turns
// about the product's axis in one motion; `Both`: the steps, and at the end the net axis and
// arc. `Auto` is `Both` for two factors and `Factors` for more. A single rotation's figure is the
// same in every mode.
enum class StepsMode { Auto, Factors, Net, Both };

// Result<StepsMode> of "auto", "factors", "net" or "both".
Result<StepsMode> parseSteps(std::string_view text);
const char* stepsName(StepsMode mode);

// The mode a composition is drawn in: never Auto, and Net for a single rotation.
StepsMode effectiveSteps(const Composition& rotation, StepsMode mode);

// What the figure plays: the composition's factors, or for Net (and a single rotation) one
// step, the product T itself.
Composition playedMotion(const Composition& rotation, StepsMode mode);

// How the body (the wedge, or the user's mesh) is fitted into the figure. Uniform: its box scaled
// evenly, its longest side to 1, onto the wedge's unit cube [0,1]×[−1,0]×[0,1], then turned so
// that the cube's diagonal (1,−1,1) lies along v_i and scaled to |v_i| (the aspect kept);
// Stretch: each side of the box onto the cube's (the wedge's own fit); None: as the file has it,
// times `scale`, not turned.
enum class MeshFit { Uniform, Stretch, None };
Result<MeshFit> parseMeshFit(std::string_view text);
const char* meshFitName(MeshFit fit);
// An up axis, "x", "y" or "z": the file's axis that is to point up (+z, the figure's up).
Result<char> parseUpAxis(std::string_view text);
// The rotation that takes the axis `up` ('x', 'y' or 'z') onto +z (a quarter turn, or none).
Eigen::Matrix3d upConversion(char up);

struct BodyFit {
  MeshFit fit = MeshFit::Uniform;
  char up = 0;         // 'x', 'y', 'z'; 0: the file format's (defaultUpAxis)
  double scale = 1.0;  // with None: a factor on the file's coordinates
  bool operator==(const BodyFit&) const = default;
};

struct FigureOptions {
  Theme theme = Theme::Document;
  std::optional<Eigen::Vector3d> vector;  // v_i when the rotation is not from/to
  std::shared_ptr<const MeshData> mesh;   // the body; null with `showMesh` = no body
  bool showMesh = true;
  bool showLabels = true;  // false: none of the built-in labels (the scene's own stay)
  BuiltInLabels labels;
  StepsMode steps = StepsMode::Auto;
  BodyFit body{};
};

// A still figure, or a frame of an animation (what changes from frame to frame marked `moves`,
// the moving vector's label `v` until it ends as v_f, its tip the anchor v_tip).
enum class FigureKind { Still, Frame };

// The one figure builder: the rotation's figure at t of its motion (0: the identity, 1: T),
// as options.steps plays it. What stays: the coordinate axes, v_i, the net axis n (p) unless
// the steps are the factors alone, each factor's axis faint (a composition), each played
// factor's mirror plane (σ = −1), the body before (translucent). What moves: each played
// factor's arc swept so far (the path of its rotation part, from where the last factor left v)
// with its angle label, for σ = −1 its drop through the mirror, the tip of each finished step
// (anchor `step:K`, T_K⋯T_1 v_i, with its label), the vector and the body at P(t), for σ = −1
// a frame triad on the body whose handedness shows the mirror; with `Both`, at t = 1 the net
// arc and angle. The still is this at t = 1: buildRotationFigure.
Figure buildFigure(const Composition& rotation, const FigureOptions& options, double t,
                   FigureKind kind);

// The still figure: buildFigure at t = 1.
Figure buildRotationFigure(const Composition& rotation, const FigureOptions& options);

// How far from the line of sight the directions a figure is about must stay (an arrow nearer
// it reads as a blob), in degrees.
inline constexpr double kMinSightAngleDeg = 15.0;

// The view (azimuth, elevation in degrees; the camera looks from (cos el cos az, cos el sin az,
// sin el) at the figure) for a figure whose view was not given: `preferred`, unless it puts v_i,
// v_f, the net axis (when drawn) or a step's tip within kMinSightAngleDeg of the line of sight;
// then the nearest view that puts none there (the azimuth in 15° steps either way, the
// elevation at 25°, 15°, 35°, 10° or 40°), or `preferred` when none does.
Eigen::Vector2d figureView(const Composition& rotation, const FigureOptions& options,
                           const Eigen::Vector2d& preferred);

// v_i for a rotation not given by --from/--to: `requested`, else (1, −1, 1)/√3, or a unit
// vector perpendicular to the axis when that one lies within 10° of it.
Eigen::Vector3d figureVector(const Composition& rotation,
                             const std::optional<Eigen::Vector3d>& requested);

// What the rotation's figure cannot show, said in words: T leaves v_i in place (the identity,
// or v_i along a proper rotation's axis: v_f = v_i, no arc, the labels on top of each other),
// or v_i lies along an improper rotation's axis (no arc: T only mirrors it). Empty when the
// figure shows the turn, as a composition drawn step by step does when any factor moves v.
std::string figureWarning(const Composition& rotation, const FigureOptions& options);

}  // namespace rotviz
