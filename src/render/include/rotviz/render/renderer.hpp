// rotviz::render::Renderer — (figure, camera, options) → image, headless on a GlContext.
//
// The figure is drawn into a multisampled framebuffer (4× MSAA on llvmpipe; supersampled on
// top of that for more --samples), resolved and read back as RGBA8 with straight alpha: a
// transparent background keeps clean edges. Labels face the camera, sit beside their anchors and
// stay inside the image. The camera frames the whole figure, labels included, with a margin;
// label sizes are a fraction of the image height, so the framing is the same at any
// resolution of one aspect ratio.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "rotviz/core/result.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

// Limits checked before any buffer is allocated.
inline constexpr long long kMaxImagePixels = 64LL << 20;  // 64 Mpixel (8192×8192)
inline constexpr int kMaxSamples = 64;

struct Camera {
  // The default view shows Tseng's example best: v_i and v_f nearly full length, the slanted
  // faces of both wedges (with the vectors on their diagonals) towards the camera, the arc open.
  double azimuthDeg = -120.0;  // about z, from +x towards +y
  double elevationDeg = 25.0;  // above the x–y plane
  bool orthographic = false;
  double fovYDeg = 28.0;  // perspective only
};

struct RenderOptions {
  int width = 1600;
  int height = 1200;
  int samples = 4;  // anti-aliasing samples per pixel
  Color background{1.0f, 1.0f, 1.0f, 1.0f};
  Camera camera;
  double margin = 0.05;    // of the half-extent of the image, on each side
  double fontScale = 1.0;  // labels are 3.4% of the image height at 1
  double outlinePx = 1.6;  // outline width at 1200 px image height (scaled with the height)
};

struct Anchor {
  Eigen::Vector3d world;
  Eigen::Vector2d pixel;  // x right, y down, origin top-left
  bool visible;           // in front of the camera and inside the image
  // For labels: the box of the text in pixels (x, y, width, height).
  std::optional<Eigen::Vector4d> textBox;
};

struct RenderedImage {
  image::Image image;
  // OpenGL conventions: clip = projection · view · [x, y, z, 1], NDC y up.
  Eigen::Matrix4d view;
  Eigen::Matrix4d projection;
  std::map<std::string, Anchor> anchors;
};

class Renderer {
 public:
  // Compiles the shaders and uploads the fixed geometry; the context must be current.
  static Result<std::unique_ptr<Renderer>> create(GlContext& context);

  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();

  Result<RenderedImage> render(const Figure& figure, const RenderOptions& options);

 private:
  struct State;
  explicit Renderer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace rotviz::render
