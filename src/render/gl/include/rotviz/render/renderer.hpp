// rotviz::render::Renderer — (figure, camera, options) → image, headless on a GlContext.
//
// The figure is drawn into a multisampled framebuffer (4× MSAA on llvmpipe; supersampled on
// top of that for more --samples), resolved and read back as RGBA8 with straight alpha: a
// transparent background keeps clean edges. Labels face the camera, sit beside their anchors and
// stay inside the image. The camera frames the whole figure, labels included, with a margin;
// label sizes are a fraction of the image height, so the framing is the same at any
// resolution of one aspect ratio.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/render/layout.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

struct RendererState;  // what it keeps on the context (gl_state.hpp)

class Renderer {
 public:
  // Compiles the shaders and uploads the fixed geometry; the context must be current.
  static Result<std::unique_ptr<Renderer>> create(GlContext& context);

  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();

  // One line of text (label markup) centred in a width×height image: a panel's title.
  Result<image::Image> renderText(const std::string& text, int width, int height, double fontPx,
                                  const Color& color, const Color& background);

  // One figure, framed on its own, drawn without a static layer (the sequences' layers are let
  // go too, so that a process drawing many keeps none of them); a large one in bands of rows,
  // so that its multisampled buffers stay within 32 MiB (docs/architecture.md).
  Result<RenderedImage> render(const Figure& figure, const RenderOptions& options);

  // A sequence of `frameCount` frames: figureAt(k) is frame k's figure, cameraAt(k) its camera
  // direction (an orbit turns it; the framing fits the figures of framingSamples() from every
  // direction). `drawn` lists the frames renderFrame will be asked for (empty: all); a frame's
  // framing depends only on its index and the inputs, not on which frames are drawn. Time and
  // memory are linear in frameCount (the atlas needs every frame's label texts).
  Result<SequencePlan> plan(int frameCount, const std::function<Figure(int)>& figureAt,
                            const std::function<Camera(int)>& cameraAt,
                            const RenderOptions& options, std::vector<int> drawn = {});
  // Draws frame `index` of a plan (its figure is figureAt(index)) into `out`, reusing out's
  // pixel buffer when it has the size. What is not marked `moves` is drawn once for all the
  // frames that share a camera.
  Result<void> renderFrame(const SequencePlan& plan, int index, const Figure& figure,
                           RenderedImage& out);

  // Lets go of what is kept for figures no longer drawn: the sequences' static layers (a
  // sequence drawn after it draws its layer again, to the same pixels) and the meshes uploaded
  // for figures that nothing else holds now. The context must be current.
  void trim();

 private:
  explicit Renderer(std::unique_ptr<RendererState> state);
  // renderFrame's work; `layered`: through the static layer (a sequence's frames), else the
  // whole figure drawn straight into the multisampled buffer, in bands of rows when it would
  // be large, and read back whole (a still, which would only pay for a second multisampled
  // buffer and a second pass).
  Result<void> drawFrame(const SequencePlan& plan, int index, const Figure& figure,
                         RenderedImage& out, bool layered);
  std::unique_ptr<RendererState> state_;
};

}  // namespace rotviz::render
