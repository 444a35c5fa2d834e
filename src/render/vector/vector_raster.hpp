// A vector page's raster layer (private to rotviz::render; GL-free): a body too detailed to be
// drawn as polygons (more than kMaxVectorMeshTriangles) comes as pixels, the GL renderer's
// picture of the figure without its labels; what is drawn as vectors over it is what the
// detailed bodies do not cover, found against the depth of their nearest surfaces.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <vector>

#include "draw_list.hpp"
#include "rotviz/image/image.hpp"
#include "vector_polygons.hpp"

namespace rotviz::render {

class VectorCanvas;

// Whether the item is a body drawn in the raster layer.
bool rasterBody(const DrawItem& item);

// The view-space depth (z, larger nearer) of the nearest surface of the figure's raster bodies
// at each pixel of a width×height image, made by rasterising their triangles.
class DepthMap {
 public:
  DepthMap(const DrawList& list, const Framing& framing, int width, int height);
  // Whether a raster body lies in front of the view-space point `p` (by more than a hair).
  [[nodiscard]] bool covers(const Eigen::Vector3d& p) const;
  // Whether a raster body lies in front of the view-space triangle `t` at any pixel of it.
  [[nodiscard]] bool coversSome(const std::array<Eigen::Vector3d, 3>& t) const;

 private:
  [[nodiscard]] Eigen::Vector2d pixelOf(const Eigen::Vector3d& view) const;
  Eigen::Matrix4d projection_;
  int width_;
  int height_;
  double tolerance_ = 0.0;
  std::vector<float> nearest_;  // -inf: no body there
  Eigen::AlignedBox2d drawn_;   // the pixels with a body
};

// The parts of `polygon` (view space) that no raster body covers: the polygon itself when no
// pixel of it is covered, none when all its corners and middle are, else its triangles halved
// along their longest side until they are a few pixels across, each kept by its middle. `covered`
// is set when any part is left out.
std::vector<FlatPolygon> uncoveredParts(
    const FlatPolygon& polygon, const DepthMap& depth,
    const std::function<Eigen::Vector2d(const Eigen::Vector3d&)>& toScreen, bool& covered);

// Paints the raster layer's picture with its top left corner at `offset` (pixels of the page)
// and a pixel `scale` points wide, cut to what is not transparent in it (so that a cropped
// page's ink is the figure's, not the picture's box).
void paintRaster(VectorCanvas& canvas, const image::Image& raster, const Eigen::Vector2d& offset,
                 double scale);

}  // namespace rotviz::render
