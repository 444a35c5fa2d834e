// The occlusion index of the vector output: cutting a polygon into the parts that opaque
// polygons in front hide and the parts they leave seen. The parts tile the polygon: their areas
// add up to its area, none counted twice, however many occluders share the planes they are cut
// along.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "vector_visibility.hpp"

namespace rotviz::render {
namespace {

// The eye at the origin looking down −z; 500 pixels per unit at a depth of 1.
Eigen::Vector2d toScreen(const Eigen::Vector3d& p) {
  return {400.0 + 500.0 * p.x() / -p.z(), 300.0 - 500.0 * p.y() / -p.z()};
}

struct Cut {
  std::vector<OcclusionIndex::Hidden> hidden;
  std::vector<std::vector<Eigen::Vector3d>> seen;

  [[nodiscard]] double area() const {
    double sum = 0.0;
    for (const OcclusionIndex::Hidden& h : hidden) {
      sum += polygonArea(h.points);
    }
    for (const std::vector<Eigen::Vector3d>& s : seen) {
      sum += polygonArea(s);
    }
    return sum;
  }
};

Cut cutBy(const OcclusionIndex& index, const std::vector<Eigen::Vector3d>& polygon) {
  Cut cut;
  index.cut(polygon, -1, false, 0.0, &cut.hidden, &cut.seen);
  return cut;
}

// A polygon that lies in a side plane of an occluder (here edge on, in the plane x = 0 through
// the eye and the occluder's left edge) is on one side of it: it is not also cut off as a copy
// of itself, to be seen and hidden at once.
TEST(Occlusion, APolygonOnASidePlaneIsNotCopied) {
  OcclusionIndex index(false, toScreen);
  index.add({{0.0, -1.0, -2.0}, {1.0, -1.0, -2.0}, {1.0, 1.0, -2.0}, {0.0, 1.0, -2.0}}, 0, true);
  const std::vector<Eigen::Vector3d> onPlane{
      {0.0, -0.5, -3.0}, {0.0, 0.5, -3.0}, {0.0, 0.5, -4.0}, {0.0, -0.5, -4.0}};
  const Cut cut = cutBy(index, onPlane);
  EXPECT_EQ(cut.hidden.size() + cut.seen.size(), 1U);
  EXPECT_NEAR(cut.area(), polygonArea(onPlane), 1e-12);
}

// The facets of a prism (a vector's shaft) from `a` to `b`: `sides` quads that share their long
// edges, as a figure's meshes do.
std::vector<std::vector<Eigen::Vector3d>> prism(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                double radius, int sides) {
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d v = axis.cross(u);
  std::vector<std::vector<Eigen::Vector3d>> facets;
  for (int k = 0; k < sides; ++k) {
    const double t0 = 2.0 * std::numbers::pi * k / sides;
    const double t1 = 2.0 * std::numbers::pi * (k + 1) / sides;
    const Eigen::Vector3d r0 = radius * (std::cos(t0) * u + std::sin(t0) * v);
    const Eigen::Vector3d r1 = radius * (std::cos(t1) * u + std::sin(t1) * v);
    facets.push_back({a + r0, a + r1, b + r1, b + r0});
  }
  return facets;
}

// Seeded crossing shafts in front of a polygon, in general position and with shafts that share
// their end points (as a figure's vectors share the origin): the hidden and seen parts tile the
// polygon, and there are not many more of them than the shafts' facets cut it into.
TEST(Occlusion, CrossingShaftsCutAPolygonIntoPartsThatTileIt) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    OcclusionIndex index(false, toScreen);
    index.setEps(1e-9 * 4.0);
    const int shafts = 2 + trial % 4;
    const int sides = 8 + 4 * (trial % 5);
    const Eigen::Vector3d shared(0.1 * unit(random), 0.1 * unit(random), -2.5);
    int facets = 0;
    for (int s = 0; s < shafts; ++s) {
      const Eigen::Vector3d from =
          trial % 2 == 0 ? shared : Eigen::Vector3d(unit(random), unit(random), -2.5);
      const Eigen::Vector3d to(unit(random), unit(random), -2.0 - 0.5 * unit(random));
      for (const std::vector<Eigen::Vector3d>& facet :
           prism(from, to, 0.02 + 0.05 * (unit(random) + 1.0), sides)) {
        index.add(facet, s, true);
        ++facets;
      }
    }
    // Behind them all: a quad or a triangle, tilted at random.
    const double depth = -4.0 + 0.5 * unit(random);
    const Eigen::Vector2d slope(0.3 * unit(random), 0.3 * unit(random));
    std::vector<Eigen::Vector3d> polygon;
    const int corners = 3 + trial % 2;
    for (int c = 0; c < corners; ++c) {
      const double t = 2.0 * std::numbers::pi * c / corners + 0.3 * unit(random);
      const Eigen::Vector2d xy = 1.5 * Eigen::Vector2d(std::cos(t), std::sin(t));
      polygon.emplace_back(xy.x(), xy.y(), depth + slope.dot(xy));
    }
    const Cut cut = cutBy(index, polygon);
    const double area = polygonArea(polygon);
    EXPECT_NEAR(cut.area(), area, 1e-9 * area) << "trial " << trial;
    EXPECT_FALSE(cut.hidden.empty()) << "trial " << trial;
    EXPECT_LE(cut.hidden.size() + cut.seen.size(), static_cast<std::size_t>(8 * facets))
        << "trial " << trial << ": " << facets << " facets";
    EXPECT_FALSE(index.overBudget()) << "trial " << trial;
  }
}

}  // namespace
}  // namespace rotviz::render
