// Where the camera goes (private to rotviz::render): view and projection matrices, the
// points and label boxes a figure must keep in view, and the camera fit that frames them.
// GL-free: what it decides is tested without a context.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <functional>
#include <unordered_set>
#include <utility>
#include <vector>

#include "rotviz/render/layout.hpp"
#include "rotviz/scene/figure.hpp"
#include "text.hpp"

namespace rotviz::render {

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up);
Eigen::Matrix4d perspective(double fovYRad, double aspect, double near, double far);
Eigen::Matrix4d orthographic(double halfWidth, double halfHeight, double near, double far);
// The rotation taking +z to the unit vector d.
Eigen::Matrix3d alignZ(const Eigen::Vector3d& d);

// clipFromWorld = projection · view, made once for many points (the same arithmetic as
// projection * view * p, which Eigen evaluates as (projection · view) · p).
Eigen::Vector3d projectNdc(const Eigen::Matrix4d& clipFromWorld, const Eigen::Vector3d& p);
Eigen::Vector3d projectNdc(const Framing& f, const Eigen::Vector3d& p, double* w = nullptr);
// NDC to pixels: x right, y down.
Eigen::Vector2d toPixel(const Eigen::Vector3d& ndc, int width, int height);

// A label as the framing sees it: where it is anchored and the size of its box.
struct LabelExtent {
  Eigen::Vector3d anchor;
  Eigen::Vector3d awayFrom;
  const LaidOutLabel* layout;
};

// Everything the framing must keep in view, but the labels' boxes.
void collectPoints(const Figure& figure, std::vector<Eigen::Vector3d>& points);

// The camera's place: the target it looks at, its distance (perspective) or the half height
// of the view (orthographic).
struct CameraFit {
  Eigen::Vector3d target;
  double distance;
  double halfHeight;
};

// From the target towards the eye, at the camera's azimuth and elevation (degrees, ±90 at the
// poles), and the up its view is drawn with: +z, or at a pole the horizontal it tends to.
Eigen::Vector3d viewDirection(const Camera& camera);
Eigen::Vector3d viewUp(const Camera& camera);

struct Scene3d {
  std::vector<Eigen::Vector3d> points;
  std::vector<LabelExtent> labels;
  Eigen::Vector3d center;
  double radius;
};

Scene3d sceneBounds(std::vector<Eigen::Vector3d> points, std::vector<LabelExtent> labels);
// The nearest and farthest depth of `points` in front of the camera of `view` (∞ and 0 for none).
std::pair<double, double> depthRange(const Eigen::Matrix4d& view,
                                     const std::vector<Eigen::Vector3d>& points);
Framing framingFor(const CameraFit& fit, const Scene3d& scene, const RenderOptions& options,
                   const Camera& camera);
// The camera from azimuth and elevation, z up; distance (or orthographic size) and target
// adjusted until the projected points and the labels' boxes fill the image less the margin,
// centred.
CameraFit fitCamera(const Scene3d& scene, const RenderOptions& options, const Camera& camera,
                    double fontPx);
// The framing of an explicit camera (eye, target, up): as given, only the depth range taken
// from the figure.
Framing explicitFraming(const Scene3d& scene, const RenderOptions& options, const Camera& camera);

// Label glyphs' size in pixels for these options.
double labelPixels(const RenderOptions& options);
bool sameCamera(const Camera& a, const Camera& b);

// Points kept once each, in the order first seen, in time linear in what is added.
class PointSet {
 public:
  void add(const std::vector<Eigen::Vector3d>& points) {
    for (const Eigen::Vector3d& p : points) {
      if (seen_.insert(Key{p.x(), p.y(), p.z()}).second) {
        points_.push_back(p);
      }
    }
  }
  std::vector<Eigen::Vector3d> take() { return std::move(points_); }

 private:
  struct Key {
    double x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const noexcept {
      std::size_t h = 0xcbf29ce484222325ULL;
      for (const double v : {k.x, k.y, k.z}) {
        h = (h ^ std::hash<double>{}(v)) * 0x100000001b3ULL;
      }
      return h;
    }
  };
  std::unordered_set<Key, Hash> seen_;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace rotviz::render
