// The GL passes that draw a frame's draw list (private to rotviz::render): opaque surfaces and
// their outlines (into the static layer for what does not move, then for what moves); the parts
// of vectors hidden behind bodies, faint; translucent surfaces back to front; the vectors again
// over the films in front of them; the labels. Then the read-back of a rectangle.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "draw_list.hpp"
#include "gl_state.hpp"
#include "gpu_mesh.hpp"
#include "plan.hpp"
#include "rotviz/image/image.hpp"

namespace rotviz::render {

class FramePasses {
 public:
  // The draw list's surfaces put on the GPU (the unit shapes and meshes `state` keeps, the arcs'
  // tubes made afresh), for a framebuffer of the plan's size times its supersampling.
  FramePasses(RendererState& state, const SequencePlan& plan, const DrawList& list);

  [[nodiscard]] int fboWidth() const { return fboWidth_; }
  [[nodiscard]] int fboHeight() const { return fboHeight_; }

  // Passes 1 and 2: the opaque surfaces that move (or do not), pushed back a little so that
  // outlines on them win the depth test, then their outlines; into the bound framebuffer.
  void drawOpaque(bool moving);
  // The passes after the static layer (its colour and depth copied from `layer` into the
  // multisampled framebuffer first, unless `layer` is that framebuffer: a still's, drawn into
  // it); without `moving`, only what does not move and no labels. With `within` (output
  // pixels, y down), only its pixels are copied and drawn (GL's scissor): they are the pixels
  // the whole frame's passes draw there.
  void drawPasses(const Framebuffer& layer, bool moving,
                  const std::optional<Eigen::AlignedBox2i>& within = std::nullopt);
  // Resolves the rectangle (x, y, w, h in output pixels, y down) and reads it into `target`.
  // The rectangle lies in the band the framebuffer holds (see drawBand).
  void resolveInto(const Eigen::AlignedBox2i& rect, image::Image& target);
  // The framebuffer holds the frame's rows from `glRow` up (GL counts rows from the bottom, in
  // samples of the supersampled frame): the viewport stays the whole frame's, moved down by
  // `glRow`, so that every pass draws the same pixels as into a whole-frame buffer.
  void drawBand(int glRow);

 private:
  [[nodiscard]] const GpuMesh& gpu(const DrawItem& item) const;
  void drawSurface(const DrawItem& item, const Color& color, float specular);
  void drawEdges(const DrawItem& item);
  void useMeshProgram();
  void useEdgeProgram();
  void drawLabels();
  // A rectangle of output pixels (y down) in the framebuffer's samples (GL's x, y, w, h: rows
  // up, from the band's first row).
  [[nodiscard]] Eigen::Vector4i samplesOf(const Eigen::AlignedBox2i& rect) const;

  RendererState& s_;
  const SequencePlan& plan_;
  const DrawList& list_;
  int fboWidth_;
  int fboHeight_;
  int bandRow_ = 0;  // the frame's GL row at the framebuffer's first row
  Eigen::Matrix4f projection_;
  std::vector<GpuMesh> tubes_;
  std::vector<const GpuMesh*> surfaces_;  // each item's, in the list's order
  std::vector<const DrawItem*> opaque_;
  std::vector<const DrawItem*> translucent_;  // back to front
};

}  // namespace rotviz::render
