// Which parts of a polygon the opaque polygons in front of it hide, exactly (private to
// rotviz::render; GL-free). The vector backend draws what the GL renderer draws by its depth
// buffer: the faint copy of a vector where a body hides it (pass 2b), the vector again over the
// translucent films in front of it where nothing opaque hides it (pass 3b), and a vector's rim
// where it shows. Each of these is the part of a polygon that lies behind the occluders (or in
// front of all of them), cut out along the occluders' outlines as seen from the eye.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "hidden_surface.hpp"

namespace rotviz::render {

class OcclusionIndex {
 public:
  // `toScreen`: a view-space point to its pixel, for the boxes.
  OcclusionIndex(bool orthographic,
                 std::function<Eigen::Vector2d(const Eigen::Vector3d&)> toScreen);
  // The distance below which a point lies on a plane (view-space units), for cut.
  void setEps(double eps) { eps_ = eps; }

  // Adds an opaque convex polygon (view space) of the caller's `source`; `body` marks the ones
  // that the faint copies are shown over. Polygons that are not convex as seen, or are seen edge
  // on, are left out.
  void add(const std::vector<Eigen::Vector3d>& points, int source, bool body);

  struct Hidden {
    std::vector<Eigen::Vector3d> points;
    int by = 0;  // the occluder's index, for liftOnto
  };
  // Cuts `polygon` into the parts that the occluders (bodies only when `bodiesOnly`; none of
  // `ownSource`) hide, each with the one that hides it (the nearer occluders are tried first),
  // and the parts that none hides. A point hides only when it lies more than `tolerance` behind
  // the occluder's plane.
  void cut(const std::vector<Eigen::Vector3d>& polygon, int ownSource, bool bodiesOnly,
           double tolerance, std::vector<Hidden>* hidden,
           std::vector<std::vector<Eigen::Vector3d>>* seen) const;

  // Whether the cuts together passed the hiding's budget (HidingBudget: the pieces made, and
  // the tests of a piece against an occluder, each candidate looked up counted as one). Crossing
  // objects multiply both as they do the painting order's. Past it, cut hides nothing more: the
  // page is not to be drawn, and is refused in seconds.
  [[nodiscard]] bool overBudget() const {
    return tests_ > budget_.tests || pieces_ > budget_.pieces;
  }
  [[nodiscard]] const HidingBudget& budget() const { return budget_; }

  // Moves `points` along the lines of sight onto occluder `by`'s plane, then `lift` towards the
  // eye: where it projects, just in front of the occluder. Returns the depth to paint it at
  // among the others lifted onto occluders (ViewPrimitive::sortDepth): the occluder's centre's,
  // lifted as far, so that what is lifted onto one occluder is painted in the order of its lift.
  double liftOnto(std::vector<Eigen::Vector3d>& points, int by, double lift) const;

 private:
  struct HalfSpace {
    Eigen::Vector3d n;
    double d = 0.0;  // kept where n·x + d >= 0
  };
  struct Occluder {
    HalfSpace facing;                // the polygon's plane, positive towards the eye
    std::vector<HalfSpace> outline;  // the wedge of sight lines through it
    Eigen::AlignedBox2d box;         // on the screen
    double nearest = 0.0;            // the largest view z
    Eigen::Vector3d centre;
    int source = 0;
    bool body = false;
  };
  [[nodiscard]] std::vector<int> candidates(const Eigen::AlignedBox2d& box) const;

  bool orthographic_;
  double eps_ = 1e-9;
  std::function<Eigen::Vector2d(const Eigen::Vector3d&)> toScreen_;
  std::vector<Occluder> occluders_;
  // A grid of cells of kCell pixels over the screen: the occluders whose boxes meet each cell.
  static constexpr double kCell = 32.0;
  mutable std::vector<std::vector<int>> cells_;
  mutable Eigen::AlignedBox2i grid_;
  mutable Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  mutable Eigen::Vector2d cellSize_ = Eigen::Vector2d::Constant(kCell);
  mutable bool indexed_ = false;
  mutable std::vector<unsigned> seenStamp_;
  mutable unsigned stamp_ = 0;
  mutable std::uint64_t tests_ = 0;
  mutable std::size_t pieces_ = 0;
  HidingBudget budget_;
  void index() const;
  [[nodiscard]] Eigen::AlignedBox2i cellsOf(const Eigen::AlignedBox2d& box) const;
};

// The area of a polygon in view space.
double polygonArea(const std::vector<Eigen::Vector3d>& points);

}  // namespace rotviz::render
