// rotviz::render's layout: the types the GL and vector backends share (the camera, the options,
// the anchors, a sequence's plan) and what the layout decides before anything is drawn (the
// figure's box and its labels' share of the image, a title's size). Nothing here needs a GL
// context or Cairo: this library links neither.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/image/image.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

// Limits checked before any buffer is allocated.
inline constexpr long long kMaxImagePixels = 64LL << 20;  // 64 Mpixel (8192×8192)
inline constexpr int kMaxSamples = 64;
// The most labels a figure may carry (a label on each of a scene's 10,000 objects, and room for
// the figure's own: v_i, v_f, the axis, the angles, the coordinate axes, a composition's steps),
// and the most mesh triangles it may draw (all its mesh instances together: the largest mesh
// before and after its rotation).
inline constexpr std::size_t kMaxFigureLabels = 10240;
inline constexpr std::size_t kMaxFigureTriangles = 2 * kMaxMeshTriangles;

// Pixels per inch where RenderOptions::dpi gives none: a vector page's, and a font size's.
inline constexpr double kDefaultDpi = 96.0;

struct Camera {
  // The default view shows Tseng's example best: v_i and v_f nearly full length, the slanted
  // faces of both wedges (with the vectors on their diagonals) towards the camera, the arc open.
  double azimuthDeg = -120.0;  // about z, from +x towards +y
  double elevationDeg = 25.0;  // above the x–y plane
  bool orthographic = false;
  double fovYDeg = 28.0;  // perspective; orthographic with `eye`: the view's extent at target
  // An explicit camera instead of azimuth and elevation: it looks from `eye` at `target` with
  // `up` up, and the framing is not fitted to the figure.
  std::optional<Eigen::Vector3d> eye;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

struct RenderOptions {
  int width = 1600;
  int height = 1200;
  int samples = 4;  // anti-aliasing samples per pixel
  Color background{1.0f, 1.0f, 1.0f, 1.0f};
  Camera camera;
  double margin = 0.05;    // of the half-extent of the image, on each side
  double fontScale = 1.0;  // labels are 3.4% of the image height at 1
  // The labels' font size (em) in TeX points at `dpi`, times fontScale, instead of the share of
  // the height; 0: the share.
  double fontSizePt = 0.0;
  // Pixels per inch: the PNG's pHYs chunk and the PDF's or SVG's page size (0: no pHYs, and
  // kDefaultDpi for vector pages and font sizes).
  double dpi = 0.0;
  double outlinePx = 1.6;  // outline width at 1200 px image height (scaled with the height)
  // Read back only what differs from the static part (same bytes; off to check that it is).
  bool reuseStaticLayer = true;
};

struct Anchor {
  Eigen::Vector3d world;
  Eigen::Vector2d pixel;  // x right, y down, origin top-left
  // For labels: the box of the text in pixels (x, y, width, height), the text (markup), its
  // TeX, and whether it was drawn (false: --no-labels, its place kept).
  std::optional<Eigen::Vector4d> textBox{};
  // At the tip of an arrowhead (an arrow's or an arc's): the head's box in pixels.
  std::optional<Eigen::Vector4d> headBox{};
  std::string text{};
  std::string tex{};
  bool visible = false;  // in front of the camera and inside the image
  bool drawn = true;
};

struct RenderedImage {
  image::Image image;
  // OpenGL conventions: clip = projection · view · [x, y, z, 1], NDC y up.
  Eigen::Matrix4d view;
  Eigen::Matrix4d projection;
  std::map<std::string, Anchor> anchors;
  int samples = 1;  // drawn with this many samples per pixel (MSAA × supersamples)
};

// The camera of a frame: clip = projection · view · [x, y, z, 1] (OpenGL conventions).
struct Framing {
  Eigen::Matrix4d view;
  Eigen::Matrix4d projection;
};

class TextAtlas;

// What the frames of one sequence share, made by Renderer::plan: the camera of each frame,
// fitted to all the frames at once so that nothing jumps, and one glyph atlas for the labels of
// every frame, so that a frame's pixels depend only on its index and the inputs, not on which
// frames were drawn before it (shards of a sequence put together equal one full run).
struct SequencePlan {
  RenderOptions options;
  std::vector<Framing> framings;  // one for all frames (a fixed camera) or one per planned frame
  std::vector<int> frames;        // the planned frames, ascending (empty: a fixed camera)
  int msaa = 1;                   // samples per pixel of the multisampled buffer
  int supersample = 1;            // on top of MSAA, per side
  std::shared_ptr<const TextAtlas> atlas;

  // The framing of a frame that was planned (another is a programmer's error: ROTVIZ_CHECK).
  [[nodiscard]] const Framing& framing(int index) const;
  // Samples per pixel as drawn: options.samples, or fewer where the context's MSAA and the
  // pixel limit on supersampling allow no more.
  [[nodiscard]] int samples() const { return msaa * supersample * supersample; }
};

// A sequence's framing is fitted to the figures of at most this many frames spread evenly over
// it (all of them in a shorter one): between two of them anything moves by at most 1/1023 of
// its motion, far inside the margin, and planning costs the same for a shard as for a full run.
inline constexpr int kFramingSamples = 1024;
// The frames whose figures the framing of a `frameCount`-frame sequence sees, ascending.
std::vector<int> framingSamples(int frameCount);

// What a figure draws in an image of options' size as the layout places it, GL-free: the box
// (pixels, x right, y down) of its vectors, arcs, bodies' vertices, discs and points, and its
// labels' boxes; empty when the figure cannot be planned. A PNG's height can follow the figure
// with it before anything is drawn.
Eigen::AlignedBox2d contentBox(const Figure& figure, const RenderOptions& options);

// How much of an image of options' size the figure's labels cover, as the layout places them
// (the sum of their boxes' areas over the image's; GL-free): past about a sixth, they crowd the
// figure and land on its bodies (two panels in 3.3 in).
double labelShare(const Figure& figure, const RenderOptions& options);

// The font size in pixels a title (label markup) is drawn at in a box `width` pixels wide:
// `fontPx`, or less where it would be wider than the box allows (94% of it), as every backend
// draws titles; `fontPx` for a text that cannot be laid out. GL-free. Panels whose titles are
// drawn at the least of theirs have titles of one size.
double fittedTitlePx(const std::string& text, int width, double fontPx);

}  // namespace rotviz::render
