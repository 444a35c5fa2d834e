#include "rotviz/render/renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include "draw_list.hpp"
#include "framing.hpp"
#include "geometry.hpp"
#include "gl_objects.hpp"
#include "gpu_mesh.hpp"
#include "label_layout.hpp"
#include "plan.hpp"
#include "readback.hpp"
#include "rotviz/scene/values.hpp"
#include "rotviz_render_embedded.hpp"
#include "shader.hpp"
#include "text.hpp"

namespace rotviz::render {
namespace {

Eigen::Matrix4f toFloat(const Eigen::Matrix4d& m) {
  return m.cast<float>();
}

struct MeshProgram {
  Program program;
  GLint modelView = -1;
  GLint projection = -1;
  GLint normalMatrix = -1;
  GLint color = -1;
  GLint specular = -1;
};
struct EdgeProgram {
  Program program;
  GLint modelView = -1;
  GLint projection = -1;
  GLint viewport = -1;
  GLint width = -1;
  GLint color = -1;
};
struct TextProgram {
  Program program;
  GLint viewport = -1;
  GLint atlas = -1;
  GLint color = -1;
};

void setColor(GLint location, const Color& c) {
  gl::Uniform4f(location, c.r, c.g, c.b, c.a);
}

// Draws a laid-out label with the text program (bound, with its atlas and text buffer): its
// quads scaled by `scale` from the origin (ox, oy) moved by each of `shifts` (one buffer, one
// draw), in `color`.
void drawGlyphs(const LaidOutLabel& layout, float ox, float oy, float scale, const Color& color,
                GLint colorLocation,
                const std::vector<Eigen::Vector2f>& shifts = {Eigen::Vector2f::Zero()}) {
  std::vector<float> vertices;
  vertices.reserve(layout.quads.size() * 24 * shifts.size());
  for (const Eigen::Vector2f& shift : shifts) {
    for (const GlyphQuad& q : layout.quads) {
      const float x0 = ox + shift.x() + q.x0 * scale;
      const float x1 = ox + shift.x() + q.x1 * scale;
      const float y0 = oy + shift.y() + q.y0 * scale;
      const float y1 = oy + shift.y() + q.y1 * scale;
      vertices.insert(vertices.end(), {x0, y0, q.s0, q.t0, x1, y0, q.s1, q.t0, x1, y1, q.s1, q.t1,
                                       x0, y0, q.s0, q.t0, x1, y1, q.s1, q.t1, x0, y1, q.s0, q.t1});
    }
  }
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STREAM_DRAW);
  setColor(colorLocation, color);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size() / 4));
}

}  // namespace

struct Renderer::State {
  GlContext& context;
  MeshProgram mesh;
  EdgeProgram edge;
  TextProgram text;
  GpuMesh cylinder;
  GpuMesh cone;
  GpuMesh disc;
  GpuMesh sphere;
  std::map<const MeshData*, std::pair<std::shared_ptr<const MeshData>, GpuMesh>> meshes;
  // Framebuffers, kept while the size and sample count stay the same.
  int fboWidth = 0;
  int fboHeight = 0;
  int fboSamples = 0;
  Framebuffer msaa;
  Renderbuffer msaaColor;
  Renderbuffer msaaDepth;
  Framebuffer resolved;
  Renderbuffer resolvedColor;
  // What does not move, drawn once per sequence (see renderFrame): colour and depth, with the
  // reference image read back from it. Several are kept, so that sequences drawn in turn (the
  // panels of an animation) each keep theirs, as long as they fit kStaticLayerBytes together.
  struct StaticLayer {
    Framebuffer framebuffer;
    Renderbuffer color;
    Renderbuffer depth;
    StaticLayerKey key;      // what it holds
    image::Image reference;  // its frame without labels, read back (or empty)
    std::size_t bytes = 0;
  };
  static constexpr std::size_t kStaticLayerBytes = std::size_t{256} << 20;
  std::vector<StaticLayer> staticLayers;
  Texture atlas;
  std::shared_ptr<const TextAtlas> uploadedAtlas;
  VertexArray textVao;
  Buffer textVertices;
  std::vector<std::uint8_t> readback;  // reused: fresh pages are slow to touch

  explicit State(GlContext& c) : context(c) {}

  const GpuMesh& gpuMesh(const std::shared_ptr<const MeshData>& data) {
    auto it = meshes.find(data.get());
    if (it == meshes.end()) {
      it = meshes.emplace(data.get(), std::make_pair(data, upload(*data))).first;
    }
    return it->second.second;
  }

  // A framebuffer with RGBA8 colour and 24-bit depth renderbuffers, `samples` each (0: none).
  static void colorDepthTarget(Framebuffer& target, Renderbuffer& color, Renderbuffer& depth,
                               int width, int height, int samples) {
    target = makeFramebuffer();
    color = makeRenderbuffer();
    depth = makeRenderbuffer();
    gl::BindRenderbuffer(GL_RENDERBUFFER, color.id());
    gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    gl::BindRenderbuffer(GL_RENDERBUFFER, depth.id());
    gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width,
                                       height);
    gl::BindFramebuffer(GL_FRAMEBUFFER, target.id());
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
  }

  // One sample means none: GL may round a request for 1 up to the smallest MSAA count (4 on
  // llvmpipe), while 0 gives plain single-sampled storage.
  static int storageSamples(int samples) { return samples <= 1 ? 0 : samples; }

  // The static layer that holds `key` (*drawn true), or a new one for it (*drawn false, to be
  // drawn): kept beside the others while they fit the budget together, else in place of them.
  StaticLayer& staticLayerFor(const StaticLayerKey& key, int width, int height, int samples,
                              bool* drawn) {
    for (StaticLayer& layer : staticLayers) {
      if (layer.key == key) {
        *drawn = true;
        return layer;
      }
    }
    *drawn = false;
    const std::size_t bytes = static_cast<std::size_t>(width) * height *
                              std::max(1, storageSamples(samples)) * 8;  // RGBA8 + depth
    std::size_t kept = 0;
    for (const StaticLayer& layer : staticLayers) {
      kept += layer.bytes;
    }
    if (kept + bytes > kStaticLayerBytes) {
      staticLayers.clear();
    }
    StaticLayer& layer = staticLayers.emplace_back();
    colorDepthTarget(layer.framebuffer, layer.color, layer.depth, width, height,
                     storageSamples(samples));
    layer.key = key;
    layer.bytes = bytes;
    return layer;
  }

  // Binds the label atlas on texture unit 0 and the text program for a width×height viewport.
  // `glyphs` are uploaded unless they are `shared`, the atlas uploaded last (a plan's, kept for
  // its frames); a title's own (`shared` null) every time.
  void useTextAtlas(const TextAtlas& glyphs, const std::shared_ptr<const TextAtlas>& shared,
                    int width, int height) {
    if (!atlas) {
      atlas = makeTexture();
    }
    gl::ActiveTexture(GL_TEXTURE0);
    gl::BindTexture(GL_TEXTURE_2D, atlas.id());
    if (shared == nullptr || uploadedAtlas != shared) {
      gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
      gl::TexImage2D(GL_TEXTURE_2D, 0, GL_R8, glyphs.width(), glyphs.height(), 0, GL_RED,
                     GL_UNSIGNED_BYTE, glyphs.pixels().data());
      uploadedAtlas = shared;
    }
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl::UseProgram(text.program.id());
    gl::Uniform2f(text.viewport, static_cast<float>(width), static_cast<float>(height));
    gl::Uniform1i(text.atlas, 0);
    gl::BindVertexArray(textVao.id());
    gl::BindBuffer(GL_ARRAY_BUFFER, textVertices.id());
  }

  void ensureFramebuffers(int width, int height, int samples) {
    if (width == fboWidth && height == fboHeight && samples == fboSamples) {
      return;
    }
    colorDepthTarget(msaa, msaaColor, msaaDepth, width, height, storageSamples(samples));
    resolved = makeFramebuffer();
    resolvedColor = makeRenderbuffer();
    gl::BindRenderbuffer(GL_RENDERBUFFER, resolvedColor.id());
    gl::RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl::BindFramebuffer(GL_FRAMEBUFFER, resolved.id());
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                resolvedColor.id());
    fboWidth = width;
    fboHeight = height;
    fboSamples = samples;
  }
};

Renderer::Renderer(std::unique_ptr<State> state) : state_(std::move(state)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(GlContext& context) {
  auto state = std::make_unique<State>(context);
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
  State& s = *state;
  s.mesh.program = std::move(mesh).value();
  const GLuint m = s.mesh.program.id();
  s.mesh.modelView = gl::GetUniformLocation(m, "uModelView");
  s.mesh.projection = gl::GetUniformLocation(m, "uProjection");
  s.mesh.normalMatrix = gl::GetUniformLocation(m, "uNormalMatrix");
  s.mesh.color = gl::GetUniformLocation(m, "uColor");
  s.mesh.specular = gl::GetUniformLocation(m, "uSpecular");
  s.edge.program = std::move(edge).value();
  const GLuint e = s.edge.program.id();
  s.edge.modelView = gl::GetUniformLocation(e, "uModelView");
  s.edge.projection = gl::GetUniformLocation(e, "uProjection");
  s.edge.viewport = gl::GetUniformLocation(e, "uViewportPx");
  s.edge.width = gl::GetUniformLocation(e, "uWidthPx");
  s.edge.color = gl::GetUniformLocation(e, "uColor");
  s.text.program = std::move(text).value();
  const GLuint t = s.text.program.id();
  s.text.viewport = gl::GetUniformLocation(t, "uViewportPx");
  s.text.atlas = gl::GetUniformLocation(t, "uAtlas");
  s.text.color = gl::GetUniformLocation(t, "uColor");
  s.cylinder = upload(unitShape(Shape::Cylinder));
  s.cone = upload(unitShape(Shape::Cone));
  s.disc = upload(unitShape(Shape::Disc));
  s.sphere = upload(unitShape(Shape::Sphere));
  s.textVao = makeVertexArray();
  s.textVertices = makeBuffer();
  gl::BindVertexArray(s.textVao.id());
  gl::BindBuffer(GL_ARRAY_BUFFER, s.textVertices.id());
  gl::EnableVertexAttribArray(0);
  gl::VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  gl::EnableVertexAttribArray(1);
  gl::VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                          bufferOffset(2 * sizeof(float)));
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
  State& s = *state_;
  if (width < 1 || height < 1 || width > s.context.maxImageSize() ||
      height > s.context.maxImageSize()) {
    return Error{"text image size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is out of range"};
  }
  Result<CentredText> centred = centredText(text, width, height, fontPx);
  if (!centred) {
    return centred.error();
  }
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
  s.useTextAtlas(centred->atlas, nullptr, width, height);
  drawGlyphs(centred->layout, centred->originX, centred->originY, 1.0f, color, s.text.color);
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
  if (Result<void> drawn = renderFrame(*single, 0, figure, out); !drawn) {
    return drawn.error();
  }
  return out;
}

Result<void> Renderer::renderFrame(const SequencePlan& plan, int index, const Figure& figure,
                                   RenderedImage& out) {
  State& s = *state_;
  const RenderOptions& options = plan.options;
  const int width = options.width;
  const int height = options.height;
  const int supersample = plan.supersample;
  const int msaa = plan.msaa;
  const DrawList list = buildDrawList(figure, plan, index);
  const Framing& framing = *list.framing;
  const std::vector<DrawItem>& items = list.items;
  const std::vector<PlacedLabel>& labels = list.labels;
  out.samples = plan.samples();
  // Each item's surface on the GPU: the unit shapes and meshes kept, the arcs' tubes made afresh.
  std::vector<GpuMesh> tubes;
  tubes.reserve(items.size());
  std::vector<const GpuMesh*> surfaces;
  surfaces.reserve(items.size());
  for (const DrawItem& item : items) {
    switch (item.shape) {
      case Shape::Cylinder:
        surfaces.push_back(&s.cylinder);
        break;
      case Shape::Cone:
        surfaces.push_back(&s.cone);
        break;
      case Shape::Disc:
        surfaces.push_back(&s.disc);
        break;
      case Shape::Sphere:
        surfaces.push_back(&s.sphere);
        break;
      case Shape::Tube:
        tubes.push_back(upload(*item.tube));
        surfaces.push_back(&tubes.back());
        break;
      case Shape::Mesh:
        surfaces.push_back(&s.gpuMesh(item.mesh));
        break;
    }
  }
  const auto gpu = [&](const DrawItem& item) {
    return surfaces[static_cast<std::size_t>(&item - items.data())];
  };

  // Draw.
  const int fboWidth = width * supersample;
  const int fboHeight = height * supersample;
  s.ensureFramebuffers(fboWidth, fboHeight, msaa);
  gl::BindFramebuffer(GL_FRAMEBUFFER, s.msaa.id());
  if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"the " + s.context.backend() + " context cannot make a " +
                 std::to_string(fboWidth) + "x" + std::to_string(fboHeight) + " framebuffer with " +
                 std::to_string(msaa) + " samples"};
  }
  gl::Viewport(0, 0, fboWidth, fboHeight);
  gl::Enable(GL_MULTISAMPLE);
  gl::BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  const Eigen::Matrix4f projection = toFloat(framing.projection);
  const auto drawSurface = [&](const DrawItem& item, const Color& color, float specular) {
    const Eigen::Matrix4d modelView = framing.view * item.model;
    // The cofactor matrix: the inverse transpose times the determinant, which the shader's
    // normalisation divides out; defined also for the singular pose half-way along a mirror
    // path, where the body is flat.
    const Eigen::Matrix3d linear = modelView.block<3, 3>(0, 0);
    Eigen::Matrix3d cofactor;
    cofactor.col(0) = linear.col(1).cross(linear.col(2));
    cofactor.col(1) = linear.col(2).cross(linear.col(0));
    cofactor.col(2) = linear.col(0).cross(linear.col(1));
    const Eigen::Matrix3f normalMatrix = cofactor.cast<float>();
    const Eigen::Matrix4f mv = toFloat(modelView);
    gl::UniformMatrix4fv(s.mesh.modelView, 1, GL_FALSE, mv.data());
    gl::UniformMatrix3fv(s.mesh.normalMatrix, 1, GL_FALSE, normalMatrix.data());
    setColor(s.mesh.color, color);
    gl::Uniform1f(s.mesh.specular, specular);
    // A mirrored model matrix reverses the winding: keep front faces front.
    gl::FrontFace(item.model.block<3, 3>(0, 0).determinant() < 0.0 ? GL_CW : GL_CCW);
    gl::BindVertexArray(gpu(item)->vao.id());
    gl::DrawElements(GL_TRIANGLES, gpu(item)->indexCount, GL_UNSIGNED_INT, nullptr);
  };
  const auto drawEdges = [&](const DrawItem& item) {
    if (!item.outline || gpu(item)->edgeCount == 0) {
      return;
    }
    const Eigen::Matrix4f mv = toFloat(framing.view * item.model);
    gl::UniformMatrix4fv(s.edge.modelView, 1, GL_FALSE, mv.data());
    const Color ink = outlineInk(item);
    setColor(s.edge.color, ink);
    gl::BindVertexArray(gpu(item)->edgeVao.id());
    gl::DrawElements(GL_LINES, gpu(item)->edgeCount, GL_UNSIGNED_INT, nullptr);
  };
  std::vector<const DrawItem*> opaque;
  std::vector<const DrawItem*> translucent;
  for (const DrawItem& item : items) {
    (item.color.a < 1.0f ? translucent : opaque).push_back(&item);
  }
  std::stable_sort(translucent.begin(), translucent.end(),
                   [](const DrawItem* a, const DrawItem* b) { return a->depth > b->depth; });
  const auto useEdgeProgram = [&]() {
    gl::UseProgram(s.edge.program.id());
    gl::UniformMatrix4fv(s.edge.projection, 1, GL_FALSE, projection.data());
    gl::Uniform2f(s.edge.viewport, static_cast<float>(fboWidth), static_cast<float>(fboHeight));
    gl::Uniform1f(s.edge.width,
                  static_cast<float>(options.outlinePx * height / 1200.0 * supersample));
  };

  // Passes 1 and 2: opaque surfaces, pushed back a little so that outlines on them win the
  // depth test, then the outlines.
  const auto drawOpaque = [&](bool moving) {
    gl::Enable(GL_DEPTH_TEST);
    gl::DepthFunc(GL_LEQUAL);
    gl::DepthMask(GL_TRUE);
    gl::Disable(GL_BLEND);
    gl::Disable(GL_CULL_FACE);
    gl::Enable(GL_POLYGON_OFFSET_FILL);
    gl::PolygonOffset(1.0f, 1.0f);
    gl::UseProgram(s.mesh.program.id());
    gl::UniformMatrix4fv(s.mesh.projection, 1, GL_FALSE, projection.data());
    for (const DrawItem* item : opaque) {
      if (item->moves == moving) {
        // A casing shows only its faces turned away from the eye: a rim around its surface.
        // Its band lies about as deep as the vector's axis, where a body's face through the
        // vector (v_f on the body after) lies too: drawn a little nearer, it wins there.
        if (item->casing) {
          gl::Enable(GL_CULL_FACE);
          gl::CullFace(GL_FRONT);
          gl::PolygonOffset(-kCasingOffset, -kCasingOffset);
        }
        drawSurface(*item, item->color, item->specular);
        gl::Disable(GL_CULL_FACE);
        gl::PolygonOffset(1.0f, 1.0f);
      }
    }
    gl::Disable(GL_POLYGON_OFFSET_FILL);
    useEdgeProgram();
    for (const DrawItem* item : opaque) {
      if (item->moves == moving) {
        drawEdges(*item);
      }
    }
  };
  // Pass 4: labels on top, facing the camera.
  const auto drawLabels = [&]() {
    gl::Disable(GL_DEPTH_TEST);
    if (!labels.empty()) {
      s.useTextAtlas(*plan.atlas, plan.atlas, fboWidth, fboHeight);
      for (const PlacedLabel& placedLabel : labels) {
        if (!placedLabel.label->drawn) {
          continue;
        }
        const auto ss = static_cast<float>(supersample);
        // Snap the origin to the pixel grid of the supersampled buffer: crisp, repeatable glyphs.
        const float ox = std::round(static_cast<float>(placedLabel.origin.x()) * ss);
        const float oy = std::round(static_cast<float>(placedLabel.origin.y()) * ss);
        const Color& halo = placedLabel.label->halo;
        if (halo.a > 0.0f) {
          // The halo: the glyphs in its colour where they are and moved by its width to eight
          // sides.
          const float h = static_cast<float>(haloPx(height)) * ss;
          std::vector<Eigen::Vector2f> shifts = {Eigen::Vector2f::Zero()};
          for (int k = 0; k < 8; ++k) {
            const float a = static_cast<float>(k) * 0.785398163f;
            shifts.emplace_back(h * std::cos(a), h * std::sin(a));
          }
          drawGlyphs(placedLabel.layout, ox, oy, ss, halo, s.text.color, shifts);
        }
        drawGlyphs(placedLabel.layout, ox, oy, ss, placedLabel.label->color, s.text.color);
      }
    }
  };
  // What does not move is drawn once into the static layer (colour and depth) and copied at
  // the start of every frame that has the same static part and camera. With the layer comes
  // the reference image: the static part with its hidden lines and translucent surfaces, but
  // no labels, resolved and read back once; a frame then resolves and reads back only the
  // rectangles that its moving items and its labels touch, and takes the rest from the
  // reference. Both give the same bytes as drawing and reading everything (the passes below
  // affect a pixel only where something covers it), and every frame takes the same path, so a
  // frame's pixels do not depend on the frames drawn before it.
  const StaticLayerKey staticKey = list.staticKey(options, fboWidth, fboHeight, msaa);
  bool layerDrawn = false;
  State::StaticLayer& layer = s.staticLayerFor(staticKey, fboWidth, fboHeight, msaa, &layerDrawn);
  if (!layerDrawn) {
    gl::BindFramebuffer(GL_FRAMEBUFFER, layer.framebuffer.id());
    const Color& bg = options.background;
    gl::ClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);  // premultiplied
    gl::ClearDepth(1.0);
    gl::DepthMask(GL_TRUE);
    gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawOpaque(false);
  }

  // The passes after the static layer; without `moving`, only what does not move and no labels.
  const auto drawPasses = [&](bool moving) {
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, layer.framebuffer.id());
    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, s.msaa.id());
    gl::BlitFramebuffer(0, 0, fboWidth, fboHeight, 0, 0, fboWidth, fboHeight,
                        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    gl::BindFramebuffer(GL_FRAMEBUFFER, s.msaa.id());
    if (moving) {
      drawOpaque(true);
    }
    // Pass 2b: the parts of vectors and arcs hidden behind opaque bodies, faint (a technical
    // illustration's hidden lines): drawn where something nearer already is.
    gl::Enable(GL_BLEND);
    gl::DepthMask(GL_FALSE);
    gl::DepthFunc(GL_GREATER);
    gl::UseProgram(s.mesh.program.id());
    gl::UniformMatrix4fv(s.mesh.projection, 1, GL_FALSE, projection.data());
    for (const DrawItem* item : opaque) {
      if (item->xray && !item->emphasised && (moving || !item->moves)) {
        Color ghost = item->color;
        ghost.a = kHiddenAlpha;
        drawSurface(*item, ghost, 0.0f);
      }
    }
    // An emphasised vector's hidden part strong, over its casing's. The casing's faces both
    // ways, so that its rim shows also where a body's face through the vector covers its back
    // half; that darkens the vector where it shows too, which pass 3b draws again at full
    // strength. The vector's faces towards the eye, at its own depth, which the pushed-back
    // fill keeps behind what is stored where it shows.
    for (const bool casing : {true, false}) {
      if (casing) {
        gl::Disable(GL_CULL_FACE);
      } else {
        gl::Enable(GL_CULL_FACE);
        gl::CullFace(GL_BACK);
      }
      for (const DrawItem* item : opaque) {
        if (item->emphasised && item->casing == casing && (moving || !item->moves)) {
          Color ghost = item->color;
          ghost.a = kEmphasisedAlpha;
          drawSurface(*item, ghost, item->specular);
        }
      }
    }
    gl::Disable(GL_CULL_FACE);
    gl::DepthFunc(GL_LEQUAL);
    // Pass 3: translucent surfaces back to front, without writing depth; each body's back
    // faces before its front faces.
    gl::UseProgram(s.mesh.program.id());
    gl::UniformMatrix4fv(s.mesh.projection, 1, GL_FALSE, projection.data());
    gl::Enable(GL_CULL_FACE);
    for (const DrawItem* item : translucent) {
      if (moving || !item->moves) {
        gl::CullFace(GL_FRONT);
        drawSurface(*item, item->color, item->specular);
        gl::CullFace(GL_BACK);
        drawSurface(*item, item->color, item->specular);
      }
    }
    gl::Disable(GL_CULL_FACE);
    gl::FrontFace(GL_CCW);
    useEdgeProgram();
    for (const DrawItem* item : translucent) {
      if (moving || !item->moves) {
        drawEdges(*item);
      }
    }
    // Pass 3b: the vectors and arcs again over the translucent surfaces in front of them,
    // casings first, each where it shows, at the depth (and offset) it was drawn at: a body's
    // film tints them (kOverFilmAlpha) but does not wash them out.
    gl::UseProgram(s.mesh.program.id());
    gl::UniformMatrix4fv(s.mesh.projection, 1, GL_FALSE, projection.data());
    gl::Enable(GL_CULL_FACE);
    gl::Enable(GL_POLYGON_OFFSET_FILL);
    for (const bool casing : {true, false}) {
      gl::CullFace(casing ? GL_FRONT : GL_BACK);
      const float offset = casing ? -kCasingOffset : 1.0f;
      gl::PolygonOffset(offset, offset);
      for (const DrawItem* item : opaque) {
        if ((item->xray || item->casing) && item->casing == casing && (moving || !item->moves)) {
          Color over = item->color;
          over.a = item->emphasised ? kEmphasisedOverFilmAlpha : kOverFilmAlpha;
          drawSurface(*item, over, item->specular);
        }
      }
    }
    gl::Disable(GL_POLYGON_OFFSET_FILL);
    gl::Disable(GL_CULL_FACE);
    gl::FrontFace(GL_CCW);
    if (moving) {
      drawLabels();
    }
    gl::BindVertexArray(0);
  };

  // Resolves the rectangle (x, y, w, h in output pixels, y down) and reads it into `target`.
  const auto resolveInto = [&](const Eigen::AlignedBox2i& rect, image::Image& target) {
    const int x = rect.min().x();
    const int y = rect.min().y();
    const int w = rect.sizes().x();
    const int h = rect.sizes().y();
    const int gx = x * supersample;
    const int gy = (height - y - h) * supersample;  // GL rows go up
    const int gw = w * supersample;
    const int gh = h * supersample;
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, s.msaa.id());
    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolved.id());
    gl::BlitFramebuffer(gx, gy, gx + gw, gy + gh, gx, gy, gx + gw, gy + gh, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, s.resolved.id());
    gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
    s.readback.resize(static_cast<std::size_t>(gw) * gh * 4);
    gl::ReadPixels(gx, gy, gw, gh, GL_RGBA, GL_UNSIGNED_BYTE, s.readback.data());
    toStraightAlpha(s.readback.data(), gw, gh, supersample, target, x, y);
  };

  const bool partial = options.reuseStaticLayer;
  const Eigen::AlignedBox2i whole(Eigen::Vector2i(0, 0), Eigen::Vector2i(width, height));
  if (partial && layer.reference.width != width) {
    drawPasses(false);
    layer.reference = image::Image(width, height);
    resolveInto(whole, layer.reference);
  }
  drawPasses(true);

  // The caller's image is reused when it has the size (fresh pages are slow to touch).
  if (out.image.width != width || out.image.height != height ||
      out.image.rgba.size() != static_cast<std::size_t>(width) * height * 4) {
    out.image = image::Image(width, height);
  }
  if (partial) {
    std::memcpy(out.image.rgba.data(), layer.reference.rgba.data(), layer.reference.rgba.size());
    // What can differ from the reference: the moving items' boxes (their outlines, hidden
    // lines and anti-aliasing within a margin) and the labels' boxes.
    for (const Eigen::AlignedBox2i& rect : mergeRects(list.dirtyBoxes(options), width, height)) {
      resolveInto(rect, out.image);
    }
  } else {
    resolveInto(whole, out.image);
  }
  const GLenum error = gl::GetError();
  if (error != GL_NO_ERROR) {
    return Error{"OpenGL error " + std::to_string(error) + " while rendering"};
  }

  out.view = framing.view;
  out.projection = framing.projection;
  out.anchors = list.anchors(figure, width, height);
  return {};
}

}  // namespace rotviz::render
