// Geometry generated in code for the figure's primitives (arrows, tubes, discs) and the feature
// edges of meshes. Plain CPU data; private to rotviz::render.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "rotviz/scene/mesh.hpp"

namespace rotviz::render {

// Interleaved position (3 floats) and normal (3 floats) per vertex, and triangles.
struct SurfaceMesh {
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;

  void add(const Eigen::Vector3d& position, const Eigen::Vector3d& normal);
  [[nodiscard]] std::uint32_t vertexCount() const {
    return static_cast<std::uint32_t>(vertices.size() / 6);
  }
};

// Appends the unit disc at z = 0 facing −z (the base of a cylinder or cone).
void addBaseCap(SurfaceMesh& mesh, int segments);
// Radius 1, from z = 0 to z = 1, with a cap at z = 0.
SurfaceMesh unitCylinder(int segments);
// Base radius 1 at z = 0 (capped), apex at z = 1.
SurfaceMesh unitCone(int segments);
// Radius 1 in the plane z = 0, normal +z.
SurfaceMesh unitDisc(int segments);
SurfaceMesh unitSphere(int rings, int segments);
// A tube of the given radius along a polyline (at least two points).
SurfaceMesh tube(const std::vector<Eigen::Vector3d>& path, double radius, int segments);

// Index pairs into mesh.positions: the edges where the faces meet at more than `creaseDeg`
// degrees, and the boundary edges. Vertices at the same position count as one.
std::vector<std::uint32_t> featureEdges(const MeshData& mesh, double creaseDeg);
// Faces of a mesh meeting at more than this angle get an outline.
inline constexpr double kOutlineCreaseDeg = 30.0;

}  // namespace rotviz::render
