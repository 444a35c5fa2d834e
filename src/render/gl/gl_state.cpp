#include "gl_state.hpp"

#include <algorithm>

namespace rotviz::render {

void setColor(GLint location, const Color& c) {
  gl::Uniform4f(location, c.r, c.g, c.b, c.a);
}

void drawGlyphs(const LaidOutLabel& layout, float ox, float oy, float scale, const Color& color,
                GLint colorLocation, const std::vector<Eigen::Vector2f>& shifts) {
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

void RendererState::colorDepthTarget(Framebuffer& target, Renderbuffer& color, Renderbuffer& depth,
                                     int width, int height, int samples) {
  target = makeFramebuffer();
  color = makeRenderbuffer();
  depth = makeRenderbuffer();
  gl::BindRenderbuffer(GL_RENDERBUFFER, color.id());
  gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  gl::BindRenderbuffer(GL_RENDERBUFFER, depth.id());
  gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  gl::BindFramebuffer(GL_FRAMEBUFFER, target.id());
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
}

RendererState::StaticLayer& RendererState::staticLayerFor(const StaticLayerKey& key, int width,
                                                          int height, int samples, bool* drawn) {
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

void RendererState::useTextAtlas(const TextAtlas& glyphs,
                                 const std::shared_ptr<const TextAtlas>& shared, int width,
                                 int height) {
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

void RendererState::ensureFramebuffers(int width, int height, int samples) {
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

}  // namespace rotviz::render
