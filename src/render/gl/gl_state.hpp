// What a Renderer keeps on its GL context between frames (private to rotviz::render): the
// shader programs and their uniforms, the unit shapes and the meshes on the GPU, the
// framebuffers, the static layers of the sequences drawn, the label atlas; and the two GL
// helpers the passes share (a colour uniform, a label's glyphs).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "draw_list.hpp"
#include "gl_objects.hpp"
#include "gpu_mesh.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/scene/mesh.hpp"
#include "text.hpp"

namespace rotviz::render {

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

// Each program's uniforms: where its struct keeps a location, and the name in its shaders.
template <typename P>
struct Uniform {
  GLint P::*location;
  const char* name;
};
inline constexpr Uniform<MeshProgram> kMeshUniforms[] = {
    {&MeshProgram::modelView, "uModelView"},
    {&MeshProgram::projection, "uProjection"},
    {&MeshProgram::normalMatrix, "uNormalMatrix"},
    {&MeshProgram::color, "uColor"},
    {&MeshProgram::specular, "uSpecular"}};
inline constexpr Uniform<EdgeProgram> kEdgeUniforms[] = {{&EdgeProgram::modelView, "uModelView"},
                                                         {&EdgeProgram::projection, "uProjection"},
                                                         {&EdgeProgram::viewport, "uViewportPx"},
                                                         {&EdgeProgram::width, "uWidthPx"},
                                                         {&EdgeProgram::color, "uColor"}};
inline constexpr Uniform<TextProgram> kTextUniforms[] = {{&TextProgram::viewport, "uViewportPx"},
                                                         {&TextProgram::atlas, "uAtlas"},
                                                         {&TextProgram::color, "uColor"}};

// `program` linked, with the locations of its `uniforms` looked up.
template <typename P, std::size_t N>
P locateUniforms(Program program, const Uniform<P> (&uniforms)[N]) {
  P out;
  out.program = std::move(program);
  for (const Uniform<P>& u : uniforms) {
    out.*u.location = gl::GetUniformLocation(out.program.id(), u.name);
  }
  return out;
}

void setColor(GLint location, const Color& c);

// Draws a laid-out label with the text program (bound, with its atlas and text buffer): its
// quads scaled by `scale` from the origin (ox, oy) moved by each of `shifts` (one buffer, one
// draw), in `color`.
void drawGlyphs(const LaidOutLabel& layout, float ox, float oy, float scale, const Color& color,
                GLint colorLocation,
                const std::vector<Eigen::Vector2f>& shifts = {Eigen::Vector2f::Zero()});

struct RendererState {
  GlContext& context;
  MeshProgram mesh;
  EdgeProgram edge;
  TextProgram text;
  // The unit shapes, by Shape: the cylinder, the cone, the disc and the sphere.
  std::array<GpuMesh, 4> units;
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

  explicit RendererState(GlContext& c) : context(c) {}

  const GpuMesh& gpuMesh(const std::shared_ptr<const MeshData>& data) {
    auto it = meshes.find(data.get());
    if (it == meshes.end()) {
      it = meshes.emplace(data.get(), std::make_pair(data, upload(*data))).first;
    }
    return it->second.second;
  }

  // A framebuffer with RGBA8 colour and 24-bit depth renderbuffers, `samples` each (0: none).
  static void colorDepthTarget(Framebuffer& target, Renderbuffer& color, Renderbuffer& depth,
                               int width, int height, int samples);

  // One sample means none: GL may round a request for 1 up to the smallest MSAA count (4 on
  // llvmpipe), while 0 gives plain single-sampled storage.
  static int storageSamples(int samples) { return samples <= 1 ? 0 : samples; }

  // The static layer that holds `key` (*drawn true), or a new one for it (*drawn false, to be
  // drawn): kept beside the others while they fit the budget together, else in place of them.
  StaticLayer& staticLayerFor(const StaticLayerKey& key, int width, int height, int samples,
                              bool* drawn);

  // Binds the label atlas on texture unit 0 and the text program for a width×height viewport.
  // `glyphs` are uploaded unless they are `shared`, the atlas uploaded last (a plan's, kept for
  // its frames); a title's own (`shared` null) every time.
  void useTextAtlas(const TextAtlas& glyphs, const std::shared_ptr<const TextAtlas>& shared,
                    int width, int height);

  // Framebuffers of this size and sample count (made again only when those change).
  void ensureFramebuffers(int width, int height, int samples);
};

}  // namespace rotviz::render
