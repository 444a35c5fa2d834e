// A figure turned into what a backend draws, GL-free: each arrow a shaft and a head, each arc a
// tube along its path and a head, each body, point and disc a placed surface, every one with its
// material and whether it moves; the labels placed in pixels; and what a frame must redraw.
// Everything that decides where things go is computed here; the GL renderer only executes it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "framing.hpp"
#include "geometry.hpp"
#include "label_layout.hpp"
#include "rotviz/render/layout.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

// The surfaces a draw item can be: the unit shapes (unitShape), a tube made for one arc, a mesh.
enum class Shape { Cylinder, Cone, Disc, Sphere, Tube, Mesh };

// The parts of vectors and arcs hidden behind opaque bodies are drawn over them with this alpha;
// those of an emphasised vector (Arrow::emphasised) with kEmphasisedAlpha, its casing too.
inline constexpr float kHiddenAlpha = 0.28f;
inline constexpr float kEmphasisedAlpha = 0.9f;
// Vectors and arcs are drawn again over the translucent surfaces in front of them with this
// alpha (an emphasised vector with the second), so that a film tints them but does not wash
// them out.
inline constexpr float kOverFilmAlpha = 0.9f;
inline constexpr float kEmphasisedOverFilmAlpha = 1.0f;
// The width of a figure's casing (Figure::casing) around each arrow and arc, in pixels of a
// 1200-pixel-high image (scaled with the image), and the least it is at any size.
inline constexpr double kCasingPx = 1.6;
inline constexpr double kMinCasingPx = 1.0;
// The least radius of an arrow's shaft or an arc's tube, in pixels: a thin stroke far from the
// camera or in a small image still shows its own colour.
inline constexpr double kMinStrokePx = 1.25;
// Images at least this high have the full floors kMinStrokePx and kMinCasingPx; smaller ones
// (a contact sheet's panels) have them in proportion.
inline constexpr double kFullFloorsHeight = 480.0;
// The width of a label's halo (Label::halo) in pixels of a 1200-pixel-high image (scaled with
// the image), and the least it is at any size.
inline constexpr double kHaloPx = 1.8;
inline constexpr double kMinHaloPx = 1.0;
double haloPx(int height);

// An arrow gets a sight marker (⊙ or ⊗) at its head when its head is seen within this many of
// its cone's half-angle of its axis (the head then shows as a disc), or when it lies within
// kMinSightAngleDeg of the line of sight and is drawn shorter than kSightMarkerHeads of its
// head's lengths.
inline constexpr double kSightMarkerCone = 1.15;
inline constexpr double kSightMarkerHeads = 2.5;
// A head seen near its axis is drawn narrower, so that its tip stands out of its base by at
// least this many of its radius (the base alone, seen nearly face on, reads as a round blob).
inline constexpr double kHeadStandOut = 1.5;

// The depth offset (glPolygonOffset's factor and units) that draws a casing nearer than a body
// face through its vector.
inline constexpr float kCasingOffset = 1.0f;
// The depth offset's units by which each opaque disc is drawn nearer than the one before it
// (and the first nearer than the bodies), so that the later of two coplanar ones wins.
inline constexpr float kDiscOffsetStep = 2.0f;

// The generated unit shapes, made once: radius 1, cylinder and cone from z = 0 to 1.
const SurfaceMesh& unitShape(Shape shape);

// One surface to draw.
struct DrawItem {
  Shape shape = Shape::Cylinder;
  std::shared_ptr<const MeshData> mesh;     // Shape::Mesh
  std::shared_ptr<const SurfaceMesh> tube;  // Shape::Tube, in world coordinates
  Eigen::AlignedBox3d bounds;               // of the surface in its own coordinates
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  Color color;
  float specular = 0.0f;
  bool outline = false;
  bool xray = false;   // hidden parts are shown faintly (vectors, arcs: what the figure is about)
  bool moves = false;  // drawn every frame (else in the static layer, when opaque)
  // The rim around an arrow's or an arc's surface: the same shape grown by the casing's width,
  // of which only the faces turned away from the eye are drawn (an inverted hull), so that it
  // shows as a band around the surface and behind it.
  bool casing = false;
  std::ptrdiff_t rims = -1;  // a casing's: the index of the item it is the rim of
  bool emphasised = false;   // Arrow::emphasised: its hidden part drawn strong
  const Arc* arc = nullptr;  // the arc whose tube this is
  double depth = 0.0;        // view-space distance of its origin, for sorting translucent items
  std::string part;          // the figure's part it draws (Arrow::part …), for named outputs
};

// The ink of an item's outline: dark, and fainter on a translucent body.
Color outlineInk(const DrawItem& item);

// What does not move in a frame, as the static layer that holds it is found by: the buffer's
// size and samples, the background and line width, the camera, and each static item.
struct StaticLayerKey {
  int width = 0;
  int height = 0;
  int samples = 0;
  Color background;
  double outlinePx = 0.0;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  std::vector<double> items;  // each static item's shape or mesh, pose and material
  bool operator==(const StaticLayerKey& other) const;
};

// Frame `index` of a plan: its framing, its items (depths from the frame's camera), the labels
// placed in the output image's pixels.
struct DrawList {
  const Framing* framing = nullptr;  // the plan's
  std::vector<DrawItem> items;
  std::vector<PlacedLabel> labels;
  std::vector<HeadBox> heads;  // of the heads in front of the camera

  // The static layer this frame draws on, for a buffer of width×height with `samples`.
  [[nodiscard]] StaticLayerKey staticKey(const RenderOptions& options, int width, int height,
                                         int samples) const;
  // The output pixels (x right, y down) that can differ from the frame without its moving items
  // and labels: their boxes, grown by what outlines and anti-aliasing add.
  [[nodiscard]] std::vector<Eigen::AlignedBox2d> dirtyBoxes(const RenderOptions& options) const;
  // The manifest's anchors: the figure's named points and each label's anchor with its box; an
  // anchor at the tip of an arrowhead has the head's box.
  [[nodiscard]] std::map<std::string, Anchor> anchors(const Figure& figure, int width,
                                                      int height) const;
};
DrawList buildDrawList(const Figure& figure, const SequencePlan& plan, int index);

// The pixel box of a cone item (an arrowhead): its apex and base circle projected; empty when
// part of it is behind the camera.
Eigen::AlignedBox2d coneBox(const DrawItem& cone, const Framing& framing, int width, int height);

// The pixels (x right, y down) an item can touch: its projected bounding box, grown by
// `margin`; everything when part of it is behind the camera.
Eigen::AlignedBox2d pixelBox(const DrawItem& item, const Framing& framing, int width, int height,
                             double margin);

}  // namespace rotviz::render
