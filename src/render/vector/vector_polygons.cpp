#include "vector_polygons.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "geometry.hpp"

namespace rotviz::render {
namespace {

// The triangles of an item's surface: positions and normals in its own coordinates, and the
// vertex indices (shared vertices share an index).
struct Triangles {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  const std::vector<std::uint32_t>* indices = nullptr;
};

Triangles trianglesOf(const DrawItem& item) {
  Triangles out;
  if (item.shape == Shape::Mesh) {
    for (std::size_t i = 0; i < item.mesh->positions.size(); ++i) {
      out.positions.emplace_back(item.mesh->positions[i].cast<double>());
      out.normals.push_back(i < item.mesh->normals.size()
                                ? Eigen::Vector3d(item.mesh->normals[i].cast<double>())
                                : Eigen::Vector3d::Zero());
    }
    out.indices = &item.mesh->indices;
    return out;
  }
  const SurfaceMesh& mesh = item.shape == Shape::Tube ? *item.tube : unitShape(item.shape);
  for (std::size_t i = 0; i + 5 < mesh.vertices.size(); i += 6) {
    const float* v = &mesh.vertices[i];
    out.positions.emplace_back(v[0], v[1], v[2]);
    out.normals.emplace_back(v[3], v[4], v[5]);
  }
  out.indices = &mesh.indices;
  return out;
}

}  // namespace

// Closed surfaces, whose faces turned away from the eye are always hidden by their front faces.
bool isClosed(Shape shape) {
  return shape == Shape::Cylinder || shape == Shape::Cone || shape == Shape::Sphere ||
         shape == Shape::Tube;
}

// The item's triangles in view space, each pair of neighbours that lie in one plane and make a
// convex quadrilateral merged (the faces of a wedge, the facets of a cylinder).
std::vector<FlatPolygon> viewPolygons(const DrawItem& item, const Eigen::Matrix4d& view) {
  const Triangles t = trianglesOf(item);
  const Eigen::Matrix4d modelView = view * item.model;
  const Eigen::Matrix3d linear = modelView.block<3, 3>(0, 0);
  Eigen::Matrix3d cofactor;  // normals, as renderer.cpp transforms them
  cofactor.col(0) = linear.col(1).cross(linear.col(2));
  cofactor.col(1) = linear.col(2).cross(linear.col(0));
  cofactor.col(2) = linear.col(0).cross(linear.col(1));
  std::vector<Eigen::Vector3d> p(t.positions.size());
  std::vector<Eigen::Vector3d> n(t.normals.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p[i] = (modelView * t.positions[i].homogeneous()).head<3>();
    n[i] = cofactor * t.normals[i];
    const double length = n[i].norm();
    n[i] = length > 0.0 ? Eigen::Vector3d(n[i] / length) : n[i];
  }
  const std::vector<std::uint32_t>& index = *t.indices;
  const std::size_t count = index.size() / 3;
  std::vector<Eigen::Vector3d> faceNormal(count, Eigen::Vector3d::Zero());
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& a = p[index[3 * k]];
    const Eigen::Vector3d& b = p[index[3 * k + 1]];
    const Eigen::Vector3d& c = p[index[3 * k + 2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    if (cross.norm() > 0.0) {
      faceNormal[k] = cross.normalized();
    }
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t u = index[3 * k + e];
      const std::uint32_t v = index[3 * k + (e + 1) % 3];
      edges[{std::min(u, v), std::max(u, v)}].push_back(k);
    }
  }
  std::vector<bool> used(count, false);
  std::vector<FlatPolygon> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    if (used[k] || faceNormal[k].isZero()) {
      continue;
    }
    used[k] = true;
    const std::array<std::uint32_t, 3> tri = {index[3 * k], index[3 * k + 1], index[3 * k + 2]};
    std::vector<std::uint32_t> polygon(tri.begin(), tri.end());
    for (int e = 0; e < 3 && polygon.size() == 3; ++e) {
      const std::uint32_t a = tri[e];
      const std::uint32_t b = tri[(e + 1) % 3];
      const std::uint32_t c = tri[(e + 2) % 3];
      for (const std::size_t other : edges[{std::min(a, b), std::max(a, b)}]) {
        if (other == k || used[other]) {
          continue;
        }
        std::uint32_t d = 0;
        for (int j = 0; j < 3; ++j) {
          const std::uint32_t v = index[3 * other + j];
          d = v != a && v != b ? v : d;
        }
        // In one plane, to the rounding of the coordinates (hiding takes polygons as flat).
        if (std::abs(faceNormal[k].dot(p[d] - p[a])) > 1e-12 * (1.0 + p[a].norm())) {
          continue;
        }
        // a, d, b, c: convex when every corner turns the same way about the normal.
        const std::array<std::uint32_t, 4> quad = {a, d, b, c};
        bool convex = true;
        for (int j = 0; j < 4; ++j) {
          const Eigen::Vector3d& q0 = p[quad[j]];
          const Eigen::Vector3d& q1 = p[quad[(j + 1) % 4]];
          const Eigen::Vector3d& q2 = p[quad[(j + 2) % 4]];
          convex = convex && (q1 - q0).cross(q2 - q1).dot(faceNormal[k]) > 0.0;
        }
        if (convex) {
          polygon.assign(quad.begin(), quad.end());
          used[other] = true;
          break;
        }
      }
    }
    FlatPolygon flat;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (const std::uint32_t v : polygon) {
      flat.points.push_back(p[v]);
      normal += n[v];
    }
    flat.normal = normal.norm() > 1e-12 ? Eigen::Vector3d(normal.normalized()) : faceNormal[k];
    out.push_back(std::move(flat));
  }
  return out;
}

Eigen::Vector3d centreOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& q : points) {
    c += q;
  }
  return c / static_cast<double>(points.size());
}

// An arc's casing (a tube, Shape::Tube, in world coordinates: rings of kTubeSides + 1 vertices
// along its path) as the band the GL renderer shows of it: a ribbon through the path, as wide as
// the tube and turned to the eye, in triangles, every fourth ring (the band's edge stays within
// a fraction of a pixel of the tube's). Far fewer polygons than the tube's faces turned away.
std::vector<FlatPolygon> casingRibbon(const DrawItem& item, const Eigen::Matrix4d& view,
                                      bool orthographic) {
  constexpr std::size_t kRing = 17;  // draw_list.cpp's tube(path, r, 16)
  constexpr std::size_t kStep = 4;
  const std::vector<float>& v = item.tube->vertices;
  const std::size_t rings = v.size() / 6 / kRing;
  std::vector<Eigen::Vector3d> centres;
  double radius = 0.0;
  for (std::size_t r = 0; r < rings;
       r = (r + kStep < rings || r + 1 == rings) ? r + kStep : rings - 1) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k + 1 < kRing; ++k) {
      const float* p = &v[(r * kRing + k) * 6];
      c += Eigen::Vector3d(p[0], p[1], p[2]);
    }
    c /= static_cast<double>(kRing - 1);
    const float* p0 = &v[r * kRing * 6];
    radius = (Eigen::Vector3d(p0[0], p0[1], p0[2]) - c).norm();
    centres.emplace_back((view * c.homogeneous()).head<3>());
    if (r + 1 == rings) {
      break;
    }
  }
  std::vector<FlatPolygon> out;
  std::vector<Eigen::Vector3d> side(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Eigen::Vector3d tangent =
        centres[std::min(i + 1, centres.size() - 1)] - centres[i > 0 ? i - 1 : 0];
    const Eigen::Vector3d toEye =
        orthographic ? Eigen::Vector3d(Eigen::Vector3d::UnitZ()) : Eigen::Vector3d(-centres[i]);
    const Eigen::Vector3d across = tangent.cross(toEye);
    side[i] = across.norm() > 0.0 ? Eigen::Vector3d(radius * across.normalized())
                                  : Eigen::Vector3d::Zero();
  }
  for (std::size_t i = 0; i + 1 < centres.size(); ++i) {
    const Eigen::Vector3d a = centres[i] + side[i];
    const Eigen::Vector3d b = centres[i + 1] + side[i + 1];
    const Eigen::Vector3d c = centres[i + 1] - side[i + 1];
    const Eigen::Vector3d d = centres[i] - side[i];
    for (const auto& triangle : {std::array{a, b, c}, std::array{a, c, d}}) {
      Eigen::Vector3d normal = (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]);
      if (normal.norm() <= 0.0) {
        continue;
      }
      out.push_back(FlatPolygon{{triangle.begin(), triangle.end()}, normal.normalized()});
    }
  }
  return out;
}

// A casing's cylinder or cone (unit shapes placed by the item's model) as the band the GL
// renderer shows of it: the outline of its projection, lifted onto the plane through its axis
// that faces the eye: a quadrilateral for a shaft, a head's triangle with the far half of its
// base.
std::vector<FlatPolygon> casingOutline(const DrawItem& item, const Eigen::Matrix4d& view,
                                       bool orthographic) {
  const Eigen::Matrix4d m = view * item.model;
  const Eigen::Vector3d base = m.block<3, 1>(0, 3);
  const Eigen::Vector3d top = (m * Eigen::Vector4d(0, 0, 1, 1)).head<3>();
  const Eigen::Vector3d axis = top - base;
  const Eigen::Vector3d middle = 0.5 * (base + top);
  const Eigen::Vector3d toEye =
      orthographic ? Eigen::Vector3d(Eigen::Vector3d::UnitZ()) : Eigen::Vector3d(-middle);
  const Eigen::Vector3d across = axis.cross(toEye);
  Eigen::Vector3d normal = across.cross(axis);
  if (across.norm() <= 0.0 || normal.norm() <= 0.0) {
    return {};
  }
  normal.normalize();
  // Points of the surface's rims, and the eye's rays through them onto the plane.
  std::vector<Eigen::Vector3d> rim;
  constexpr int kSides = 24;
  for (int k = 0; k < kSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kSides;
    const Eigen::Vector4d local(std::cos(a), std::sin(a), 0.0, 1.0);
    rim.emplace_back((m * local).head<3>());
    if (item.shape == Shape::Cylinder) {
      rim.emplace_back((m * (local + Eigen::Vector4d(0, 0, 1, 0))).head<3>());
    }
  }
  if (item.shape == Shape::Cone) {
    rim.push_back(top);
  }
  std::vector<Eigen::Vector3d> lifted;
  for (const Eigen::Vector3d& q : rim) {
    if (orthographic) {
      lifted.emplace_back(q - normal * normal.dot(q - base));
    } else {
      const double along = normal.dot(q);
      lifted.push_back(std::abs(along) > 1e-12 ? Eigen::Vector3d(q * normal.dot(base) / along) : q);
    }
  }
  // Their convex hull as seen (x/−z, y/−z), by Andrew's monotone chain.
  const auto seen = [&](const Eigen::Vector3d& q) {
    return orthographic ? Eigen::Vector2d(q.head<2>()) : Eigen::Vector2d(q.head<2>() / -q.z());
  };
  std::vector<std::size_t> order(lifted.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    order[k] = k;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Vector2d pa = seen(lifted[a]);
    const Eigen::Vector2d pb = seen(lifted[b]);
    return pa.x() < pb.x() || (pa.x() == pb.x() && pa.y() < pb.y());
  });
  const auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    const Eigen::Vector2d u = seen(lifted[a]) - seen(lifted[o]);
    const Eigen::Vector2d w = seen(lifted[b]) - seen(lifted[o]);
    return u.x() * w.y() - u.y() * w.x();
  };
  std::vector<std::size_t> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t index = pass == 0 ? order[k] : order[order.size() - 1 - k];
      while (hull.size() >= start + 2 && turn(hull[hull.size() - 2], hull.back(), index) <= 0.0) {
        hull.pop_back();
      }
      hull.push_back(index);
    }
    hull.pop_back();
  }
  if (hull.size() < 3) {
    return {};
  }
  FlatPolygon polygon;
  for (const std::size_t k : hull) {
    polygon.points.push_back(lifted[k]);
  }
  polygon.normal = normal.dot(toEye) >= 0.0 ? normal : Eigen::Vector3d(-normal);
  return {polygon};
}

}  // namespace rotviz::render
