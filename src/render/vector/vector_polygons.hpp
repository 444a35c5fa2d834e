// The figure's surfaces as the vector backend draws them (private to rotviz::render; GL-free):
// each draw item's triangles as flat polygons in view space, neighbours in one plane merged, and
// a casing (DrawItem::casing) as the band the GL renderer shows of it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "draw_list.hpp"

namespace rotviz::render {

// A polygon of an item in view space, with the mean of its vertices' normals.
struct FlatPolygon {
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d normal;
};

// Closed surfaces, whose faces turned away from the eye are always hidden by their front faces.
bool isClosed(Shape shape);

// The item's triangles in view space, each pair of neighbours that lie in one plane and make a
// convex quadrilateral merged (the faces of a wedge, the facets of a cylinder).
std::vector<FlatPolygon> viewPolygons(const DrawItem& item, const Eigen::Matrix4d& view);

// The mean of the points.
Eigen::Vector3d centreOf(const std::vector<Eigen::Vector3d>& points);

// An arc's casing (Shape::Tube) as a ribbon through its path, as wide as the tube and turned to
// the eye, in triangles.
std::vector<FlatPolygon> casingRibbon(const DrawItem& item, const Eigen::Matrix4d& view,
                                      bool orthographic);

// A casing's shaft or head (Shape::Cylinder, Shape::Cone) as the outline of its projection,
// lifted onto the plane through its axis that faces the eye.
std::vector<FlatPolygon> casingOutline(const DrawItem& item, const Eigen::Matrix4d& view,
                                       bool orthographic);

}  // namespace rotviz::render
