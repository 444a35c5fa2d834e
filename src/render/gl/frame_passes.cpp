#include "frame_passes.hpp"

#include <algorithm>
#include <cmath>

#include "readback.hpp"

namespace rotviz::render {

FramePasses::FramePasses(RendererState& state, const SequencePlan& plan, const DrawList& list)
    : s_(state),
      plan_(plan),
      list_(list),
      fboWidth_(plan.options.width * plan.supersample),
      fboHeight_(plan.options.height * plan.supersample),
      projection_(list.framing->projection.cast<float>()) {
  const std::vector<DrawItem>& items = list.items;
  tubes_.reserve(items.size());
  surfaces_.reserve(items.size());
  for (const DrawItem& item : items) {
    if (item.shape == Shape::Tube) {
      tubes_.push_back(upload(*item.tube));
      surfaces_.push_back(&tubes_.back());
    } else if (item.shape == Shape::Mesh) {
      surfaces_.push_back(&s_.gpuMesh(item.mesh));
    } else {
      surfaces_.push_back(&s_.units.at(static_cast<std::size_t>(item.shape)));
    }
  }
  for (const DrawItem& item : items) {
    (item.color.a < 1.0f ? translucent_ : opaque_).push_back(&item);
  }
  std::stable_sort(translucent_.begin(), translucent_.end(),
                   [](const DrawItem* a, const DrawItem* b) { return a->depth > b->depth; });
}

const GpuMesh& FramePasses::gpu(const DrawItem& item) const {
  return *surfaces_[static_cast<std::size_t>(&item - list_.items.data())];
}

void FramePasses::drawSurface(const DrawItem& item, const Color& color, float specular) {
  const Eigen::Matrix4d modelView = list_.framing->view * item.model;
  // The cofactor matrix: the inverse transpose times the determinant, which the shader's
  // normalisation divides out; defined also for the singular pose half-way along a mirror
  // path, where the body is flat.
  const Eigen::Matrix3d linear = modelView.block<3, 3>(0, 0);
  Eigen::Matrix3d cofactor;
  cofactor.col(0) = linear.col(1).cross(linear.col(2));
  cofactor.col(1) = linear.col(2).cross(linear.col(0));
  cofactor.col(2) = linear.col(0).cross(linear.col(1));
  const Eigen::Matrix3f normalMatrix = cofactor.cast<float>();
  const Eigen::Matrix4f mv = modelView.cast<float>();
  gl::UniformMatrix4fv(s_.mesh.modelView, 1, GL_FALSE, mv.data());
  gl::UniformMatrix3fv(s_.mesh.normalMatrix, 1, GL_FALSE, normalMatrix.data());
  setColor(s_.mesh.color, color);
  gl::Uniform1f(s_.mesh.specular, specular);
  // A mirrored model matrix reverses the winding: keep front faces front.
  gl::FrontFace(item.model.block<3, 3>(0, 0).determinant() < 0.0 ? GL_CW : GL_CCW);
  gl::BindVertexArray(gpu(item).vao.id());
  gl::DrawElements(GL_TRIANGLES, gpu(item).indexCount, GL_UNSIGNED_INT, nullptr);
}

void FramePasses::drawEdges(const DrawItem& item) {
  if (!item.outline || gpu(item).edgeCount == 0) {
    return;
  }
  const Eigen::Matrix4f mv = (list_.framing->view * item.model).cast<float>();
  gl::UniformMatrix4fv(s_.edge.modelView, 1, GL_FALSE, mv.data());
  setColor(s_.edge.color, outlineInk(item));
  gl::BindVertexArray(gpu(item).edgeVao.id());
  gl::DrawElements(GL_LINES, gpu(item).edgeCount, GL_UNSIGNED_INT, nullptr);
}

void FramePasses::useMeshProgram() {
  gl::UseProgram(s_.mesh.program.id());
  gl::UniformMatrix4fv(s_.mesh.projection, 1, GL_FALSE, projection_.data());
}

void FramePasses::useEdgeProgram() {
  gl::UseProgram(s_.edge.program.id());
  gl::UniformMatrix4fv(s_.edge.projection, 1, GL_FALSE, projection_.data());
  gl::Uniform2f(s_.edge.viewport, static_cast<float>(fboWidth_), static_cast<float>(fboHeight_));
  gl::Uniform1f(s_.edge.width, static_cast<float>(plan_.options.outlinePx * plan_.options.height /
                                                  1200.0 * plan_.supersample));
}

void FramePasses::drawOpaque(bool moving) {
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LEQUAL);
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_BLEND);
  gl::Disable(GL_CULL_FACE);
  gl::Enable(GL_POLYGON_OFFSET_FILL);
  gl::PolygonOffset(1.0f, 1.0f);
  useMeshProgram();
  int discs = 0;  // the opaque discs before this one, static and moving alike
  for (const DrawItem* item : opaque_) {
    const bool disc = item->shape == Shape::Disc;
    discs += disc ? 1 : 0;
    if (item->moves == moving) {
      // A casing shows only its faces turned away from the eye: a rim around its surface.
      // Its band lies about as deep as the vector's axis, where a body's face through the
      // vector (v_f on the body after) lies too: drawn a little nearer, it wins there.
      if (item->casing) {
        gl::Enable(GL_CULL_FACE);
        gl::CullFace(GL_FRONT);
        gl::PolygonOffset(-kCasingOffset, -kCasingOffset);
      }
      // A disc lying in the plane of a face or of an earlier disc wins there, as the later of
      // two coplanar polygons does in the vector output: each disc a little nearer than the
      // bodies and than the discs before it (their tessellations' depths round either way, and
      // left stripes of both).
      if (disc) {
        gl::PolygonOffset(1.0f, 1.0f - kDiscOffsetStep * static_cast<float>(discs));
      }
      drawSurface(*item, item->color, item->specular);
      gl::Disable(GL_CULL_FACE);
      gl::PolygonOffset(1.0f, 1.0f);
    }
  }
  gl::Disable(GL_POLYGON_OFFSET_FILL);
  useEdgeProgram();
  for (const DrawItem* item : opaque_) {
    if (item->moves == moving) {
      drawEdges(*item);
    }
  }
}

// Pass 4: labels on top, facing the camera.
void FramePasses::drawLabels() {
  gl::Disable(GL_DEPTH_TEST);
  if (list_.labels.empty()) {
    return;
  }
  s_.useTextAtlas(*plan_.atlas, plan_.atlas, fboWidth_, fboHeight_);
  const auto ss = static_cast<float>(plan_.supersample);
  for (const PlacedLabel& placedLabel : list_.labels) {
    if (!placedLabel.label->drawn) {
      continue;
    }
    // Snap the origin to the pixel grid of the supersampled buffer: crisp, repeatable glyphs.
    const float ox = std::round(static_cast<float>(placedLabel.origin.x()) * ss);
    const float oy = std::round(static_cast<float>(placedLabel.origin.y()) * ss);
    const Color& halo = placedLabel.label->halo;
    if (halo.a > 0.0f) {
      // The halo: the glyphs in its colour where they are and moved by its width to eight
      // sides.
      const float h = static_cast<float>(haloPx(plan_.options.height)) * ss;
      std::vector<Eigen::Vector2f> shifts = {Eigen::Vector2f::Zero()};
      for (int k = 0; k < 8; ++k) {
        const float a = static_cast<float>(k) * 0.785398163f;
        shifts.emplace_back(h * std::cos(a), h * std::sin(a));
      }
      drawGlyphs(placedLabel.layout, ox, oy, ss, halo, s_.text.color, shifts);
    }
    drawGlyphs(placedLabel.layout, ox, oy, ss, placedLabel.label->color, s_.text.color);
  }
}

Eigen::Vector4i FramePasses::samplesOf(const Eigen::AlignedBox2i& rect) const {
  const int supersample = plan_.supersample;
  const int gy = (plan_.options.height - rect.max().y()) * supersample - bandRow_;
  return {rect.min().x() * supersample, gy, rect.sizes().x() * supersample,
          rect.sizes().y() * supersample};
}

void FramePasses::drawPasses(const Framebuffer& layer, bool moving,
                             const std::optional<Eigen::AlignedBox2i>& within) {
  Eigen::Vector4i copied(0, 0, fboWidth_, fboHeight_);
  if (within) {
    copied = samplesOf(*within);
    gl::Enable(GL_SCISSOR_TEST);
    gl::Scissor(copied[0], copied[1], copied[2], copied[3]);
  }
  if (layer.id() != s_.msaa.id()) {
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, layer.id());
    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, s_.msaa.id());
    const int x1 = copied[0] + copied[2];
    const int y1 = copied[1] + copied[3];
    gl::BlitFramebuffer(copied[0], copied[1], x1, y1, copied[0], copied[1], x1, y1,
                        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  }
  gl::BindFramebuffer(GL_FRAMEBUFFER, s_.msaa.id());
  if (moving) {
    drawOpaque(true);
  }
  const auto drawn = [moving](const DrawItem* item) { return moving || !item->moves; };
  // Pass 2b: the parts of vectors and arcs hidden behind opaque bodies, faint (a technical
  // illustration's hidden lines): drawn where something nearer already is.
  gl::Enable(GL_BLEND);
  gl::DepthMask(GL_FALSE);
  gl::DepthFunc(GL_GREATER);
  useMeshProgram();
  for (const DrawItem* item : opaque_) {
    if (item->xray && !item->emphasised && drawn(item)) {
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
    for (const DrawItem* item : opaque_) {
      if (item->emphasised && item->casing == casing && drawn(item)) {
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
  useMeshProgram();
  gl::Enable(GL_CULL_FACE);
  for (const DrawItem* item : translucent_) {
    if (drawn(item)) {
      gl::CullFace(GL_FRONT);
      drawSurface(*item, item->color, item->specular);
      gl::CullFace(GL_BACK);
      drawSurface(*item, item->color, item->specular);
    }
  }
  gl::Disable(GL_CULL_FACE);
  gl::FrontFace(GL_CCW);
  useEdgeProgram();
  for (const DrawItem* item : translucent_) {
    if (drawn(item)) {
      drawEdges(*item);
    }
  }
  // Pass 3b: the vectors and arcs again over the translucent surfaces in front of them,
  // casings first, each where it shows, at the depth (and offset) it was drawn at: a body's
  // film tints them (kOverFilmAlpha) but does not wash them out.
  useMeshProgram();
  gl::Enable(GL_CULL_FACE);
  gl::Enable(GL_POLYGON_OFFSET_FILL);
  for (const bool casing : {true, false}) {
    gl::CullFace(casing ? GL_FRONT : GL_BACK);
    const float offset = casing ? -kCasingOffset : 1.0f;
    gl::PolygonOffset(offset, offset);
    for (const DrawItem* item : opaque_) {
      if ((item->xray || item->casing) && item->casing == casing && drawn(item)) {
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
  gl::Disable(GL_SCISSOR_TEST);
}

void FramePasses::resolveInto(const Eigen::AlignedBox2i& rect, image::Image& target) {
  const int supersample = plan_.supersample;
  const int x = rect.min().x();
  const int y = rect.min().y();
  const int h = rect.sizes().y();
  const Eigen::Vector4i samples = samplesOf(rect);
  const int gx = samples[0];
  const int gy = samples[1];
  const int gw = samples[2];
  const int gh = samples[3];
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, s_.msaa.id());
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, s_.resolved.id());
  gl::BlitFramebuffer(gx, gy, gx + gw, gy + gh, gx, gy, gx + gw, gy + gh, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, s_.resolved.id());
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  // Read back in bands of rows, top first, so that the copy is a few MiB, not a second image
  // (4 bytes a pixel: 133 MB of an 8K still).
  constexpr std::size_t kBandBytes = std::size_t{4} << 20;
  const int bandRows =
      std::max(1, static_cast<int>(kBandBytes / (static_cast<std::size_t>(gw) * 4 * supersample)));
  s_.readback.resize(static_cast<std::size_t>(gw) * std::min(h, bandRows) * supersample * 4);
  for (int top = 0; top < h; top += bandRows) {
    const int rows = std::min(bandRows, h - top);
    gl::ReadPixels(gx, gy + (h - top - rows) * supersample, gw, rows * supersample, GL_RGBA,
                   GL_UNSIGNED_BYTE, s_.readback.data());
    toStraightAlpha(s_.readback.data(), gw, rows * supersample, supersample, target, x, y + top);
  }
}

void FramePasses::drawBand(int glRow) {
  bandRow_ = glRow;
  gl::Viewport(0, -glRow, fboWidth_, fboHeight_);
}

}  // namespace rotviz::render
