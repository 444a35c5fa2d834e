#include "rotviz/render/renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include "draw_list.hpp"
#include "frame_passes.hpp"
#include "framing.hpp"
#include "geometry.hpp"
#include "gl_objects.hpp"
#include "gl_state.hpp"
#include "gpu_mesh.hpp"
#include "label_layout.hpp"
#include "plan.hpp"
#include "readback.hpp"
#include "rotviz/scene/values.hpp"
#include "rotviz_render_gl_embedded.hpp"
#include "shader.hpp"
#include "text.hpp"

namespace rotviz::render {
Renderer::Renderer(std::unique_ptr<RendererState> state) : state_(std::move(state)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(GlContext& context) {
  auto state = std::make_unique<RendererState>(context);
  const auto source = [](const char* file, std::string_view text) {
    return ShaderSource{file, text};
  };
  Result<Program> mesh = buildProgram(source("shaders/mesh.vert", embedded::meshVert()), {},
                                      source("shaders/mesh.frag", embedded::meshFrag()));
  if (!mesh) {
    return mesh.error();
  }
  Result<Program> edge = buildProgram(source("shaders/edge.vert", embedded::edgeVert()),
                                      source("shaders/edge.geom", embedded::edgeGeom()),
                                      source("shaders/edge.frag", embedded::edgeFrag()));
  if (!edge) {
    return edge.error();
  }
  Result<Program> text = buildProgram(source("shaders/text.vert", embedded::textVert()), {},
                                      source("shaders/text.frag", embedded::textFrag()));
  if (!text) {
    return text.error();
  }
  RendererState& s = *state;
  s.mesh = locateUniforms(std::move(mesh).value(), kMeshUniforms);
  s.edge = locateUniforms(std::move(edge).value(), kEdgeUniforms);
  s.text = locateUniforms(std::move(text).value(), kTextUniforms);
  for (const Shape shape : {Shape::Cylinder, Shape::Cone, Shape::Disc, Shape::Sphere}) {
    s.units.at(static_cast<std::size_t>(shape)) = upload(unitShape(shape));
  }
  s.textVao = makeVertexArray();
  s.textVertices = makeBuffer();
  gl::BindVertexArray(s.textVao.id());
  interleavedFloats(s.textVertices, {2, 2}, 2);  // position, atlas coordinates
  gl::BindVertexArray(0);
  const GLenum error = gl::GetError();
  if (error != GL_NO_ERROR) {
    return Error{"OpenGL error " + std::to_string(error) + " while setting up the renderer"};
  }
  return std::unique_ptr<Renderer>(new Renderer(std::move(state)));
}

Result<SequencePlan> Renderer::plan(int frameCount, const std::function<Figure(int)>& figureAt,
                                    const std::function<Camera(int)>& cameraAt,
                                    const RenderOptions& options, std::vector<int> drawn) {
  const GlContext& context = state_->context;
  return planSequence(
      ContextLimits{context.maxImageSize(), context.maxSamples(), context.backend()}, frameCount,
      figureAt, cameraAt, options, std::move(drawn));
}

Result<image::Image> Renderer::renderText(const std::string& text, int width, int height,
                                          double fontPx, const Color& color,
                                          const Color& background) {
  RendererState& s = *state_;
  if (width < 1 || height < 1 || width > s.context.maxImageSize() ||
      height > s.context.maxImageSize()) {
    return Error{"text image size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is out of range"};
  }
  ROTVIZ_TRY_ASSIGN(CentredText centred, centredText(text, width, height, fontPx));
  const int msaa = std::min(4, s.context.maxSamples());
  s.ensureFramebuffers(width, height, msaa);
  gl::BindFramebuffer(GL_FRAMEBUFFER, s.msaa.id());
  gl::Viewport(0, 0, width, height);
  gl::ClearColor(background.r * background.a, background.g * background.a,
                 background.b * background.a, background.a);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl::Disable(GL_DEPTH_TEST);
  gl::Disable(GL_CULL_FACE);
  gl::Enable(GL_BLEND);
  gl::BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  s.useTextAtlas(centred.atlas, nullptr, width, height);
  drawGlyphs(centred.layout, centred.originX, centred.originY, 1.0f, color, s.text.color);
  gl::BindVertexArray(0);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, s.msaa.id());
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolved.id());
  gl::BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, s.resolved.id());
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  s.readback.resize(static_cast<std::size_t>(width) * height * 4);
  gl::ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, s.readback.data());
  const GLenum error = gl::GetError();
  if (error != GL_NO_ERROR) {
    return Error{"OpenGL error " + std::to_string(error) + " while drawing text"};
  }
  image::Image out(width, height);
  toStraightAlpha(s.readback.data(), width, height, 1, out, 0, 0);
  return out;
}

Result<RenderedImage> Renderer::render(const Figure& figure, const RenderOptions& options) {
  Result<SequencePlan> single = plan(
      1, [&](int) { return figure; }, [&](int) { return options.camera; }, options);
  if (!single) {
    return single.error();
  }
  RenderedImage out;
  const Result<void> drawn = drawFrame(*single, 0, figure, out, false);
  trim();
  ROTVIZ_TRY(drawn);
  return out;
}

void Renderer::trim() {
  RendererState& s = *state_;
  s.staticLayers.clear();
  std::erase_if(s.meshes, [](const auto& entry) { return entry.second.first.use_count() == 1; });
}

Result<void> Renderer::renderFrame(const SequencePlan& plan, int index, const Figure& figure,
                                   RenderedImage& out) {
  return drawFrame(plan, index, figure, out, true);
}

namespace {

// A still's multisampled colour and depth hold at most this many bytes: a larger frame is drawn
// in bands of rows, each into the same band-sized buffers (4× multisampling alone would take
// 32 bytes a pixel of the frame, 1.06 GB at 7680×4320).
constexpr std::size_t kStillBufferBytes = std::size_t{32} << 20;

void clearAndDrawStatic(FramePasses& passes, const Framebuffer& target, const Color& bg) {
  gl::BindFramebuffer(GL_FRAMEBUFFER, target.id());
  gl::ClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);  // premultiplied
  gl::ClearDepth(1.0);
  gl::DepthMask(GL_TRUE);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  passes.drawOpaque(false);
}

Result<void> framebufferComplete(const RendererState& s, int width, int height, int msaa) {
  if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"the " + s.context.backend() + " context cannot make a " + std::to_string(width) +
                 "x" + std::to_string(height) + " framebuffer with " + std::to_string(msaa) +
                 " samples"};
  }
  return {};
}

void setUpPasses(int width, int height) {
  gl::Viewport(0, 0, width, height);
  gl::Enable(GL_MULTISAMPLE);
  gl::BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

// A still: every pass drawn straight into the multisampled buffer, band by band from the top.
// Each band's viewport is the whole frame's, moved (FramePasses::drawBand), so that it draws the
// whole frame's pixels, but for an edge sample here and there that the finer rounding of its
// smaller window coordinates turns (docs/architecture.md); the rows a band holds beyond its
// share are drawn and not read.
Result<void> drawStill(RendererState& s, FramePasses& passes, const SequencePlan& plan,
                       image::Image& out) {
  const int width = plan.options.width;
  const int height = plan.options.height;
  const int ss = plan.supersample;
  const std::size_t rowBytes = static_cast<std::size_t>(passes.fboWidth()) * ss *
                               std::max(1, RendererState::storageSamples(plan.msaa)) * 8;
  const int most = static_cast<int>(
      std::clamp<std::size_t>(kStillBufferBytes / rowBytes, 1, static_cast<std::size_t>(height)));
  const int bands = (height + most - 1) / most;
  const int bandRows = (height + bands - 1) / bands;
  s.ensureFramebuffers(passes.fboWidth(), bandRows * ss, plan.msaa);
  gl::BindFramebuffer(GL_FRAMEBUFFER, s.msaa.id());
  ROTVIZ_TRY(framebufferComplete(s, passes.fboWidth(), bandRows * ss, plan.msaa));
  setUpPasses(passes.fboWidth(), bandRows * ss);
  for (int top = 0; top < height; top += bandRows) {
    const int rows = std::min(bandRows, height - top);
    passes.drawBand((height - top - rows) * ss);
    clearAndDrawStatic(passes, s.msaa, plan.options.background);
    passes.drawPasses(s.msaa, true);
    passes.resolveInto(
        Eigen::AlignedBox2i(Eigen::Vector2i(0, top), Eigen::Vector2i(width, top + rows)), out);
  }
  return {};
}

// A sequence's frame. What does not move is drawn once into the static layer (colour and depth)
// and copied at the start of every frame that has the same static part and camera. With the
// layer comes the reference image: the static part with its hidden lines and translucent
// surfaces, but no labels, resolved and read back once; a frame then draws, resolves and reads
// back only the rectangles that its moving items and its labels touch, and takes the rest from
// the reference. Both give the same bytes as drawing and reading everything (the passes below
// affect a pixel only where something covers it, and the scissor only leaves pixels out), and
// every frame takes the same path, so a frame's pixels do not depend on the frames drawn before
// it. The layer's copy is exact (the same samples), so a still drawn whole, without it, has the
// same pixels too (one drawn in bands differs at a few edge samples: see drawStill).
Result<void> drawLayered(RendererState& s, FramePasses& passes, const SequencePlan& plan,
                         const DrawList& list, image::Image& out) {
  const RenderOptions& options = plan.options;
  const int fboWidth = passes.fboWidth();
  const int fboHeight = passes.fboHeight();
  s.ensureFramebuffers(fboWidth, fboHeight, plan.msaa);
  gl::BindFramebuffer(GL_FRAMEBUFFER, s.msaa.id());
  ROTVIZ_TRY(framebufferComplete(s, fboWidth, fboHeight, plan.msaa));
  setUpPasses(fboWidth, fboHeight);
  const Eigen::AlignedBox2i whole(Eigen::Vector2i(0, 0),
                                  Eigen::Vector2i(options.width, options.height));
  const StaticLayerKey staticKey = list.staticKey(options, fboWidth, fboHeight, plan.msaa);
  bool layerDrawn = false;
  RendererState::StaticLayer& layer =
      s.staticLayerFor(staticKey, fboWidth, fboHeight, plan.msaa, &layerDrawn);
  if (!layerDrawn) {
    clearAndDrawStatic(passes, layer.framebuffer, options.background);
  }
  const bool partial = options.reuseStaticLayer;
  if (partial && layer.reference.width != options.width) {
    passes.drawPasses(layer.framebuffer, false);
    layer.reference = image::Image(options.width, options.height);
    passes.resolveInto(whole, layer.reference);
  }
  if (!partial) {
    passes.drawPasses(layer.framebuffer, true);
    passes.resolveInto(whole, out);
    return {};
  }
  std::memcpy(out.rgba.data(), layer.reference.rgba.data(), layer.reference.rgba.size());
  // What can differ from the reference: the moving items' boxes (their outlines, hidden lines
  // and anti-aliasing within a margin) and the labels' boxes. Only they are copied from the
  // layer, drawn (GL's scissor) and read back, each on its own: one box round them all would
  // draw more (measured: 8 % slower on the default animation).
  for (const Eigen::AlignedBox2i& rect :
       mergeRects(list.dirtyBoxes(options), options.width, options.height)) {
    passes.drawPasses(layer.framebuffer, true, rect);
    passes.resolveInto(rect, out);
  }
  return {};
}

}  // namespace

Result<void> Renderer::drawFrame(const SequencePlan& plan, int index, const Figure& figure,
                                 RenderedImage& out, bool layered) {
  RendererState& s = *state_;
  const int width = plan.options.width;
  const int height = plan.options.height;
  const DrawList list = buildDrawList(figure, plan, index);
  out.samples = plan.samples();
  FramePasses passes(s, plan, list);
  // The caller's image is reused when it has the size (fresh pages are slow to touch).
  if (out.image.width != width || out.image.height != height ||
      out.image.rgba.size() != static_cast<std::size_t>(width) * height * 4) {
    out.image = image::Image(width, height);
  }
  ROTVIZ_TRY(layered ? drawLayered(s, passes, plan, list, out.image)
                     : drawStill(s, passes, plan, out.image));
  const GLenum error = gl::GetError();
  if (error != GL_NO_ERROR) {
    return Error{"OpenGL error " + std::to_string(error) + " while rendering"};
  }
  out.view = list.framing->view;
  out.projection = list.framing->projection;
  out.anchors = list.anchors(figure, width, height);
  return {};
}

}  // namespace rotviz::render
