// Exact hiding for vector output: the painting order of polygons and segments, checked by
// painting them into a coarse grid of rays from the eye and comparing each ray's last painted
// primitive with the nearest one the ray hits.
#include "hidden_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

namespace rotviz::render {
namespace {

ViewPrimitive polygon(std::vector<Eigen::Vector3d> points, int source) {
  ViewPrimitive p;
  p.points = std::move(points);
  p.source = source;
  return p;
}

// Where the ray from the eye (origin) through (x, y, −1) meets the convex polygon, as the
// distance along the ray; nullopt when it misses.
std::optional<double> hit(const ViewPrimitive& p, double x, double y) {
  const Eigen::Vector3d d(x, y, -1.0);
  const Eigen::Vector3d n = (p.points[1] - p.points[0]).cross(p.points[2] - p.points[0]);
  const double denominator = n.dot(d);
  if (std::abs(denominator) < 1e-12) {
    return std::nullopt;
  }
  const double t = n.dot(p.points[0]) / denominator;
  const Eigen::Vector3d q = t * d;
  double sign = 0.0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const Eigen::Vector3d& a = p.points[i];
    const Eigen::Vector3d& b = p.points[(i + 1) % p.points.size()];
    const double s = (b - a).cross(q - a).dot(n);
    if (sign == 0.0) {
      sign = s;
    } else if (s * sign < 0.0) {
      return std::nullopt;
    }
  }
  return t;
}

// Every ray of a grid shows the nearest polygon once the painted order is applied, whether what
// is seen apart is ordered apart (`apart` ≥ 0) or not.
void expectExactHiding(const std::vector<ViewPrimitive>& input, double apart) {
  const std::vector<ViewPrimitive> painted = paintersOrder(input, false, 1.0, {}, apart).value();
  int rays = 0;
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double x = -0.3 + 0.6 * i / 60.0 + 1e-4;
      const double y = -0.3 + 0.6 * j / 60.0 + 2e-4;
      std::optional<int> nearest;
      double best = 1e300;
      for (const ViewPrimitive& p : input) {
        if (const std::optional<double> t = hit(p, x, y); t && *t < best) {
          best = *t;
          nearest = p.source;
        }
      }
      std::optional<int> last;
      for (const ViewPrimitive& p : painted) {
        if (!p.segment && hit(p, x, y)) {
          last = p.source;
        }
      }
      EXPECT_EQ(last, nearest) << "ray through (" << x << ", " << y << "), apart " << apart;
      rays += nearest ? 1 : 0;
    }
  }
  EXPECT_GT(rays, 100);  // the test sees something
}

void expectExactHiding(const std::vector<ViewPrimitive>& input) {
  for (const double apart : {-1.0, 0.0, 0.002}) {
    expectExactHiding(input, apart);
  }
}

TEST(HiddenSurface, TwoPolygonsThatCrossAreSplitWhereTheyCross) {
  // A cyclic overlap no sort by depth can order: each polygon is nearer than the other over
  // part of its area.
  const std::vector<ViewPrimitive> input = {
      polygon({{-1, -0.5, -5}, {1, -0.5, -3}, {1, 0.5, -3}, {-1, 0.5, -5}}, 0),
      polygon({{-1, -0.5, -3}, {1, -0.5, -5}, {1, 0.5, -5}, {-1, 0.5, -3}}, 1)};
  const std::vector<ViewPrimitive> painted = paintersOrder(input, false, 1.0).value();
  EXPECT_EQ(painted.size(), 3U);  // one of them cut in two
  expectExactHiding(input);
}

TEST(HiddenSurface, ThreePolygonsInACycleAreOrdered) {
  // Three strips that overlap in a cycle (A over B over C over A), each tilted.
  std::vector<ViewPrimitive> input;
  for (int k = 0; k < 3; ++k) {
    const double angle = 2.0 * 3.14159265358979 * k / 3.0;
    const Eigen::Vector2d along(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d across(-along.y(), along.x());
    const auto at = [&](double s, double w, double z) {
      const Eigen::Vector2d q = s * along + w * across + 0.1 * across;
      return Eigen::Vector3d(q.x(), q.y(), z);
    };
    input.push_back(polygon(
        {at(-1.2, -0.1, -4.0), at(1.2, -0.1, -6.0), at(1.2, 0.1, -6.0), at(-1.2, 0.1, -4.0)}, k));
  }
  expectExactHiding(input);
}

TEST(HiddenSurface, RandomTrianglesGiveTheNearestEverywhere) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<ViewPrimitive> input;
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d centre(0.8 * coordinate(random), 0.8 * coordinate(random),
                                 -5.0 + coordinate(random));
    std::vector<Eigen::Vector3d> points;
    for (int v = 0; v < 3; ++v) {
      points.push_back(centre + 0.5 * Eigen::Vector3d(coordinate(random), coordinate(random),
                                                      coordinate(random)));
    }
    input.push_back(polygon(points, k));
  }
  expectExactHiding(input);
}

TEST(HiddenSurface, ASegmentBehindAPolygonIsPaintedBeforeItAndOneInFrontAfter) {
  std::vector<ViewPrimitive> input = {
      polygon({{-1, -1, -5}, {1, -1, -5}, {1, 1, -5}, {-1, 1, -5}}, 0)};
  ViewPrimitive behind;
  behind.segment = true;
  behind.points = {{-2, 0, -6}, {2, 0, -6}};
  behind.source = 1;
  ViewPrimitive crossing = behind;
  crossing.points = {{0, -2, -6}, {0, 2, -4}};  // through the polygon at y = 0
  crossing.source = 2;
  input.push_back(behind);
  input.push_back(crossing);
  const std::vector<ViewPrimitive> painted = paintersOrder(input, false, 1.0).value();
  std::vector<int> order;
  for (const ViewPrimitive& p : painted) {
    order.push_back(p.source);
  }
  // The segment behind before the polygon; the crossing one cut at the plane, its far half
  // before and its near half after.
  ASSERT_EQ(painted.size(), 4U);
  const auto position = [&](int source, bool nearHalf) {
    for (std::size_t i = 0; i < painted.size(); ++i) {
      const ViewPrimitive& p = painted[i];
      if (p.source == source && (source != 2 || (p.points[1].z() > -5.0 + 1e-9) == nearHalf)) {
        return static_cast<int>(i);
      }
    }
    return -1;
  };
  EXPECT_LT(position(1, false), position(0, false));
  EXPECT_LT(position(2, false), position(0, false));
  EXPECT_GT(position(2, true), position(0, false));
  for (const ViewPrimitive& p : painted) {
    if (p.source == 2) {
      EXPECT_NE(p.startIsEnd, p.endIsEnd);  // each half has one original end and one cut
    }
  }
}

TEST(HiddenSurface, OrthographicViewsPaintFromFarZ) {
  const std::vector<ViewPrimitive> input = {
      polygon({{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}}, 0),
      polygon({{-1, -1, -7}, {1, -1, -7}, {1, 1, -7}, {-1, 1, -7}}, 1)};
  for (const bool orthographic : {false, true}) {
    const std::vector<ViewPrimitive> painted = paintersOrder(input, orthographic, 1.0).value();
    ASSERT_EQ(painted.size(), 2U);
    EXPECT_EQ(painted[0].source, 1);
    EXPECT_EQ(painted[1].source, 0);
  }
}

TEST(HiddenSurface, DegenerateInputIsDropped) {
  std::vector<ViewPrimitive> input = {polygon({{0, 0, -5}, {1, 0, -5}, {2, 0, -5}}, 0)};
  ViewPrimitive dot;
  dot.segment = true;
  dot.points = {{0, 0, -5}, {0, 0, -5}};
  input.push_back(dot);
  EXPECT_TRUE(paintersOrder(input, false, 1.0).value().empty());
}

// Large triangles at random (seeded) in one box, most of them crossing one another, so that the
// exact hiding cuts them into many more pieces than there are.
std::vector<ViewPrimitive> crossingTriangles(int n) {
  std::mt19937 random(34);
  std::uniform_real_distribution<double> at(-1.0, 1.0);
  std::vector<ViewPrimitive> out;
  for (int i = 0; i < n; ++i) {
    std::vector<Eigen::Vector3d> points;
    for (int k = 0; k < 3; ++k) {
      points.emplace_back(at(random), at(random), -5.0 + at(random));
    }
    out.push_back(polygon(std::move(points), i));
  }
  return out;
}

// The work has a bound that is checked as it grows: past it the order is refused with one line
// naming the budget (2000 random vectors took 24 GB; 400 crossing discs ran out of memory).
TEST(HiddenSurface, TheWorkIsBounded) {
  const std::vector<ViewPrimitive> fan = crossingTriangles(60);
  const Result<std::vector<ViewPrimitive>> fits = paintersOrder(fan, false, 1.0);
  ASSERT_TRUE(fits.ok()) << fits.error().message();
  EXPECT_GT(fits->size(), 300u);  // they do cross
  HidingBudget small;
  small.pieces = 300;
  const Result<std::vector<ViewPrimitive>> over = paintersOrder(fan, false, 1.0, small);
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.error().message().find("into more than 300 pieces"), std::string::npos)
      << over.error().message();
  HidingBudget quick;
  quick.tests = 1000;
  EXPECT_FALSE(paintersOrder(fan, false, 1.0, quick).ok());
}

// Pairs of polygons that cross, in a row across the view, each tilted along y, one pair a little
// deeper than the last: each pair is cut once where its two cross, and no pair by the planes of
// the others, which it is seen apart from (without the groups, each pair's planes cut the other
// pairs too). Seeded random small triangles strewn over the view, many of them seen apart, give
// the nearest everywhere either way, in fewer pieces.
TEST(HiddenSurface, WhatIsSeenApartIsNotCutByTheOthersPlanes) {
  std::vector<ViewPrimitive> row;
  for (int k = 0; k < 12; ++k) {
    const double x = 5.0 * (-0.25 + 0.5 * k / 11.0);  // seen at x/5
    const double w = 0.05;
    const double z = -5.0 + 0.02 * k;
    row.push_back(polygon({{x - w, -0.5, z - 0.1},
                           {x + w, -0.5, z - 0.1},
                           {x + w, 0.5, z + 0.1},
                           {x - w, 0.5, z + 0.1}},
                          2 * k));
    row.push_back(polygon({{x - w, -0.5, z + 0.1},
                           {x + w, -0.5, z + 0.1},
                           {x + w, 0.5, z - 0.1},
                           {x - w, 0.5, z - 0.1}},
                          2 * k + 1));
  }
  const std::size_t together = paintersOrder(row, false, 1.0).value().size();
  const std::size_t apart = paintersOrder(row, false, 1.0, {}, 0.001).value().size();
  EXPECT_EQ(apart, 3U * 12U);
  EXPECT_GT(together, apart);
  expectExactHiding(row);

  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<ViewPrimitive> strewn;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d centre(1.4 * coordinate(random), 1.4 * coordinate(random),
                                 -5.0 + coordinate(random));
    std::vector<Eigen::Vector3d> points;
    for (int v = 0; v < 3; ++v) {
      points.push_back(centre + 0.12 * Eigen::Vector3d(coordinate(random), coordinate(random),
                                                       coordinate(random)));
    }
    strewn.push_back(polygon(points, k));
  }
  EXPECT_LT(paintersOrder(strewn, false, 1.0, {}, 0.001).value().size(),
            paintersOrder(strewn, false, 1.0).value().size());
  expectExactHiding(strewn);
}

// The primitives of one unit stay in one group however far apart they are seen: two squares of
// one unit at the left and the right, with a pair that crosses between them, are ordered with
// the pair as the five are without the groups; without the unit, each square is ordered apart
// from the pair. A segment goes with its group. (Four more squares far above and below make the
// cell large enough to be looked at for groups.)
TEST(HiddenSurface, AUnitIsNotTakenApart) {
  std::vector<ViewPrimitive> input = {
      polygon({{1.8, -0.2, -5}, {2.2, -0.2, -5}, {2.2, 0.2, -5}, {1.8, 0.2, -5}}, 0),
      polygon({{-0.3, -0.5, -5.5}, {0.3, -0.5, -5.5}, {0.3, 0.5, -4.5}, {-0.3, 0.5, -4.5}}, 1),
      polygon({{-0.3, -0.5, -4.5}, {0.3, -0.5, -4.5}, {0.3, 0.5, -5.5}, {-0.3, 0.5, -5.5}}, 2),
      polygon({{-2.2, -0.2, -5}, {-1.8, -0.2, -5}, {-1.8, 0.2, -5}, {-2.2, 0.2, -5}}, 3)};
  ViewPrimitive line;
  line.segment = true;
  line.points = {{1.9, 0.1, -4.95}, {2.1, 0.1, -5.05}};  // through square 0's plane alone
  line.source = 4;
  input.push_back(line);
  const std::vector<ViewPrimitive> five = input;
  for (int k = 0; k < 4; ++k) {
    const double x = k % 2 == 0 ? -0.5 : 0.5;
    const double y = k < 2 ? -3.0 : 3.0;
    input.push_back(polygon({{x - 0.1, y - 0.1, -6},
                             {x + 0.1, y - 0.1, -6},
                             {x + 0.1, y + 0.1, -6},
                             {x - 0.1, y + 0.1, -6}},
                            10 + k));
  }
  // The sources in painting order, of the five alone.
  const auto sources = [](const Result<std::vector<ViewPrimitive>>& painted) {
    std::vector<int> out;
    for (const ViewPrimitive& p : painted.value()) {
      if (p.source < 10) {
        out.push_back(p.source);
      }
    }
    return out;
  };
  const std::vector<int> alone = sources(paintersOrder(five, false, 1.0));
  const std::vector<int> apart = sources(paintersOrder(input, false, 1.0, {}, 0.01));
  EXPECT_NE(apart, alone);
  // The segment is cut by square 0's plane either way, its far half before the square, its near
  // half after.
  for (const std::vector<int>& order : {alone, apart}) {
    ASSERT_EQ(std::count(order.begin(), order.end(), 4), 2);
    const auto first = std::find(order.begin(), order.end(), 4);
    const auto square = std::find(order.begin(), order.end(), 0);
    EXPECT_LT(first, square);
    EXPECT_GT(std::find(first + 1, order.end(), 4), square);
  }
  input[0].unit = 7;
  input[3].unit = 7;
  EXPECT_EQ(sources(paintersOrder(input, false, 1.0, {}, 0.01)), alone);
}

}  // namespace
}  // namespace rotviz::render
