#include "geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

namespace rotviz::render {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

// The unit disc at z = 0 facing −z: the closed base of a cylinder or cone.
void addBaseCap(SurfaceMesh& mesh, int segments) {
  const std::uint32_t center = mesh.vertexCount();
  mesh.add(Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ());
  for (int i = 0; i <= segments; ++i) {
    const double a = kTwoPi * i / segments;
    mesh.add(Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), -Eigen::Vector3d::UnitZ());
  }
  for (int i = 0; i < segments; ++i) {
    const auto k = center + 1 + static_cast<std::uint32_t>(i);
    mesh.indices.insert(mesh.indices.end(), {center, k + 1, k});
  }
}

void SurfaceMesh::add(const Eigen::Vector3d& position, const Eigen::Vector3d& normal) {
  for (int i = 0; i < 3; ++i) {
    vertices.push_back(static_cast<float>(position[i]));
  }
  for (int i = 0; i < 3; ++i) {
    vertices.push_back(static_cast<float>(normal[i]));
  }
}

SurfaceMesh unitCylinder(int segments) {
  SurfaceMesh mesh;
  for (int i = 0; i <= segments; ++i) {
    const double a = kTwoPi * i / segments;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    mesh.add(radial, radial);
    mesh.add(radial + Eigen::Vector3d::UnitZ(), radial);
  }
  for (int i = 0; i < segments; ++i) {
    const auto k = static_cast<std::uint32_t>(2 * i);
    mesh.indices.insert(mesh.indices.end(), {k, k + 2, k + 1, k + 1, k + 2, k + 3});
  }
  addBaseCap(mesh, segments);
  return mesh;
}

SurfaceMesh unitCone(int segments) {
  SurfaceMesh mesh;
  // Side normals tilt up by the half-angle of a cone of radius 1 and height 1: (cos, sin, 1)/√2.
  for (int i = 0; i <= segments; ++i) {
    const double a = kTwoPi * i / segments;
    const double mid = kTwoPi * (i + 0.5) / segments;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    mesh.add(radial, (radial + Eigen::Vector3d::UnitZ()).normalized());
    const Eigen::Vector3d apexNormal =
        (Eigen::Vector3d(std::cos(mid), std::sin(mid), 0.0) + Eigen::Vector3d::UnitZ())
            .normalized();
    mesh.add(Eigen::Vector3d::UnitZ(), apexNormal);
  }
  for (int i = 0; i < segments; ++i) {
    const auto k = static_cast<std::uint32_t>(2 * i);
    mesh.indices.insert(mesh.indices.end(), {k, k + 2, k + 1});
  }
  addBaseCap(mesh, segments);
  return mesh;
}

SurfaceMesh unitDisc(int segments) {
  SurfaceMesh mesh;
  mesh.add(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  for (int i = 0; i <= segments; ++i) {
    const double a = kTwoPi * i / segments;
    mesh.add(Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), Eigen::Vector3d::UnitZ());
  }
  for (int i = 0; i < segments; ++i) {
    const auto k = 1 + static_cast<std::uint32_t>(i);
    mesh.indices.insert(mesh.indices.end(), {0, k, k + 1});
  }
  return mesh;
}

SurfaceMesh unitSphere(int rings, int segments) {
  SurfaceMesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const double polar = std::numbers::pi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double a = kTwoPi * s / segments;
      const Eigen::Vector3d p(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                              std::cos(polar));
      mesh.add(p, p);
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const auto k = static_cast<std::uint32_t>(r) * stride + static_cast<std::uint32_t>(s);
      mesh.indices.insert(mesh.indices.end(),
                          {k, k + stride, k + 1, k + 1, k + stride, k + stride + 1});
    }
  }
  return mesh;
}

SurfaceMesh tube(const std::vector<Eigen::Vector3d>& path, double radius, int segments) {
  SurfaceMesh mesh;
  if (path.size() < 2) {
    return mesh;
  }
  // Rotation-minimising frames: carry the normal along by projecting out each new tangent.
  Eigen::Vector3d tangent = (path[1] - path[0]).normalized();
  int k = 0;
  tangent.cwiseAbs().minCoeff(&k);
  Eigen::Vector3d normal = tangent.cross(Eigen::Vector3d::Unit(k)).normalized();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector3d next = i + 1 < path.size() ? path[i + 1] : path[i];
    const Eigen::Vector3d previous = i > 0 ? path[i - 1] : path[i];
    const Eigen::Vector3d direction = next - previous;
    if (direction.norm() > 0.0) {
      tangent = direction.normalized();
    }
    normal = (normal - normal.dot(tangent) * tangent).normalized();
    const Eigen::Vector3d binormal = tangent.cross(normal);
    for (int s = 0; s <= segments; ++s) {
      const double a = kTwoPi * s / segments;
      const Eigen::Vector3d radial = std::cos(a) * normal + std::sin(a) * binormal;
      mesh.add(path[i] + radius * radial, radial);
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (int s = 0; s < segments; ++s) {
      const auto v = static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(s);
      mesh.indices.insert(mesh.indices.end(),
                          {v, v + 1, v + stride, v + 1, v + stride + 1, v + stride});
    }
  }
  return mesh;
}

std::vector<std::uint32_t> featureEdges(const MeshData& mesh, double creaseDeg) {
  // One representative index per distinct position (normal splits duplicate vertices).
  std::map<std::array<float, 3>, std::uint32_t> byPosition;
  std::vector<std::uint32_t> representative(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f& p = mesh.positions[i];
    representative[i] =
        byPosition.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(i))
            .first->second;
  }
  struct EdgeFaces {
    std::vector<Eigen::Vector3f> normals;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeFaces> edges;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t v[3] = {representative[mesh.indices[t]],
                                representative[mesh.indices[t + 1]],
                                representative[mesh.indices[t + 2]]};
    const Eigen::Vector3f normal = (mesh.positions[v[1]] - mesh.positions[v[0]])
                                       .cross(mesh.positions[v[2]] - mesh.positions[v[0]]);
    if (normal.norm() == 0.0f) {
      continue;  // degenerate triangle
    }
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = v[e];
      const std::uint32_t b = v[(e + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].normals.push_back(normal.normalized());
    }
  }
  const auto cosCrease = static_cast<float>(std::cos(creaseDeg * std::numbers::pi / 180.0));
  std::vector<std::uint32_t> result;
  for (const auto& [key, faces] : edges) {
    bool feature = faces.normals.size() != 2;
    if (!feature) {
      feature = faces.normals[0].dot(faces.normals[1]) < cosCrease;
    }
    if (feature) {
      result.push_back(key.first);
      result.push_back(key.second);
    }
  }
  return result;
}

}  // namespace rotviz::render
