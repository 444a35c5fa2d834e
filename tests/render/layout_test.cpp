// Framing and label layout without a GL context (they are GL-free): the camera fit fills the
// image less its margin and centres the figure, points are kept once each, and labels stay
// inside the image, clear of one another, each where it prefers when that place is free.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "framing.hpp"       // private to rotviz::render
#include "label_layout.hpp"  // private to rotviz::render
#include "plan.hpp"          // private to rotviz::render
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/rotation_spec.hpp"

namespace rotviz::render {
namespace {

LaidOutLabel box(float width, float height) {
  LaidOutLabel layout;
  layout.left = 0;
  layout.right = width;
  layout.top = -0.8f * height;
  layout.bottom = 0.2f * height;
  return layout;
}

TEST(Framing, FitFillsTheImageLessTheMarginAndCentres) {
  RenderOptions options;
  options.width = 800;
  options.height = 600;
  std::vector<Eigen::Vector3d> points;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> in(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    points.emplace_back(in(random) + 3.0, in(random), 0.5 * in(random));
  }
  const Scene3d scene = sceneBounds(points, {});
  for (const bool ortho : {false, true}) {
    Camera camera;
    camera.orthographic = ortho;
    const CameraFit fit = fitCamera(scene, options, camera, labelPixels(options));
    const Framing f = framingFor(fit, scene, options, camera);
    Eigen::AlignedBox2d ndc;
    for (const Eigen::Vector3d& p : points) {
      ndc.extend(projectNdc(f, p).head<2>());
    }
    // The larger side spans 1 − margin of each half; the box is centred.
    const double half = 0.5 * std::max(ndc.sizes().x(), ndc.sizes().y());
    EXPECT_NEAR(half, 1.0 - options.margin, 1e-4) << (ortho ? "orthographic" : "perspective");
    EXPECT_NEAR(ndc.center().norm(), 0.0, 1e-4);
  }
}

TEST(Framing, PointSetKeepsEachPointOnceInTheOrderFirstSeen) {
  PointSet set;
  set.add({{1, 0, 0}, {0, 1, 0}, {1, 0, 0}});
  set.add({{0, 1, 0}, {0, 0, 1}, {1, 0, 0}});
  const std::vector<Eigen::Vector3d> kept = set.take();
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(kept[1], Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(kept[2], Eigen::Vector3d(0, 0, 1));
}

// A free label goes where it prefers: beside its anchor, away from what it labels.
TEST(LabelLayout, FreeLabelTakesItsPreferredPlace) {
  Framing f{Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()};
  Figure figure;
  figure.labels.push_back(Label{"label:a", "a", {0.2, 0.1, 0}, {0, 0, 0}});
  const std::vector<LaidOutLabel> layouts = {box(30, 20)};
  const std::vector<PlacedLabel> placed = placeLabels(figure, layouts, f, 20.0, 800, 600);
  ASSERT_EQ(placed.size(), 1u);
  const Eigen::Vector2d anchor = toPixel(projectNdc(f, figure.labels[0].anchor), 800, 600);
  const Eigen::Vector2d away = toPixel(projectNdc(f, figure.labels[0].awayFrom), 800, 600);
  EXPECT_EQ(placed[0].box,
            placeLabel(figure.labels[0], layouts[0], anchor, away, 20.0, 800, 600).box);
}

// Many labels at nearby anchors (the near-linear placement looks only at nearby boxes): none
// overlaps another, and every one stays inside the image.
TEST(LabelLayout, CrowdedLabelsStayApartAndInside) {
  Framing f{Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()};
  Figure figure;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> spot(-0.8, 0.8);
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d at(spot(random), spot(random), 0);
    figure.labels.push_back(Label{"label:" + std::to_string(i), "x", at, 0.9 * at});
    figure.arrows.push_back(Arrow{Eigen::Vector3d::Zero(), at, Color{}, 0.01});
  }
  const std::vector<LaidOutLabel> layouts(figure.labels.size(), box(24, 16));
  const double fontPx = 16.0;
  const std::vector<PlacedLabel> placed = placeLabels(figure, layouts, f, fontPx, 1200, 900);
  ASSERT_EQ(placed.size(), figure.labels.size());
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const Eigen::Vector4d& a = placed[i].box;
    EXPECT_GE(a[0], 0.0);
    EXPECT_GE(a[1], 0.0);
    EXPECT_LE(a[0] + a[2], 1200.0);
    EXPECT_LE(a[1] + a[3], 900.0);
    for (std::size_t j = 0; j < i; ++j) {
      const Eigen::Vector4d& b = placed[j].box;
      const bool apart =
          a[0] >= b[0] + b[2] || b[0] >= a[0] + a[2] || a[1] >= b[1] + b[3] || b[1] >= a[1] + a[3];
      EXPECT_TRUE(apart) << "labels " << j << " and " << i << " overlap";
    }
  }
}

// Planning needs no context, only its limits: samples beyond its MSAA are supersampled within
// the pixel limit, and a size beyond its side limit is refused naming the backend.
TEST(Plan, FollowsTheContextsLimitsWithoutAContext) {
  const Composition rotation = *resolveComposition({defaultExampleSpec()});
  const auto figureAt = [&](int k) {
    return buildAnimationFrame(rotation, FigureOptions{}, k / 9.0);
  };
  RenderOptions options;
  options.width = 640;
  options.height = 480;
  options.samples = 16;
  const auto camera = [&](int) { return options.camera; };
  const ContextLimits limits{4096, 4, "test"};
  Result<SequencePlan> plan = planSequence(limits, 10, figureAt, camera, options, {});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->msaa, 4);
  EXPECT_EQ(plan->supersample, 2);
  EXPECT_EQ(plan->samples(), 16);
  EXPECT_EQ(plan->framings.size(), 1u);  // a fixed camera: one framing for all frames
  options.width = 5000;
  const Result<SequencePlan> wide = planSequence(limits, 10, figureAt, camera, options, {});
  ASSERT_FALSE(wide.ok());
  EXPECT_NE(wide.error().message.find("outside 1..4096 per side (the test context's limit)"),
            std::string::npos)
      << wide.error().message;
}

}  // namespace
}  // namespace rotviz::render
