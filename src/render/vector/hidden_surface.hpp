// Exact hiding for vector output (private to rotviz::render; GL-free): the figure's flat
// polygons and line segments in view space, ordered back to front by a BSP tree over the
// polygons' planes, each polygon and segment split where another polygon's plane crosses it, so
// that painting them in that order leaves every point showing what is nearest to the eye
// (Fuchs, Kedem and Naylor, "On visible surface generation by a priori tree structures", 1980).
// Translucent polygons come out in the order alpha blending needs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

// A convex planar polygon (at least three points, in order) or a segment (two points), in view
// space: the eye at the origin looking along −z (perspective), or from +z far away
// (orthographic).
struct ViewPrimitive {
  std::vector<Eigen::Vector3d> points;
  Color color;     // straight alpha
  int source = 0;  // the caller's index of what it came from (kept by the pieces)
  bool segment = false;
  // Whether its plane may split others (else it is only split, and ordered by depth among the
  // others that do not split in its cell: for faint copies, whose order matters little).
  bool splits = true;
  // For those that do not split: the depth to order them by in their cell (the larger the
  // nearer: view z in orthographic views, minus the distance from the eye in perspective ones);
  // NaN: their centre's.
  double sortDepth = std::numeric_limits<double>::quiet_NaN();
  // For polygons: which edges (edge k from points[k] to the next) a neighbour of the same surface
  // shares, so that the seam stroke that hides the background between the two (VectorCanvas::
  // polygon) goes along them and not along the surface's outline, which it would thicken;
  // empty: all of them. A cut made by the hiding is such an edge.
  std::vector<std::uint8_t> inner = {};
  // The seam's width in pixels when it must be narrower than the usual (a thin surface's
  // facets, whose seams would otherwise reach past its outline and thicken it); < 0: the usual.
  double seamPx = -1.0;
  // For segments: whether each end is an end of the original segment (not a cut).
  bool startIsEnd = true;
  bool endIsEnd = true;
  // Primitives of one unit (≥ 0) stay in one group when the hiding takes apart what is seen
  // apart (paintersOrder's `apart`): a vector, whose rim is painted under its first face; −1:
  // none.
  int unit = -1;
};

// What the exact hiding may cost before it gives up: the pieces it may cut the primitives into
// (each about 250 bytes), and the tests of a polygon against a plane (the time: about 10⁸ a
// second). Crossing objects multiply the pieces (n discs that all cross cut one another into
// about n² pieces, and each piece is tested at each level of the tree), so without a bound
// 400 crossing discs ran out of memory and 2000 vectors took 24 GB.
struct HidingBudget {
  std::size_t pieces = 1'000'000;
  std::uint64_t tests = 400'000'000;
};

// The one-line error of a figure whose hiding would pass `budget`; `what` is the work it was
// given ("cut the figure's 24437 polygons and lines").
Error overBudgetError(const std::string& what, const HidingBudget& budget);

// Newell's normal of a polygon (not normalised; zero for one without area): its plane's normal
// even when some of its points nearly coincide.
Eigen::Vector3d newellNormal(const std::vector<Eigen::Vector3d>& points);

// The primitives in painting order, back to front, polygons and segments split where needed.
// A segment lying on a polygon's plane is painted after that polygon. Deterministic: the same
// input gives the same output. `scale` is the size of the scene (for the tolerance on planes).
// An error, naming the budget, when the work would pass it.
//
// What is seen apart needs no order: wherever the primitives of a cell fall into groups whose
// boxes as seen (x/−z and y/−z in perspective, x and y in orthographic views) lie more than
// `apart` from one another, each group is ordered on its own and none is cut by another's
// planes. `apart` is to cover what painting adds round a primitive (strokes, seams, the
// antialiasing); < 0: nothing is taken apart (every primitive is ordered against every other).
Result<std::vector<ViewPrimitive>> paintersOrder(std::vector<ViewPrimitive> primitives,
                                                 bool orthographic, double scale,
                                                 const HidingBudget& budget = {},
                                                 double apart = -1.0);

}  // namespace rotviz::render
