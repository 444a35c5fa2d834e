// Reading a manifest's numbers in tests, and projecting world points to pixels the way the
// manifest documents it: pixel = origin + ((ndc.x + 1)/2 · width, (1 − ndc.y)/2 · height) of
// projection · view · world. One definition for every test that checks anchors against pixels.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace rotviz::test {

// A 4×4 matrix from the manifest's rows.
inline Eigen::Matrix4d matrixOf(const nlohmann::json& rows) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      m(r, c) = rows.at(r).at(c).get<double>();
    }
  }
  return m;
}

// An anchor's world point.
inline Eigen::Vector3d worldOf(const nlohmann::json& anchor) {
  const nlohmann::json& w = anchor.at("world");
  return {w.at(0).get<double>(), w.at(1).get<double>(), w.at(2).get<double>()};
}

// The pixel (x right, y down) of `world` in a picture of width×height whose corner is `origin`.
inline Eigen::Vector2d pixelOf(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection,
                               const Eigen::Vector3d& world, double width, double height,
                               const Eigen::Vector2d& origin = Eigen::Vector2d::Zero()) {
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  return origin + Eigen::Vector2d((clip.x() / clip.w() + 1.0) / 2.0 * width,
                                  (1.0 - clip.y() / clip.w()) / 2.0 * height);
}

}  // namespace rotviz::test
