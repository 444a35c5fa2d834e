// The default view keeps what the figure is about off the line of sight: an arrow pointing at
// the viewer reads as a blob (issue: p in Tseng's figure). Angles checked from the view's own
// direction, by hand for the default figure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotviz/scene/figure.hpp"

namespace rotviz {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d sightOf(const Eigen::Vector2d& view) {
  const double az = view.x() * kPi / 180.0;
  const double el = view.y() * kPi / 180.0;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

// The angle in degrees between a direction and the line of sight (either way along it).
double offSight(const Eigen::Vector2d& view, const Eigen::Vector3d& d) {
  return std::acos(std::min(1.0, std::abs(sightOf(view).dot(d.normalized())))) * 180.0 / kPi;
}

Composition compose(const std::string& text) {
  Result<RotationSpec> spec = parseRotationSpec(text, "test");
  EXPECT_TRUE(spec.ok());
  Result<Composition> c = resolveComposition({*spec});
  EXPECT_TRUE(c.ok());
  return *c;
}

TEST(FigureView, TheDefaultFigureKeepsTheDefaultView) {
  // Seen from (−120°, 25°): p = (1, 1, 0)/√2 is 29° off the line of sight, v_f = −z 65°.
  const Result<Composition> example = resolveComposition({defaultExampleSpec()});
  const Eigen::Vector2d preferred(-120, 25);
  EXPECT_EQ(figureView(*example, FigureOptions{}, preferred), preferred);
  EXPECT_NEAR(offSight(preferred, Eigen::Vector3d(1, 1, 0)), 29.0, 0.5);
}

TEST(FigureView, AnAxisAlongTheLineOfSightTurnsTheView) {
  // The axis straight at the default camera.
  const Eigen::Vector2d preferred(-120, 25);
  const Eigen::Vector3d axis = sightOf(preferred);
  char spec[160];
  std::snprintf(spec, sizeof spec, "axis=%.17g,%.17g,%.17g;angle=60", axis.x(), axis.y(), axis.z());
  const Composition c = compose(spec);
  const Eigen::Vector2d view = figureView(c, FigureOptions{}, preferred);
  EXPECT_NE(view, preferred);
  const Eigen::Vector3d vi = figureVector(c, std::nullopt);
  for (const Eigen::Vector3d& d : {axis, vi, Eigen::Vector3d(c.result.apply(vi))}) {
    EXPECT_GE(offSight(view, d), kMinSightAngleDeg) << d.transpose();
  }
  // The nearest such view: a 15° step of azimuth at 25° turns the sight by only 13.6°, so the
  // elevation goes to 15° as well.
  EXPECT_EQ(std::abs(view.x() - preferred.x()), 15.0);
  EXPECT_EQ(view.y(), 15.0);
}

}  // namespace
}  // namespace rotviz
