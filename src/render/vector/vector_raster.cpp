#include "vector_raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "rotviz/render/vector.hpp"
#include "vector_canvas.hpp"

namespace rotviz::render {
namespace {

// Parts are halved until they are at most this many pixels across.
constexpr double kPartPx = 3.0;
// And at most this many times (a part of 2^-12 of a polygon is under a pixel in any figure).
constexpr int kMaxHalvings = 12;

// Calls `at(x, y, z)` for each pixel of a width×height image whose middle is within half a
// pixel of the screen triangle `s` (so that neighbours leave no cracks), with the view depth
// `z` of its corners interpolated there; stops when `at` returns true.
template <typename F>
void forEachPixel(const std::array<Eigen::Vector2d, 3>& s, const std::array<double, 3>& z,
                  int width, int height, const F& at) {
  const double area = (s[1] - s[0]).x() * (s[2] - s[0]).y() - (s[1] - s[0]).y() * (s[2] - s[0]).x();
  if (std::abs(area) < 1e-12) {
    return;
  }
  const int x0 =
      std::max(0, static_cast<int>(std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
  const int x1 =
      std::min(width - 1, static_cast<int>(std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
  const int y0 =
      std::max(0, static_cast<int>(std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
  const int y1 =
      std::min(height - 1, static_cast<int>(std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
  const double slack = 0.75 / std::sqrt(std::abs(area));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      // Barycentric weights.
      const auto edge = [&](int a, int b) {
        return ((s[b] - s[a]).x() * (p - s[a]).y() - (s[b] - s[a]).y() * (p - s[a]).x()) / area;
      };
      const double w0 = edge(1, 2);
      const double w1 = edge(2, 0);
      const double w2 = edge(0, 1);
      if (w0 < -slack || w1 < -slack || w2 < -slack) {
        continue;
      }
      const double c0 = std::max(w0, 0.0);
      const double c1 = std::max(w1, 0.0);
      const double c2 = std::max(w2, 0.0);
      if (at(x, y, (c0 * z[0] + c1 * z[1] + c2 * z[2]) / (c0 + c1 + c2))) {
        return;
      }
    }
  }
}

}  // namespace

bool needsRasterLayer(const Figure& figure) {
  return std::any_of(figure.meshes.begin(), figure.meshes.end(), [](const MeshInstance& m) {
    return m.mesh && m.mesh->triangleCount() > kMaxVectorMeshTriangles;
  });
}

bool translucentPartsAreVectors(const Figure& figure) {
  return std::none_of(figure.meshes.begin(), figure.meshes.end(), [](const MeshInstance& m) {
    return m.mesh && m.mesh->triangleCount() > kMaxVectorMeshTriangles && m.color.a < 1.0f;
  });
}

Figure rasterLayerFigure(const Figure& figure) {
  Figure layer = figure;
  for (Label& label : layer.labels) {
    label.drawn = false;
  }
  if (translucentPartsAreVectors(figure)) {
    std::erase_if(layer.meshes, [](const MeshInstance& m) {
      return m.color.a < 1.0f && !(m.mesh && m.mesh->triangleCount() > kMaxVectorMeshTriangles);
    });
    std::erase_if(layer.discs, [](const Disc& d) { return d.color.a < 1.0f; });
    std::erase_if(layer.arrows, [](const Arrow& a) { return a.color.a < 1.0f; });
    std::erase_if(layer.arcs, [](const Arc& a) { return a.color.a < 1.0f; });
    std::erase_if(layer.points, [](const Point& p) { return p.color.a < 1.0f; });
  }
  return layer;
}

bool rasterBody(const DrawItem& item) {
  return item.shape == Shape::Mesh && item.mesh &&
         item.mesh->triangleCount() > kMaxVectorMeshTriangles;
}

DepthMap::DepthMap(const DrawList& list, const Framing& framing, int width, int height)
    : projection_(framing.projection),
      width_(width),
      height_(height),
      nearest_(static_cast<std::size_t>(width) * height, -std::numeric_limits<float>::infinity()) {
  double extent = 1.0;
  for (const DrawItem& item : list.items) {
    if (!rasterBody(item)) {
      continue;
    }
    const Eigen::Matrix4d modelView = framing.view * item.model;
    std::vector<Eigen::Vector3d> view;
    view.reserve(item.mesh->positions.size());
    for (const Eigen::Vector3f& p : item.mesh->positions) {
      view.emplace_back((modelView * p.cast<double>().homogeneous()).head<3>());
      extent = std::max(extent, view.back().norm());
    }
    const std::vector<std::uint32_t>& index = item.mesh->indices;
    for (std::size_t t = 0; t + 2 < index.size(); t += 3) {
      std::array<Eigen::Vector3d, 3> v{view[index[t]], view[index[t + 1]], view[index[t + 2]]};
      if (projection_(3, 3) == 0.0 &&
          std::any_of(v.begin(), v.end(), [](const Eigen::Vector3d& q) { return q.z() >= 0.0; })) {
        continue;  // behind the eye
      }
      forEachPixel({pixelOf(v[0]), pixelOf(v[1]), pixelOf(v[2])}, {v[0].z(), v[1].z(), v[2].z()},
                   width, height, [&](int x, int y, double z) {
                     float& nearest = nearest_[static_cast<std::size_t>(y) * width + x];
                     nearest = std::max(nearest, static_cast<float>(z));
                     drawn_.extend(Eigen::Vector2d(x, y)).extend(Eigen::Vector2d(x + 1, y + 1));
                     return false;
                   });
    }
  }
  tolerance_ = 2e-3 * extent;
}

Eigen::Vector2d DepthMap::pixelOf(const Eigen::Vector3d& view) const {
  const Eigen::Vector4d clip = projection_ * view.homogeneous();
  return toPixel(clip.head<3>() / clip.w(), width_, height_);
}

bool DepthMap::covers(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d s = pixelOf(p);
  if (!(s.x() >= 0.0 && s.y() >= 0.0 && s.x() < width_ && s.y() < height_)) {
    return false;
  }
  const float nearest =
      nearest_[static_cast<std::size_t>(s.y()) * width_ + static_cast<std::size_t>(s.x())];
  return nearest > p.z() + tolerance_;
}

bool DepthMap::coversSome(const std::array<Eigen::Vector3d, 3>& t) const {
  if (projection_(3, 3) == 0.0 &&
      std::any_of(t.begin(), t.end(), [](const Eigen::Vector3d& q) { return q.z() >= 0.0; })) {
    return false;
  }
  const std::array<Eigen::Vector2d, 3> s{pixelOf(t[0]), pixelOf(t[1]), pixelOf(t[2])};
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& q : s) {
    box.extend(q);
  }
  if (!box.intersects(drawn_)) {
    return false;
  }
  bool some = false;
  forEachPixel(s, {t[0].z(), t[1].z(), t[2].z()}, width_, height_, [&](int x, int y, double z) {
    some = nearest_[static_cast<std::size_t>(y) * width_ + x] > z + tolerance_;
    return some;
  });
  return some;
}

std::vector<FlatPolygon> uncoveredParts(
    const FlatPolygon& polygon, const DepthMap& depth,
    const std::function<Eigen::Vector2d(const Eigen::Vector3d&)>& toScreen, bool& covered) {
  int hidden = depth.covers(centreOf(polygon.points)) ? 1 : 0;
  for (const Eigen::Vector3d& q : polygon.points) {
    hidden += depth.covers(q) ? 1 : 0;
  }
  // No corner nor its middle covered: whole unless a body covers some pixel of it between them
  // (a long shaft that passes behind a body).
  const auto someOf = [&](const std::vector<Eigen::Vector3d>& points) {
    for (std::size_t k = 1; k + 1 < points.size(); ++k) {
      if (depth.coversSome({points[0], points[k], points[k + 1]})) {
        return true;
      }
    }
    return false;
  };
  if (hidden == 0 && !someOf(polygon.points)) {
    return {polygon};
  }
  covered = true;
  if (hidden == static_cast<int>(polygon.points.size()) + 1) {
    return {};
  }
  std::vector<FlatPolygon> out;
  const auto halve = [&](const std::array<Eigen::Vector3d, 3>& t, int depthLeft,
                         const auto& self) -> void {
    double longest = 0.0;
    int at = 0;
    for (int k = 0; k < 3; ++k) {
      const double length = (toScreen(t[(k + 1) % 3]) - toScreen(t[k])).norm();
      if (length > longest) {
        longest = length;
        at = k;
      }
    }
    const Eigen::Vector3d middle = (t[0] + t[1] + t[2]) / 3.0;
    if (longest <= kPartPx || depthLeft == 0) {
      if (!depth.covers(middle)) {
        out.push_back(FlatPolygon{{t.begin(), t.end()}, polygon.normal});
      }
      return;
    }
    const Eigen::Vector3d& a = t[at];
    const Eigen::Vector3d& b = t[(at + 1) % 3];
    const Eigen::Vector3d& c = t[(at + 2) % 3];
    const Eigen::Vector3d m = 0.5 * (a + b);
    // A half whose corners and middle are all on one side is kept or left whole.
    for (const std::array<Eigen::Vector3d, 3>& half :
         {std::array<Eigen::Vector3d, 3>{a, m, c}, std::array<Eigen::Vector3d, 3>{m, b, c}}) {
      int in = depth.covers((half[0] + half[1] + half[2]) / 3.0) ? 1 : 0;
      for (const Eigen::Vector3d& q : half) {
        in += depth.covers(q) ? 1 : 0;
      }
      if (in == 0 && !depth.coversSome(half)) {
        out.push_back(FlatPolygon{{half.begin(), half.end()}, polygon.normal});
      } else if (in < 4) {
        self(half, depthLeft - 1, self);
      }
    }
  };
  for (std::size_t k = 1; k + 1 < polygon.points.size(); ++k) {
    halve({polygon.points[0], polygon.points[k], polygon.points[k + 1]}, kMaxHalvings, halve);
  }
  return out;
}

void paintRaster(VectorCanvas& canvas, const image::Image& raster, const Eigen::Vector2d& offset,
                 double scale) {
  int x0 = raster.width;
  int y0 = raster.height;
  int x1 = -1;
  int y1 = -1;
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      if (raster.pixel(x, y)[3] != 0) {
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
      }
    }
  }
  if (x1 < x0) {
    return;
  }
  // The picture cut to its ink, so that a cropped page's ink is the figure's.
  const int w = x1 - x0 + 1;
  const int h = y1 - y0 + 1;
  image::Image cut(w, h);
  for (int y = 0; y < h; ++y) {
    std::copy_n(raster.pixel(x0, y0 + y), static_cast<std::size_t>(w) * 4, cut.pixel(0, y));
  }
  canvas.image(cut, (Eigen::Vector2d(x0, y0) + offset) * scale, scale);
}

}  // namespace rotviz::render
