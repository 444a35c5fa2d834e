#include "framing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "label_layout.hpp"
#include "rotviz/base/check.hpp"
#include "rotviz/core/orthogonal.hpp"
#include "rotviz/scene/options.hpp"

namespace rotviz::render {
namespace {

constexpr double kPi = std::numbers::pi;
// Label glyphs are this fraction of the image height at fontScale 1.
constexpr double kFontFraction = 0.034;

// Row `row` of m · (p, 1), summed in the order Eigen sums its fixed-size product (column by
// column, the last column added last), so that it has the same bits. Written out for the
// camera fit's loops over every point, where the template product is not inlined.
double rowTimes(const Eigen::Matrix4d& m, int row, const Eigen::Vector3d& p) {
  return m(row, 0) * p.x() + m(row, 1) * p.y() + m(row, 2) * p.z() + m(row, 3);
}

}  // namespace

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(eye);
  view(1, 3) = -u.dot(eye);
  view(2, 3) = f.dot(eye);
  return view;
}

Eigen::Matrix4d perspective(double fovYRad, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fovYRad);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2.0 * far * near / (near - far);
  p(3, 2) = -1.0;
  return p;
}

Eigen::Matrix4d orthographic(double halfWidth, double halfHeight, double near, double far) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
  p(0, 0) = 1.0 / halfWidth;
  p(1, 1) = 1.0 / halfHeight;
  p(2, 2) = -2.0 / (far - near);
  p(2, 3) = -(far + near) / (far - near);
  return p;
}

Eigen::Matrix3d alignZ(const Eigen::Vector3d& d) {
  const Result<VectorRotation> r = Orthogonal::fromVectors(Eigen::Vector3d::UnitZ(), d);
  return r.ok() ? r->rotation.matrix() : Eigen::Matrix3d::Identity();
}

Eigen::Vector3d projectNdc(const Eigen::Matrix4d& clipFromWorld, const Eigen::Vector3d& p) {
  const double w = rowTimes(clipFromWorld, 3, p);
  return {rowTimes(clipFromWorld, 0, p) / w, rowTimes(clipFromWorld, 1, p) / w,
          rowTimes(clipFromWorld, 2, p) / w};
}

Eigen::Vector3d projectNdc(const Framing& f, const Eigen::Vector3d& p, double* w) {
  const Eigen::Vector4d clip = f.projection * f.view * p.homogeneous();
  if (w != nullptr) {
    *w = clip.w();
  }
  return clip.head<3>() / clip.w();
}

Eigen::Vector2d toPixel(const Eigen::Vector3d& ndc, int width, int height) {
  return Eigen::Vector2d((ndc.x() + 1.0) * 0.5 * width, (1.0 - ndc.y()) * 0.5 * height);
}

void collectPoints(const Figure& figure, std::vector<Eigen::Vector3d>& points) {
  for (const Arrow& a : figure.arrows) {
    points.push_back(a.from);
    points.push_back(a.to);
  }
  for (const Arc& arc : figure.arcs) {
    for (int k = 0; k <= 16; ++k) {
      points.emplace_back(arc.center + rodrigues(1, arc.axis, arc.angleRad * k / 16.0) *
                                           (arc.start - arc.center));
    }
  }
  for (const MeshInstance& m : figure.meshes) {
    const Eigen::AlignedBox3f box = m.mesh->bounds();
    for (int corner = 0; corner < 8; ++corner) {
      points.push_back(
          m.transform *
          box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)).cast<double>());
    }
  }
  for (const Disc& d : figure.discs) {
    const Eigen::Matrix3d frame = alignZ(d.normal);
    for (int k = 0; k < 16; ++k) {
      const double a = 2.0 * kPi * k / 16.0;
      points.emplace_back(d.center +
                          d.radius * (frame * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)));
    }
  }
  for (const Point& p : figure.points) {
    points.push_back(p.center);
  }
  for (const Label& l : figure.labels) {
    points.push_back(l.anchor);
  }
}

Eigen::Vector3d viewDirection(const Camera& camera) {
  const double az = camera.azimuthDeg * kPi / 180.0;
  const double el = std::clamp(camera.elevationDeg, -90.0, 90.0) * kPi / 180.0;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Eigen::Vector3d viewUp(const Camera& camera) {
  // Near the poles +z is (nearly) the line of sight: there the screen's up is the horizontal
  // direction that +z's projection tends to as the elevation reaches ±90°, away from the eye
  // above and towards it below, so that the view turns smoothly into the pole and is drawn at
  // the elevation asked (it was drawn at ±89.9° while --print-scene said 90).
  if (std::abs(camera.elevationDeg) < 89.0) {
    return Eigen::Vector3d::UnitZ();
  }
  const double az = camera.azimuthDeg * kPi / 180.0;
  const Eigen::Vector3d horizontal(std::cos(az), std::sin(az), 0.0);
  return camera.elevationDeg > 0.0 ? Eigen::Vector3d(-horizontal) : horizontal;
}

Scene3d sceneBounds(std::vector<Eigen::Vector3d> points, std::vector<LabelExtent> labels) {
  if (points.empty()) {
    points.emplace_back(Eigen::Vector3d::Zero());
  }
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& p : points) {
    bounds.extend(p);
  }
  double radius = 1e-9;
  for (const Eigen::Vector3d& p : points) {
    radius = std::max(radius, (p - bounds.center()).norm());
  }
  return Scene3d{std::move(points), std::move(labels), bounds.center(), radius};
}

std::pair<double, double> depthRange(const Eigen::Matrix4d& view,
                                     const std::vector<Eigen::Vector3d>& points) {
  double nearest = INFINITY;
  double farthest = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double depth = -rowTimes(view, 2, p);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  return {nearest, farthest};
}

namespace {

Eigen::Matrix4d viewOf(const CameraFit& fit, const Camera& camera) {
  return lookAt(fit.target + fit.distance * viewDirection(camera), fit.target, viewUp(camera));
}

Eigen::Matrix4d projectionOf(const CameraFit& fit, const RenderOptions& options,
                             const Camera& camera, double near, double far) {
  const double aspect = static_cast<double>(options.width) / options.height;
  return camera.orthographic ? orthographic(fit.halfHeight * aspect, fit.halfHeight, near, far)
                             : perspective(camera.fovYDeg * kPi / 180.0, aspect, near, far);
}

// x and y in NDC; the depth row of clipFromWorld is not read.
Eigen::Vector2d ndcXY(const Eigen::Matrix4d& clipFromWorld, const Eigen::Vector3d& p) {
  const double w = rowTimes(clipFromWorld, 3, p);
  return {rowTimes(clipFromWorld, 0, p) / w, rowTimes(clipFromWorld, 1, p) / w};
}

Eigen::Vector2d pixelOf(const Eigen::Vector2d& ndc, int width, int height) {
  return toPixel(Eigen::Vector3d(ndc.x(), ndc.y(), 0.0), width, height);
}

}  // namespace

Framing framingFor(const CameraFit& fit, const Scene3d& scene, const RenderOptions& options,
                   const Camera& camera) {
  Framing f;
  f.view = viewOf(fit, camera);
  const auto [nearest, farthest] = depthRange(f.view, scene.points);
  const double near = std::max(1e-3 * fit.distance, 0.5 * nearest);
  const double far = std::max(farthest * 1.5, near * 2.0) + scene.radius;
  f.projection = projectionOf(fit, options, camera, near, far);
  return f;
}

CameraFit fitCamera(const Scene3d& scene, const RenderOptions& options, const Camera& camera,
                    double fontPx) {
  const int width = options.width;
  const int height = options.height;
  const double aspect = static_cast<double>(width) / height;
  const double fovY = camera.fovYDeg * kPi / 180.0;
  const double tanHalf = std::tan(0.5 * fovY);
  CameraFit fit{scene.center, 1.3 * scene.radius / std::sin(0.5 * fovY) / std::min(1.0, aspect),
                1.1 * scene.radius / std::min(1.0, aspect)};
  const double fill = 1.0 - options.margin;
  // x and y in NDC do not depend on the depth range (only the projection's depth row does), so
  // the points' depths are left to framingFor's final call: any range frames them alike.
  Eigen::Matrix4d view = viewOf(fit, camera);
  for (int iteration = 0; iteration < 40; ++iteration) {
    Eigen::AlignedBox2d ndc;
    const Eigen::Matrix4d clipFromWorld = projectionOf(fit, options, camera, 1.0, 2.0) * view;
    for (const Eigen::Vector3d& p : scene.points) {
      ndc.extend(ndcXY(clipFromWorld, p));
    }
    // Labels unclamped, so that the framing makes room for them.
    for (const LabelExtent& label : scene.labels) {
      const Eigen::Vector4d box =
          labelBox(*label.layout,
                   LabelSpot{pixelOf(ndcXY(clipFromWorld, label.anchor), width, height),
                             pixelOf(ndcXY(clipFromWorld, label.awayFrom), width, height)},
                   fontPx);
      for (const double x : {box[0], box[0] + box[2]}) {
        for (const double y : {box[1], box[1] + box[3]}) {
          ndc.extend(Eigen::Vector2d(2.0 * x / width - 1.0, 1.0 - 2.0 * y / height));
        }
      }
    }
    const Eigen::Vector2d center = ndc.center();
    const double need = std::max(ndc.sizes().x(), ndc.sizes().y()) * 0.5 / fill;
    if (center.norm() < 1e-5 && std::abs(need - 1.0) < 1e-5) {
      break;
    }
    const Eigen::Matrix3d axes = view.block<3, 3>(0, 0);
    const double halfH = camera.orthographic ? fit.halfHeight : fit.distance * tanHalf;
    fit.target += axes.row(0).transpose() * center.x() * halfH * aspect +
                  axes.row(1).transpose() * center.y() * halfH;
    if (camera.orthographic) {
      fit.halfHeight *= need;
    } else {
      fit.distance = std::max(fit.distance * need, 1.05 * scene.radius + 1e-9);
    }
    view = viewOf(fit, camera);
  }
  return fit;
}

double labelPixels(const RenderOptions& options) {
  if (options.fontSizePt > 0.0) {
    const double emPx = options.fontSizePt / option::kTexPointsPerInch *
                        (options.dpi > 0.0 ? options.dpi : kDefaultDpi);
    return emPx * labelHeightPerEm() * options.fontScale;
  }
  return kFontFraction * options.height * options.fontScale;
}

bool sameCamera(const Camera& a, const Camera& b) {
  return a.azimuthDeg == b.azimuthDeg && a.elevationDeg == b.elevationDeg &&
         a.orthographic == b.orthographic && a.fovYDeg == b.fovYDeg && a.eye == b.eye &&
         a.target == b.target && a.up == b.up;
}

Framing explicitFraming(const Scene3d& scene, const RenderOptions& options, const Camera& camera) {
  const double aspect = static_cast<double>(options.width) / options.height;
  Framing f;
  f.view = lookAt(*camera.eye, camera.target, camera.up);
  const double distance = (*camera.eye - camera.target).norm();
  const auto [nearest, farthest] = depthRange(f.view, scene.points);
  const double near = std::max(1e-3 * distance, nearest > 0.0 ? 0.5 * nearest : 1e-3 * distance);
  const double far = std::max(farthest * 1.5, near * 2.0) + scene.radius;
  const double fovY = camera.fovYDeg * kPi / 180.0;
  const double halfHeight = distance * std::tan(0.5 * fovY);
  f.projection = camera.orthographic ? orthographic(halfHeight * aspect, halfHeight, near, far)
                                     : perspective(fovY, aspect, near, far);
  return f;
}

const Framing& SequencePlan::framing(int index) const {
  if (frames.empty()) {
    return framings.front();
  }
  const auto at = std::lower_bound(frames.begin(), frames.end(), index);
  // A programmer's error, kept in release builds too: a framing of another frame would be
  // drawn without a word.
  ROTVIZ_CHECK(at != frames.end() && *at == index, "SequencePlan::framing: a frame not planned");
  return framings[static_cast<std::size_t>(at - frames.begin())];
}

std::vector<int> framingSamples(int frameCount) {
  if (frameCount <= kFramingSamples) {
    std::vector<int> all(static_cast<std::size_t>(std::max(frameCount, 0)));
    std::iota(all.begin(), all.end(), 0);
    return all;
  }
  std::vector<int> samples;
  samples.reserve(kFramingSamples);
  for (int j = 0; j < kFramingSamples; ++j) {
    samples.push_back(
        static_cast<int>(static_cast<long long>(j) * (frameCount - 1) / (kFramingSamples - 1)));
  }
  return samples;
}

}  // namespace rotviz::render
