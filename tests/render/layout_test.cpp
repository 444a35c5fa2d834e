// Framing, label layout and draw lists without a GL context (they are GL-free): the camera fit
// fills the image less its margin and centres the figure, points are kept once each, labels stay
// inside the image, clear of one another, each where it prefers when that place is free; a
// figure's draw list puts every arrow's and arc's head at its tip, marks an arrow along the line
// of sight, keeps every other head pointed from any view, and says what a frame redraws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "draw_list.hpp"     // private to rotviz::render
#include "framing.hpp"       // private to rotviz::render
#include "label_layout.hpp"  // private to rotviz::render
#include "plan.hpp"          // private to rotviz::render
#include "rotviz/core/orthogonal.hpp"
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

// A camera at elevation ±90 looks straight down (up) the z axis, as --print-scene says, and its
// picture is the limit of the elevations below: the same as at 89.99°, within the difference
// of 0.01° (it was clamped to 89.9°, so 90 drew 89.9).
TEST(Framing, ThePolesAreDrawnAtThemAndTurnSmoothlyIntoThem) {
  RenderOptions options;
  options.width = 400;
  options.height = 300;
  const Scene3d scene = sceneBounds({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, -1}}, {});
  for (const double pole : {90.0, -90.0}) {
    Camera camera;
    camera.azimuthDeg = -120.0;
    camera.elevationDeg = pole;
    EXPECT_NEAR((viewDirection(camera) - Eigen::Vector3d(0, 0, pole > 0 ? 1 : -1)).norm(), 0.0,
                1e-12);
    const CameraFit fit = fitCamera(scene, options, camera, labelPixels(options));
    const Framing at = framingFor(fit, scene, options, camera);
    camera.elevationDeg = pole > 0 ? 89.99 : -89.99;
    const auto furthestFrom = [&](const Framing& other) {
      double furthest = 0.0;
      for (const Eigen::Vector3d& p : scene.points) {
        furthest = std::max(furthest, (toPixel(projectNdc(at, p), 400, 300) -
                                       toPixel(projectNdc(other, p), 400, 300))
                                          .norm());
      }
      return furthest;
    };
    const double near = furthestFrom(framingFor(fit, scene, options, camera));
    EXPECT_LT(near, 0.05) << pole;
    // And not the 89.9° it was clamped to, ten times as far.
    camera.elevationDeg = pole > 0 ? 89.9 : -89.9;
    EXPECT_GT(furthestFrom(framingFor(fit, scene, options, camera)), 5.0 * near) << pole;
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
            placeLabel(figure.labels[0], layouts[0], LabelSpot{anchor, away}, 20.0, 800, 600).box);
}

// An arrowhead where the label would go: the label takes the nearest place clear of it, within
// twice its height of its anchor; a wide label on a diagonal keeps its corner by the anchor.
TEST(LabelLayout, KeepsClearOfArrowheadsAndNearItsAnchor) {
  Framing f{Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()};
  Figure figure;
  figure.labels.push_back(Label{"label:a", "a", {0.2, 0.1, 0}, {0, 0, 0}});
  const std::vector<LaidOutLabel> layouts = {box(30, 20)};
  const Eigen::Vector2d anchor = toPixel(projectNdc(f, figure.labels[0].anchor), 800, 600);
  const Eigen::Vector2d away = toPixel(projectNdc(f, figure.labels[0].awayFrom), 800, 600);
  const Eigen::Vector4d free =
      placeLabel(figure.labels[0], layouts[0], LabelSpot{anchor, away}, 20.0, 800, 600).box;
  // A head over the middle of the preferred place.
  const Eigen::Vector2d middle = free.head<2>() + 0.5 * free.tail<2>();
  const std::vector<HeadBox> heads = {HeadBox{
      Eigen::Vector3d::Zero(),
      Eigen::AlignedBox2d(middle - Eigen::Vector2d(12, 8), middle + Eigen::Vector2d(12, 8))}};
  const std::vector<PlacedLabel> placed = placeLabels(figure, layouts, f, 20.0, 800, 600, heads);
  ASSERT_EQ(placed.size(), 1u);
  const Eigen::Vector4d& b = placed[0].box;
  const Eigen::AlignedBox2d labelBox(b.head<2>(), b.head<2>() + b.tail<2>());
  EXPECT_FALSE(labelBox.intersects(heads[0].box)) << b.transpose();
  EXPECT_LE(labelBox.exteriorDistance(anchor), kMaxLabelDistance * b[3]);

  // A label 400 px wide up and to the right of its anchor: beyond it along the diagonal its box
  // would lie ~140 px away; corner-aligned, within two heights.
  Figure wide;
  wide.labels.push_back(Label{"label:w", "w", {0.2, 0.2, 0}, {0, 0, 0}});
  const std::vector<LaidOutLabel> wideLayout = {box(400, 20)};
  const std::vector<PlacedLabel> wideLabel = placeLabels(wide, wideLayout, f, 20.0, 1600, 1200);
  const Eigen::Vector4d& w = wideLabel.at(0).box;
  const Eigen::Vector2d wideAnchor = toPixel(projectNdc(f, wide.labels[0].anchor), 1600, 1200);
  EXPECT_LE(
      Eigen::AlignedBox2d(w.head<2>(), w.head<2>() + w.tail<2>()).exteriorDistance(wideAnchor),
      kMaxLabelDistance * w[3]);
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
  ASSERT_TRUE(plan.ok()) << plan.error().message();
  EXPECT_EQ(plan->msaa, 4);
  EXPECT_EQ(plan->supersample, 2);
  EXPECT_EQ(plan->samples(), 16);
  EXPECT_EQ(plan->framings.size(), 1u);  // a fixed camera: one framing for all frames
  options.width = 5000;
  const Result<SequencePlan> wide = planSequence(limits, 10, figureAt, camera, options, {});
  ASSERT_FALSE(wide.ok());
  EXPECT_NE(wide.error().message().find("outside 1..4096 per side (the test context's limit)"),
            std::string::npos)
      << wide.error().message();
}

// A plan of `frames` frames of the default example's motion at 640x480, on a test context.
SequencePlan motionPlan(const Composition& rotation, int frames, RenderOptions options = {}) {
  options.width = 640;
  options.height = 480;
  const auto figureAt = [&](int k) {
    return buildAnimationFrame(rotation, FigureOptions{}, k / double(frames - 1));
  };
  const auto camera = [&](int) { return options.camera; };
  return *planSequence(ContextLimits{4096, 4, "test"}, frames, figureAt, camera, options, {});
}

Eigen::Vector3d apexOf(const DrawItem& item) {  // the unit shapes' z = 1 end
  return (item.model * Eigen::Vector4d(0, 0, 1, 1)).head<3>();
}

// Each arrow is a shaft from its tail and a head whose apex is its tip; each arc a tube and a
// head whose apex is the arc's end, T(θ) applied to its start about its axis.
TEST(DrawList, HeadsEndAtTheTips) {
  const Composition rotation = *resolveComposition({defaultExampleSpec()});
  const Figure figure = buildRotationFigure(rotation, FigureOptions{});
  const DrawList list = buildDrawList(figure, motionPlan(rotation, 2), 1);
  std::size_t expected = figure.meshes.size() + figure.points.size() + figure.discs.size();
  for (const Arrow& a : figure.arrows) {
    expected += a.head ? 2 : 1;
  }
  for (const Arc& a : figure.arcs) {
    expected += a.head ? 2 : 1;
  }
  // The casings (the rims around the cased arrows and arcs) aside: each of the same shape as
  // the item it rims, in the figure's casing colour.
  std::vector<DrawItem> items;
  std::size_t casings = 0;
  for (const DrawItem& item : list.items) {
    if (!item.casing) {
      items.push_back(item);
      continue;
    }
    ++casings;
    ASSERT_GE(item.rims, 0);
    const DrawItem& core = list.items.at(static_cast<std::size_t>(item.rims));
    EXPECT_FALSE(core.casing);
    EXPECT_EQ(core.shape, item.shape);
    EXPECT_EQ(item.color.r, figure.casing.r);
    EXPECT_EQ(item.color.a, 1.0f);
  }
  EXPECT_GT(casings, 0u);
  ASSERT_EQ(items.size(), expected);
  std::size_t at = 0;
  for (const Arrow& a : figure.arrows) {
    const DrawItem& shaft = items[at++];
    EXPECT_EQ(shaft.shape, Shape::Cylinder);
    EXPECT_LT((shaft.model.col(3).head<3>() - a.from).norm(), 1e-12);
    if (a.head) {
      const DrawItem& head = items[at++];
      EXPECT_EQ(head.shape, Shape::Cone);
      EXPECT_LT((apexOf(head) - a.to).norm(), 1e-12);
      // The shaft ends inside the head, so no gap shows between them.
      EXPECT_GT((apexOf(shaft) - a.from).norm(), (head.model.col(3).head<3>() - a.from).norm());
    }
  }
  ASSERT_FALSE(figure.arcs.empty());
  for (const Arc& a : figure.arcs) {
    const DrawItem& tube = items[at++];
    EXPECT_EQ(tube.shape, Shape::Tube);
    EXPECT_EQ(tube.arc, &a);
    ASSERT_NE(tube.tube, nullptr);
    EXPECT_GT(tube.tube->indices.size(), 0u);
    if (a.head) {
      const Eigen::Vector3d end =
          a.center + rodrigues(1, a.axis, a.angleRad) * (a.start - a.center);
      EXPECT_LT((apexOf(items[at++]) - end).norm(), 1e-9);
    }
  }
}

// Between two frames of one camera, only what moves differs: the static layer's key is the same,
// and it changes with the background; every moving item and label is inside a dirty box.
TEST(DrawList, FramesShareTheirStaticLayerAndRedrawWhatMoves) {
  const Composition rotation = *resolveComposition({defaultExampleSpec()});
  const SequencePlan plan = motionPlan(rotation, 5);
  const auto frame = [&](int k) { return buildAnimationFrame(rotation, FigureOptions{}, k / 4.0); };
  const Figure first = frame(1);
  const Figure second = frame(3);
  const DrawList a = buildDrawList(first, plan, 1);
  const DrawList b = buildDrawList(second, plan, 3);
  EXPECT_TRUE(a.staticKey(plan.options, 1280, 960, 4) == b.staticKey(plan.options, 1280, 960, 4));
  RenderOptions dark = plan.options;
  dark.background = Color{0.0f, 0.0f, 0.0f, 1.0f};
  EXPECT_FALSE(a.staticKey(plan.options, 1280, 960, 4) == a.staticKey(dark, 1280, 960, 4));
  EXPECT_FALSE(a.staticKey(plan.options, 1280, 960, 4) == a.staticKey(plan.options, 640, 480, 4));

  const std::vector<Eigen::AlignedBox2d> dirty = b.dirtyBoxes(plan.options);
  const auto covered = [&](const Eigen::Vector2d& pixel) {
    return std::any_of(dirty.begin(), dirty.end(),
                       [&](const Eigen::AlignedBox2d& box) { return box.contains(pixel); });
  };
  int moving = 0;
  for (const DrawItem& item : b.items) {
    if (item.moves && item.shape != Shape::Tube) {
      ++moving;
      EXPECT_TRUE(covered(toPixel(projectNdc(*b.framing, apexOf(item)), 640, 480)));
    }
  }
  EXPECT_GT(moving, 0);
  for (const PlacedLabel& label : b.labels) {
    EXPECT_TRUE(covered(label.box.head<2>() + 0.5 * label.box.tail<2>())) << label.label->text;
  }
  // The anchors: the figure's named points and each label, at their projections.
  const std::map<std::string, Anchor> anchors = b.anchors(second, 640, 480);
  for (const auto& [name, world] : second.anchors) {
    ASSERT_EQ(anchors.count(name), 1u) << name;
    EXPECT_LT((anchors.at(name).pixel - toPixel(projectNdc(*b.framing, world), 640, 480)).norm(),
              1e-9);
  }
  for (const PlacedLabel& label : b.labels) {
    ASSERT_EQ(anchors.count(label.label->name), 1u);
    EXPECT_TRUE(anchors.at(label.label->name).textBox.has_value());
  }
}

// The still figure's plan at 640x480 from azimuth and elevation `view` (perspective, or
// orthographic), on a test context.
SequencePlan stillPlan(const Figure& figure, double azimuthDeg, double elevationDeg,
                       bool orthographic = false) {
  RenderOptions options;
  options.width = 640;
  options.height = 480;
  options.camera.azimuthDeg = azimuthDeg;
  options.camera.elevationDeg = elevationDeg;
  options.camera.orthographic = orthographic;
  const auto figureAt = [&](int) { return figure; };
  const auto camera = [&](int) { return options.camera; };
  return *planSequence(ContextLimits{4096, 4, "test"}, 1, figureAt, camera, options, {});
}

// An arrow along the line of sight is marked as drawings mark a vector normal to the page: v_f
// = (0, 0, -1) seen from below points at the eye (a ring round its tip facing the eye, and a dot
// on the tip: ⊙), seen from above away from it (the ring round its head's base and a cross on
// it: ⊗). The ring is in its head box, and v_f's label lies outside the ring. The default view
// marks nothing.
TEST(DrawList, ArrowsAlongTheLineOfSightAreMarked) {
  const Composition rotation = *resolveComposition({defaultExampleSpec()});
  const Figure figure = buildRotationFigure(rotation, FigureOptions{});
  const Eigen::Vector3d tip = figure.anchors.at("vf_tip");
  ASSERT_LT((tip - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  const auto rings = [](const DrawList& list) {
    std::vector<const DrawItem*> out;
    for (const DrawItem& item : list.items) {
      if (item.shape == Shape::Tube && item.arc == nullptr && !item.casing) {
        out.push_back(&item);
      }
    }
    return out;
  };
  const DrawList plain = buildDrawList(figure, stillPlan(figure, -120.0, 25.0), 0);
  EXPECT_TRUE(rings(plain).empty());

  for (const double elevation : {-84.0, 84.0}) {
    SCOPED_TRACE(elevation);
    const bool towards = elevation < 0.0;
    const SequencePlan plan = stillPlan(figure, -120.0, elevation);
    const DrawList list = buildDrawList(figure, plan, 0);
    const std::vector<const DrawItem*> marked = rings(list);
    ASSERT_GE(marked.size(), 1u);  // v_f's (the z axis, nearly along the sight too, has one)
    // v_f's ring: the one whose centre lies on v_f's line, at the tip or the head's base.
    const Eigen::Vector3d eye = plan.framing(0).view.inverse().block<3, 1>(0, 3);
    const DrawItem* ring = nullptr;
    Eigen::Vector3d centre;
    for (const DrawItem* r : marked) {
      const Eigen::Vector3d c = r->bounds.center();
      if (c.head<2>().norm() < 0.01 && c.z() < -0.5) {
        ring = r;
        centre = c;
      }
    }
    ASSERT_NE(ring, nullptr);
    const auto vf = std::find_if(figure.arrows.begin(), figure.arrows.end(),
                                 [&](const Arrow& a) { return (a.to - tip).norm() < 1e-12; });
    ASSERT_NE(vf, figure.arrows.end());
    EXPECT_EQ(ring->color.r, vf->color.r);  // the arrow's colour
    EXPECT_EQ(ring->color.g, vf->color.g);
    if (towards) {
      EXPECT_LT((centre - tip).norm(), 0.01);  // of its box, sampled
    } else {
      EXPECT_GT(centre.z(), tip.z() + 0.01);  // the head's base, nearer the eye than the tip
    }
    // The ring faces the eye: its vertices lie at one distance from the centre, in the plane
    // through it normal to the eye's ray.
    const Eigen::Vector3d normal = (eye - centre).normalized();
    const std::vector<float>& v = ring->tube->vertices;
    double lo = 1e9;
    double hi = 0.0;
    for (std::size_t k = 0; k + 5 < v.size(); k += 6) {
      const Eigen::Vector3d q(v[k], v[k + 1], v[k + 2]);
      const Eigen::Vector3d inPlane = (q - centre) - (q - centre).dot(normal) * normal;
      lo = std::min(lo, inPlane.norm());
      hi = std::max(hi, inPlane.norm());
      EXPECT_LT(std::abs((q - centre).dot(normal)), 0.05);
    }
    EXPECT_GT(lo, 0.0);
    EXPECT_LT(hi - lo, 0.06);  // the tube's own width
    // ⊙: a dot (a sphere) on the tip; ⊗: two bars across each other at the ring's centre,
    // facing the eye.
    int dots = 0;
    int bars = 0;
    for (const DrawItem& item : list.items) {
      const Eigen::Vector3d origin = item.model.col(3).head<3>();
      if (item.shape == Shape::Sphere && (origin - tip).norm() < 1e-9) {
        ++dots;
      }
      if (item.shape == Shape::Cylinder && !item.casing) {
        const Eigen::Vector3d middle = 0.5 * (origin + apexOf(item));
        const Eigen::Vector3d along = (apexOf(item) - origin).normalized();
        bars += (middle - centre).norm() < 0.05 && std::abs(along.dot(normal)) < 0.01 ? 1 : 0;
      }
    }
    EXPECT_EQ(dots, towards ? 1 : 0);
    EXPECT_EQ(bars, towards ? 0 : 2);
    // v_f's head box holds the ring, and its label lies outside the ring.
    const auto head = std::find_if(list.heads.begin(), list.heads.end(),
                                   [&](const HeadBox& h) { return (h.tip - tip).norm() < 1e-12; });
    ASSERT_NE(head, list.heads.end());
    EXPECT_GT(head->ringRadius, 0.0);
    const Eigen::Vector2d ringPixel = toPixel(projectNdc(*list.framing, centre), 640, 480);
    EXPECT_TRUE(head->box.contains(ringPixel));
    for (const PlacedLabel& label : list.labels) {
      if (label.label->name != "label:v_f") {
        continue;
      }
      const Eigen::Vector4d& b = label.box;
      const double dx =
          std::max({b[0] - head->ringCentre.x(), 0.0, head->ringCentre.x() - b[0] - b[2]});
      const double dy =
          std::max({b[1] - head->ringCentre.y(), 0.0, head->ringCentre.y() - b[1] - b[3]});
      EXPECT_GE(std::hypot(dx, dy), head->ringRadius);
    }
  }
}

// How far a head's tip stands out of its base as seen, in units of the base's half-width seen
// (both in pixels): the base circle and the apex projected, the tip's distance beyond the
// base's outline along the line from the base's centre to the tip.
double standOut(const DrawItem& cone, const Framing& framing, int width, int height) {
  const auto pixel = [&](const Eigen::Vector3d& p) {
    return toPixel(projectNdc(framing, p), width, height);
  };
  const Eigen::Vector3d base = cone.model.col(3).head<3>();
  const Eigen::Vector2d centre = pixel(base);
  const Eigen::Vector2d tip = pixel(apexOf(cone));
  const Eigen::Vector2d u = (tip - centre).normalized();
  double along = 0.0;
  double across = 0.0;
  for (int k = 0; k < 128; ++k) {
    const double angle = 2.0 * 3.141592653589793 * k / 128;
    const Eigen::Vector3d q = base + std::cos(angle) * cone.model.block<3, 1>(0, 0) +
                              std::sin(angle) * cone.model.block<3, 1>(0, 1);
    const Eigen::Vector2d e = pixel(q) - centre;
    along = std::max(along, e.dot(u));
    across = std::max(across, std::abs(e.x() * u.y() - e.y() * u.x()));
  }
  return ((tip - centre).norm() - along) / across;
}

// An arrow seen near its axis shows its head's base nearly face on; the default figure's p, 27°
// from the eye's ray, drew as a round blob whose tip stood out of it by 0.6 of its half-width.
// From any view, every head that has no sight marker reads as a point: its tip stands out of its
// base by at least the base's half-width, and the head stays wider than its shaft. Seeded views
// all round (perspective and orthographic), for the default, an improper and random rotations.
TEST(DrawList, HeadsSeenNearTheirAxisStayPointed) {
  std::vector<Figure> figures;
  figures.push_back(buildRotationFigure(*resolveComposition({defaultExampleSpec()}), {}));
  std::mt19937 random(31);
  std::uniform_real_distribution<double> in(-1.0, 1.0);
  for (int i = 0; i < 4; ++i) {
    RotationSpec spec;
    spec.form = AxisAngleForm{Eigen::Vector3d(in(random), in(random), in(random)).normalized(),
                              0.1 + 1.5 * (1.0 + in(random)), i % 2 == 0 ? -1 : 1};
    figures.push_back(buildRotationFigure(*resolveComposition({spec}), {}));
  }
  int heads = 0;
  int narrowed = 0;
  for (std::size_t f = 0; f < figures.size(); ++f) {
    for (int view = 0; view < 40; ++view) {
      const double azimuth = 180.0 * in(random);
      const double elevation = 85.0 * in(random);
      SCOPED_TRACE(testing::Message()
                   << "figure " << f << " view " << azimuth << ", " << elevation);
      SequencePlan plan = stillPlan(figures[f], azimuth, elevation, view % 4 == 3);
      const DrawList list = buildDrawList(figures[f], plan, 0);
      const Framing& framing = *list.framing;
      for (std::size_t k = 1; k < list.items.size(); ++k) {
        const DrawItem& cone = list.items[k];
        if (cone.shape != Shape::Cone || cone.casing) {
          continue;
        }
        const DrawItem& shaft = list.items[k - 1];  // an arrow's shaft comes before its head
        if (shaft.shape == Shape::Tube) {
          continue;  // an arc's head
        }
        ASSERT_EQ(shaft.shape, Shape::Cylinder);
        const Eigen::Vector3d tip = apexOf(cone);
        // A marked head (the marker says which way it points), or one that shares its tip with
        // a marked one (an improper figure's drop to v_f), is left out.
        if (std::any_of(list.heads.begin(), list.heads.end(), [&](const HeadBox& h) {
              return (h.tip - tip).norm() < 1e-12 && h.ringRadius > 0.0;
            })) {
          continue;
        }
        const double radius = cone.model.block<3, 1>(0, 0).norm();
        const double shaftRadius = shaft.model.block<3, 1>(0, 0).norm();
        EXPECT_GT(radius, 1.2 * shaftRadius);
        EXPECT_GE(standOut(cone, framing, 640, 480), 1.0)
            << "head at " << tip.transpose() << " length " << cone.model.block<3, 1>(0, 2).norm()
            << " radius " << radius << " shaft " << shaftRadius;
        ++heads;
        narrowed += radius < cone.model.block<3, 1>(0, 2).norm() * 0.27 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(heads, 1000);
  EXPECT_GT(narrowed, 50);  // the views did reach heads seen near their axis
}

}  // namespace
}  // namespace rotviz::render
