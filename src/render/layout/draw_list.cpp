#include "draw_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>

#include "rotviz/core/orthogonal.hpp"
#include "rotviz/scene/markup.hpp"

namespace rotviz::render {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix4d placed(const Eigen::Vector3d& origin, const Eigen::Matrix3d& linear) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = linear;
  m.block<3, 1>(0, 3) = origin;
  return m;
}

struct HeadSize {
  double length;
  double radius;
};

// Arrow heads scale with the shaft, within limits set by the arrow's length.
HeadSize headFor(double shaftRadius, double length) {
  const double headLength = std::clamp(9.0 * shaftRadius, 0.06 * length, 0.3 * length);
  return HeadSize{headLength, std::max(3.0 * shaftRadius, 0.28 * headLength)};
}

// An arc's head: an arrow's (headFor) where the arc is long enough to carry one of the full
// length, 9 tube radii, in 0.3 of it. A shorter arc's head takes up to 0.6 of it, never longer
// than the full length and scaled down from the full cone, its slope kept; under half the full
// length there is none (an arc under 7.5 tube radii: a rotation of a few degrees or less). A
// head that kept its width as the arc shrank covered v_f's tip, and its casing grew as 1/θ: at
// 0.01° it darkened most of the figure.
std::optional<HeadSize> arcHeadFor(double tubeRadius, double arcLength) {
  const double fullLength = 9.0 * tubeRadius;
  if (0.3 * arcLength >= fullLength) {
    return headFor(tubeRadius, arcLength);
  }
  const double length = std::min(fullLength, 0.6 * arcLength);
  if (length < 0.5 * fullLength) {
    return std::nullopt;
  }
  const HeadSize full = headFor(tubeRadius, fullLength / 0.3);
  return HeadSize{length, full.radius * length / fullLength};
}

Eigen::AlignedBox3d boundsOf(const SurfaceMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i + 2 < mesh.vertices.size(); i += 6) {
    box.extend(Eigen::Vector3f(mesh.vertices[i], mesh.vertices[i + 1], mesh.vertices[i + 2])
                   .cast<double>());
  }
  return box;
}

Eigen::AlignedBox3d boundsOf(const MeshData& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& p : mesh.positions) {
    box.extend(p.cast<double>());
  }
  return box;
}

DrawItem unitItem(Shape shape, const Eigen::Matrix4d& model, const Color& color, float specular,
                  bool xray, bool moves) {
  static const Eigen::AlignedBox3d bounds[4] = {
      boundsOf(unitShape(Shape::Cylinder)), boundsOf(unitShape(Shape::Cone)),
      boundsOf(unitShape(Shape::Disc)), boundsOf(unitShape(Shape::Sphere))};
  DrawItem item;
  item.shape = shape;
  item.bounds = bounds[static_cast<int>(shape)];
  item.model = model;
  item.color = color;
  item.specular = specular;
  item.xray = xray;
  item.moves = moves;
  return item;
}

// The casing of the arrowhead `cone` (a unit cone placed), grown by `rim` all round: its base
// moved back and its apex forward, the slope kept.
Eigen::Matrix4d grownCone(const Eigen::Matrix4d& cone, double rim) {
  const Eigen::Vector3d base = cone.block<3, 1>(0, 3);
  const Eigen::Vector3d along = cone.block<3, 1>(0, 2);  // base to apex
  const double length = along.norm();
  const double radius = cone.block<3, 1>(0, 0).norm();
  const double slant = std::hypot(length, radius);
  const double grownLength = length + rim + rim * slant / radius;
  const double grownRadius = radius * grownLength / length;
  Eigen::Matrix4d m = cone;
  m.block<3, 1>(0, 0) *= grownRadius / radius;
  m.block<3, 1>(0, 1) *= grownRadius / radius;
  m.block<3, 1>(0, 2) *= grownLength / length;
  m.block<3, 1>(0, 3) = base - along / length * rim;
  return m;
}

DrawItem casingOf(const DrawItem& item, const Color& casing) {
  DrawItem c = item;
  c.color = casing;
  c.specular = 0.0f;
  c.casing = true;
  c.xray = false;  // an emphasised vector's rim shows through bodies by `emphasised` (pass 2b)
  return c;
}

// The unit vector from `p` towards the eye (the view's direction in an orthographic view).
Eigen::Vector3d towardsEye(const Framing& framing, const Eigen::Vector3d& p) {
  const Eigen::Matrix4d world = framing.view.inverse();  // the camera's frame in the world
  if (framing.projection(3, 3) != 0.0) {
    return world.block<3, 1>(0, 2);
  }
  return (Eigen::Vector3d(world.block<3, 1>(0, 3)) - p).normalized();
}

// The angle in degrees between an arrow's direction `along` and the eye's ray through the middle
// of its head (of length `headLength`, ending at `tip`), either way round.
double headSightDeg(const Framing& framing, const Eigen::Vector3d& tip,
                    const Eigen::Vector3d& along, double headLength) {
  const double cosine = along.dot(towardsEye(framing, tip - along * 0.5 * headLength));
  return std::acos(std::min(1.0, std::abs(cosine))) * 180.0 / kPi;
}

// The head as drawn. Seen at an angle α from its axis, a head shows its base as a near-round
// disc, and its tip stands out of that disc by L·sin α − R·cos α. Under about 47° (for the
// usual head, R = L/3) that is less than kHeadStandOut·R and the head reads as a round blob.
// Such a head is drawn narrower, R = L·sin α / (kHeadStandOut + cos α), so that its tip stands
// out by that much. It stays at least 1.5 of the shaft's drawn radius `r` wide; where that bound
// holds it (a thin arrow drawn wider than its own radius), the head is drawn longer instead, up
// to twice its length and half the arrow's `length`. Under the angle at which the head gets a
// sight marker (addSightMarker) it keeps its size: the marker says which way it points.
HeadSize headAsSeen(const HeadSize& size, double sightDeg, double r, double length) {
  const double halfAngleDeg = std::atan(size.radius / size.length) * 180.0 / kPi;
  if (sightDeg < kSightMarkerCone * halfAngleDeg) {
    return size;
  }
  const double a = sightDeg * kPi / 180.0;
  const double stand = kHeadStandOut + std::cos(a);
  const double pointed = size.length * std::sin(a) / stand;
  if (pointed >= size.radius) {
    return size;
  }
  const double radius = std::max(pointed, std::min(size.radius, 1.5 * r));
  const double longest = std::max(size.length, std::min(2.0 * size.length, 0.5 * length));
  return HeadSize{std::clamp(radius * stand / std::sin(a), size.length, longest), radius};
}

// `r`: its shaft's radius as drawn; `rim`: the casing's width (0: none); in world units.
void addArrow(std::vector<DrawItem>& items, const Arrow& a, const Color& casing, double r,
              double rim, const Framing& framing) {
  const Eigen::Vector3d d = a.to - a.from;
  const double length = d.norm();
  if (length <= 0.0) {
    return;
  }
  const Eigen::Matrix3d rotation = alignZ(d / length);
  const HeadSize full = headFor(a.shaftRadius, length);
  const HeadSize size =
      headAsSeen(full, headSightDeg(framing, a.to, d / length, full.length), r, length);
  const double shaft = a.head ? length - 0.9 * size.length : length;
  const std::size_t first = items.size();
  items.push_back(unitItem(Shape::Cylinder,
                           placed(a.from, rotation * Eigen::Vector3d(r, r, shaft).asDiagonal()),
                           a.color, 0.25f, true, a.moves));
  if (a.head) {
    items.push_back(unitItem(
        Shape::Cone,
        placed(a.from + d / length * (length - size.length),
               rotation * Eigen::Vector3d(size.radius, size.radius, size.length).asDiagonal()),
        a.color, 0.25f, true, a.moves));
  }
  for (std::size_t k = first; k < items.size(); ++k) {
    items[k].emphasised = a.emphasised;
  }
  if (rim > 0.0) {
    const std::size_t last = items.size();
    for (std::size_t k = first; k < last; ++k) {
      DrawItem c = casingOf(items[k], casing);
      c.rims = static_cast<std::ptrdiff_t>(k);
      if (c.shape == Shape::Cone) {
        c.model = grownCone(c.model, rim);
      } else {
        c.model = placed(a.from - d / length * rim,
                         rotation * Eigen::Vector3d(r + rim, r + rim, shaft + rim).asDiagonal());
      }
      items.push_back(std::move(c));
    }
  }
}

// A stroke's radius and its casing's width (0: none), in world units.
struct StrokeWidth {
  double radius;
  double rim;
};

// A tube of radius `w.radius` along `path` (Shape::Tube, in world coordinates: an arc's, a sight
// marker's ring), shown through bodies, and before it, when `w.rim` > 0, its casing: the tube
// that much wider. Returns the tube, the last item.
DrawItem& addTube(std::vector<DrawItem>& items, const std::vector<Eigen::Vector3d>& path,
                  StrokeWidth w, const Color& color, const Color& casing, bool moves,
                  bool emphasised = false) {
  const double r = w.radius;
  const double rim = w.rim;
  DrawItem item;
  item.shape = Shape::Tube;
  item.tube = std::make_shared<const SurfaceMesh>(tube(path, r, 16));
  item.bounds = boundsOf(*item.tube);
  item.color = color;
  item.specular = 0.2f;
  item.xray = true;
  item.moves = moves;
  item.emphasised = emphasised;
  if (rim > 0.0) {
    DrawItem c = casingOf(item, casing);
    c.rims = static_cast<std::ptrdiff_t>(items.size() + 1);  // the tube, next
    c.tube = std::make_shared<const SurfaceMesh>(tube(path, r + rim, 16));
    c.bounds = boundsOf(*c.tube);
    items.push_back(std::move(c));
  }
  items.push_back(std::move(item));
  return items.back();
}

// `r`: its tube's radius as drawn; `rim`: the casing's width (0: none); in world units.
void addArc(std::vector<DrawItem>& items, const Arc& arc, const Color& casing, double r,
            double rim) {
  const double arcRadius = (arc.start - arc.center).norm();
  const std::optional<HeadSize> head =
      arc.head ? arcHeadFor(arc.tubeRadius, arc.angleRad * arcRadius) : std::nullopt;
  const double stopAngle = head ? arc.angleRad - head->length / arcRadius : arc.angleRad;
  const int samples = std::max(8, static_cast<int>(std::ceil(stopAngle / kPi * 128.0)));
  std::vector<Eigen::Vector3d> path;
  for (int k = 0; k <= samples; ++k) {
    path.emplace_back(arc.center +
                      rodrigues(1, arc.axis, stopAngle * k / samples) * (arc.start - arc.center));
  }
  DrawItem& tubeItem = addTube(items, path, {r, rim}, arc.color, casing, arc.moves);
  tubeItem.arc = &arc;
  if (head) {
    const HeadSize size = *head;
    const Eigen::Vector3d end =
        arc.center + rodrigues(1, arc.axis, arc.angleRad) * (arc.start - arc.center);
    const Eigen::Vector3d base = path.back();
    const Eigen::Vector3d d = (end - base).normalized();
    items.push_back(unitItem(
        Shape::Cone,
        placed(base,
               alignZ(d) *
                   Eigen::Vector3d(size.radius, size.radius, (end - base).norm()).asDiagonal()),
        arc.color, 0.2f, true, arc.moves));
    if (rim > 0.0) {
      DrawItem c = casingOf(items.back(), casing);
      c.rims = static_cast<std::ptrdiff_t>(items.size() - 1);
      c.model = grownCone(c.model, rim);
      items.push_back(std::move(c));
    }
  }
}

// The world's length of a pixel about `at`.
double pixelAt(const Eigen::Vector3d& at, const Framing& framing, const RenderOptions& options) {
  const double scale = framing.projection(1, 1) * options.height / 2.0;  // pixels per unit
  const bool orthographic = framing.projection(3, 3) != 0.0;
  const double depth = orthographic ? 1.0 : std::max(1e-9, -(framing.view * at.homogeneous()).z());
  return depth / scale;
}

// How wide a stroke (an arrow's shaft, an arc's tube) is drawn about `at`, in world units: its
// radius, at least kMinStrokePx; and its casing's width (0: none: the figure has no casing, the
// stroke is not `cased`, or it is translucent).
StrokeWidth strokeWidth(const Figure& figure, double radius, bool cased, float alpha,
                        const Eigen::Vector3d& at, const Framing& framing,
                        const RenderOptions& options) {
  const double pixel = pixelAt(at, framing, options);
  const bool rim = figure.casing.a > 0.0f && cased && alpha >= 1.0f;
  // The floors shrink with images under kFullFloorsHeight pixels high (a contact sheet's
  // panels), where hairlines are what a figure that small can show.
  const double floors = std::min(1.0, options.height / kFullFloorsHeight);
  const double r = std::max(radius, kMinStrokePx * floors * pixel);
  // A thin stroke's casing is no wider than the stroke, so that the stroke keeps its colour.
  const double casing =
      std::max(kMinCasingPx * floors, kCasingPx * options.height / 1200.0) * pixel;
  return {r, rim ? std::min(casing, r) : 0.0};
}

// The least the ring of a sight marker is, in pixels of a 1200-pixel-high image.
constexpr double kMinSightRingPx = 9.0;

// An arrow nearly along the line of sight shows little but its head. Such an arrow (its head
// seen within kSightMarkerCone of its cone's half-angle, or the arrow within kMinSightAngleDeg of
// the eye's ray through its middle and drawn shorter than kSightMarkerHeads head lengths) is
// marked the way engineering drawings mark a vector normal to the page: a ring round it in the
// plane facing the eye, with a dot on its tip when it points at the eye (⊙), or a cross on its
// head's base when it points away (⊗). The ring is the arrow's colour and cased; the dot and the
// cross are the casing's ink, or the background where that stands out more on the arrow's colour.
// Returns the marker as a head box at the arrow's tip (an empty box: the arrow needs none).
HeadBox addSightMarker(std::vector<DrawItem>& items, const Arrow& a, const Color& casing, double r,
                       double rim, const Framing& framing, const RenderOptions& options) {
  const Eigen::Vector3d d = a.to - a.from;
  const double length = d.norm();
  if (!a.head || length <= 0.0) {
    return {};
  }
  const Eigen::Vector3d along = d / length;
  const Eigen::Matrix4d world = framing.view.inverse();  // the camera's frame in the world
  const HeadSize size = headFor(a.shaftRadius, length);
  const double pixel = pixelAt(a.to, framing, options);
  const double cosine = along.dot(towardsEye(framing, 0.5 * (a.from + a.to)));
  const double sightDeg = std::acos(std::min(1.0, std::abs(cosine))) * 180.0 / kPi;
  double wFrom = 0.0;
  double wTo = 0.0;
  const Eigen::Vector2d from =
      toPixel(projectNdc(framing, a.from, &wFrom), options.width, options.height);
  const Eigen::Vector2d to =
      toPixel(projectNdc(framing, a.to, &wTo), options.width, options.height);
  if (wFrom <= 0.0 || wTo <= 0.0) {
    return {};
  }
  // The head seen within its cone's half-angle shows as a disc, with no point to tell which way.
  const double halfAngleDeg = std::atan(size.radius / size.length) * 180.0 / kPi;
  const bool disc =
      headSightDeg(framing, a.to, along, size.length) < kSightMarkerCone * halfAngleDeg;
  const bool stub =
      sightDeg < kMinSightAngleDeg && (to - from).norm() < kSightMarkerHeads * size.length / pixel;
  if (!disc && !stub) {
    return {};
  }
  const bool towards = cosine > 0.0;
  const Eigen::Vector3d centre = towards ? a.to : Eigen::Vector3d(a.to - along * size.length);
  const Eigen::Vector3d normal = towardsEye(framing, centre);
  Eigen::Vector3d right = world.block<3, 1>(0, 0);
  right = (right - right.dot(normal) * normal).normalized();
  const Eigen::Vector3d up = normal.cross(right);
  const double floors = std::min(1.0, options.height / kFullFloorsHeight);
  const double ringRadius =
      std::max(1.5 * size.radius, kMinSightRingPx * floors * options.height / 1200.0 * pixel) + r;
  constexpr int kRingSamples = 64;  // a multiple of casingRibbon's step
  std::vector<Eigen::Vector3d> path;
  Eigen::AlignedBox2d box;
  for (int k = 0; k <= kRingSamples; ++k) {
    const double angle = 2.0 * kPi * (k % kRingSamples) / kRingSamples;
    path.emplace_back(centre + ringRadius * (std::cos(angle) * right + std::sin(angle) * up));
    box.extend(toPixel(projectNdc(framing, path.back()), options.width, options.height));
  }
  const double grow = (r + rim) / pixel;
  HeadBox marker{a.to,
                 Eigen::AlignedBox2d(box.min() - Eigen::Vector2d::Constant(grow),
                                     box.max() + Eigen::Vector2d::Constant(grow)),
                 box.center(), 0.5 * box.sizes().maxCoeff() + grow};

  addTube(items, path, {r, rim}, a.color, casing, a.moves, a.emphasised);

  const Color dark = casing.a > 0.0f ? Color{casing.r, casing.g, casing.b, 1.0f}
                                     : Color{0.12f, 0.12f, 0.14f, 1.0f};
  const Color light =
      options.background.a > 0.0f
          ? Color{options.background.r, options.background.g, options.background.b, 1.0f}
          : Color{1.0f, 1.0f, 1.0f, 1.0f};
  const Color ink = contrastRatio(dark, a.color) >= contrastRatio(light, a.color) ? dark : light;
  const auto mark = [&](DrawItem item) {
    item.emphasised = a.emphasised;
    items.push_back(std::move(item));
  };
  if (towards) {
    mark(unitItem(Shape::Sphere, placed(centre, Eigen::Matrix3d::Identity() * 0.4 * size.radius),
                  ink, 0.0f, true, a.moves));
  } else {
    // On the base that faces the eye, a little in front of it.
    const Eigen::Vector3d on = centre + normal * (0.5 * r + rim);
    const double arm = 0.8 * size.radius;
    const double thickness = std::max(0.6 * r, 0.5 * pixel);
    for (const Eigen::Vector3d& e :
         {Eigen::Vector3d((right + up).normalized()), Eigen::Vector3d((right - up).normalized())}) {
      mark(unitItem(
          Shape::Cylinder,
          placed(on - arm * e,
                 alignZ(e) * Eigen::Vector3d(thickness, thickness, 2.0 * arm).asDiagonal()),
          ink, 0.0f, true, a.moves));
    }
  }
  return marker;
}

}  // namespace

const SurfaceMesh& unitShape(Shape shape) {
  static const SurfaceMesh cylinder = unitCylinder(40);
  static const SurfaceMesh cone = unitCone(40);
  static const SurfaceMesh disc = unitDisc(96);
  static const SurfaceMesh sphere = unitSphere(16, 32);
  switch (shape) {
    case Shape::Cone:
      return cone;
    case Shape::Disc:
      return disc;
    case Shape::Sphere:
      return sphere;
    default:
      return cylinder;
  }
}

double haloPx(int height) {
  return std::max(kMinHaloPx, kHaloPx * height / 1200.0);
}

Color outlineInk(const DrawItem& item) {
  return Color{0.12f, 0.12f, 0.14f, item.color.a < 1.0f ? 0.45f : 1.0f};
}

bool StaticLayerKey::operator==(const StaticLayerKey& other) const {
  return width == other.width && height == other.height && samples == other.samples &&
         background.r == other.background.r && background.g == other.background.g &&
         background.b == other.background.b && background.a == other.background.a &&
         outlinePx == other.outlinePx && view == other.view && projection == other.projection &&
         items == other.items;
}

namespace {

// Names the items from `first` on after the figure's part they draw.
void named(std::vector<DrawItem>& items, std::size_t first, const std::string& part) {
  for (std::size_t i = first; i < items.size(); ++i) {
    items[i].part = part;
  }
}

}  // namespace

DrawList buildDrawList(const Figure& figure, const SequencePlan& plan, int index) {
  DrawList list;
  const RenderOptions& options = plan.options;
  const Framing& framing = plan.framing(index);
  list.framing = &framing;
  std::vector<DrawItem>& items = list.items;
  std::vector<HeadBox> markers;  // the sight markers' boxes, by the tip of their arrow
  for (const Arrow& a : figure.arrows) {
    const StrokeWidth w = strokeWidth(figure, a.shaftRadius, a.cased, a.color.a,
                                      0.5 * (a.from + a.to), framing, options);
    const std::size_t first = items.size();
    addArrow(items, a, figure.casing, w.radius, w.rim, framing);
    HeadBox marker = addSightMarker(items, a, figure.casing, w.radius, w.rim, framing, options);
    if (!marker.box.isEmpty()) {
      markers.push_back(std::move(marker));
    }
    named(items, first, a.part);
  }
  for (const Arc& arc : figure.arcs) {
    const StrokeWidth w =
        strokeWidth(figure, arc.tubeRadius, arc.cased, arc.color.a, arc.start, framing, options);
    const std::size_t first = items.size();
    addArc(items, arc, figure.casing, w.radius, w.rim);
    named(items, first, arc.part);
  }
  for (const MeshInstance& m : figure.meshes) {
    DrawItem item;
    item.shape = Shape::Mesh;
    item.mesh = m.mesh;
    if (m.moves) {
      item.bounds = boundsOf(*m.mesh);  // for its dirty box; static bodies need none
    }
    item.model = m.transform.matrix();
    item.color = m.color;
    item.specular = 0.35f;
    item.outline = m.outline;
    item.moves = m.moves;
    item.part = m.part;
    items.push_back(std::move(item));
  }
  for (const Point& p : figure.points) {
    items.push_back(unitItem(Shape::Sphere,
                             placed(p.center, Eigen::Matrix3d::Identity() * p.radius), p.color,
                             0.3f, false, p.moves));
    items.back().part = p.part;
  }
  for (const Disc& d : figure.discs) {
    items.push_back(unitItem(Shape::Disc, placed(d.center, alignZ(d.normal) * d.radius), d.color,
                             0.0f, false, d.moves));
    items.back().part = d.part;
  }
  for (DrawItem& item : items) {
    item.depth = -(framing.view * item.model.col(3)).z();
  }
  // The labels last, clear of the arrowheads.
  for (const DrawItem& item : items) {
    if (item.shape == Shape::Cone && !item.casing) {
      const Eigen::AlignedBox2d box = coneBox(item, framing, options.width, options.height);
      if (!box.isEmpty()) {
        list.heads.push_back(HeadBox{(item.model * Eigen::Vector4d(0, 0, 1, 1)).head<3>(), box});
      }
    }
  }
  // A marker is part of its arrow's head: labels keep clear of it, the manifest's head_box holds
  // it.
  for (const HeadBox& marker : markers) {
    const auto head = std::find_if(list.heads.begin(), list.heads.end(), [&](const HeadBox& h) {
      return (h.tip - marker.tip).norm() <= 1e-12 * std::max(1.0, marker.tip.norm());
    });
    if (head != list.heads.end()) {
      head->box.extend(marker.box);
      head->ringCentre = marker.ringCentre;
      head->ringRadius = marker.ringRadius;
    } else {
      list.heads.push_back(marker);
    }
  }
  std::vector<LaidOutLabel> layouts;
  for (const Label& label : figure.labels) {
    layouts.push_back(layoutInPixels(*plan.atlas, label.text, plan.supersample));
  }
  list.labels = placeLabels(figure, layouts, framing, labelPixels(options), options.width,
                            options.height, list.heads);
  return list;
}

StaticLayerKey DrawList::staticKey(const RenderOptions& options, int width, int height,
                                   int samples) const {
  StaticLayerKey key;
  key.width = width;
  key.height = height;
  key.samples = samples;
  key.background = options.background;
  key.outlinePx = options.outlinePx;
  key.view = framing->view;
  key.projection = framing->projection;
  for (const DrawItem& item : items) {
    if (item.moves) {
      continue;
    }
    if (item.shape == Shape::Tube && item.arc == nullptr) {  // a sight marker's ring
      const Eigen::Vector3d lo = item.bounds.min();
      const Eigen::Vector3d hi = item.bounds.max();
      key.items.insert(key.items.end(), {-1.0, lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(),
                                         double(item.tube->vertices.size())});
    } else if (item.arc != nullptr) {
      const Arc& a = *item.arc;
      key.items.insert(key.items.end(), {a.center.x(), a.center.y(), a.center.z(), a.axis.x(),
                                         a.axis.y(), a.axis.z(), a.start.x(), a.start.y(),
                                         a.start.z(), a.angleRad, a.tubeRadius, double(a.head)});
    } else {
      key.items.push_back(static_cast<double>(item.shape));
      key.items.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(item.mesh.get())));
    }
    key.items.insert(key.items.end(), item.model.data(), item.model.data() + 16);
    key.items.insert(key.items.end(), {item.color.r, item.color.g, item.color.b, item.color.a,
                                       item.specular, double(item.outline), double(item.xray),
                                       double(item.casing), double(item.emphasised)});
  }
  return key;
}

std::vector<Eigen::AlignedBox2d> DrawList::dirtyBoxes(const RenderOptions& options) const {
  const int width = options.width;
  const int height = options.height;
  std::vector<Eigen::AlignedBox2d> dirty;
  const double margin = 3.0 + options.outlinePx * height / 1200.0;
  for (const DrawItem& item : items) {
    if (item.moves) {
      dirty.push_back(pixelBox(item, *framing, width, height, margin));
    }
  }
  for (const PlacedLabel& placedLabel : labels) {
    Eigen::AlignedBox2d box(placedLabel.box.head<2>(),
                            placedLabel.box.head<2>() + placedLabel.box.tail<2>());
    for (const GlyphQuad& q : placedLabel.layout.quads) {
      box.extend(placedLabel.origin + Eigen::Vector2d(q.x0, q.y0));
      box.extend(placedLabel.origin + Eigen::Vector2d(q.x1, q.y1));
    }
    dirty.emplace_back(box.min() - Eigen::Vector2d::Constant(3.0),
                       box.max() + Eigen::Vector2d::Constant(3.0));
  }
  return dirty;
}

std::map<std::string, Anchor> DrawList::anchors(const Figure& figure, int width, int height) const {
  std::map<std::string, Anchor> out;
  const auto anchorAt = [&](const Eigen::Vector3d& world) {
    double w = 0.0;
    const Eigen::Vector3d ndc = projectNdc(*framing, world, &w);
    const Eigen::Vector2d pixel = toPixel(ndc, width, height);
    const bool visible = w > 0.0 && pixel.x() >= 0.0 && pixel.x() <= width && pixel.y() >= 0.0 &&
                         pixel.y() <= height;
    Anchor anchor{world, pixel};
    anchor.visible = visible;
    return anchor;
  };
  for (const auto& [name, world] : figure.anchors) {
    out[name] = anchorAt(world);
  }
  // The first head at the anchor: an arrow's before an arc's that ends there.
  const auto withHead = [&](Anchor& anchor) {
    for (const HeadBox& head : heads) {
      if ((head.tip - anchor.world).norm() <= 1e-12 * std::max(1.0, anchor.world.norm())) {
        const Eigen::Vector2d size = head.box.sizes();
        anchor.headBox =
            Eigen::Vector4d(head.box.min().x(), head.box.min().y(), size.x(), size.y());
        return;
      }
    }
  };
  for (const PlacedLabel& placedLabel : labels) {
    Anchor anchor = anchorAt(placedLabel.label->anchor);
    anchor.textBox = placedLabel.box;
    anchor.text = placedLabel.label->text;
    anchor.tex = placedLabel.label->tex.empty() ? labelTex(placedLabel.label->text)
                                                : "$" + placedLabel.label->tex + "$";
    anchor.drawn = placedLabel.label->drawn;
    out[placedLabel.label->name] = anchor;
  }
  for (auto& [name, anchor] : out) {
    withHead(anchor);
  }
  return out;
}

Eigen::AlignedBox2d coneBox(const DrawItem& cone, const Framing& framing, int width, int height) {
  Eigen::AlignedBox2d box;
  const Eigen::Matrix4d m = framing.projection * framing.view * cone.model;
  constexpr int kSides = 24;
  for (int k = 0; k <= kSides; ++k) {
    const double a = 2.0 * kPi * k / kSides;
    const Eigen::Vector4d local =
        k == kSides ? Eigen::Vector4d(0, 0, 1, 1) : Eigen::Vector4d(std::cos(a), std::sin(a), 0, 1);
    const Eigen::Vector4d clip = m * local;
    if (clip.w() <= 0.0) {
      return {};
    }
    box.extend(toPixel(clip.head<3>() / clip.w(), width, height));
  }
  return box;
}

Eigen::AlignedBox2d pixelBox(const DrawItem& item, const Framing& framing, int width, int height,
                             double margin) {
  Eigen::AlignedBox2d box;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local =
        item.bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    const Eigen::Vector4d clip =
        framing.projection * framing.view * item.model * local.homogeneous();
    if (clip.w() <= 0.0) {
      return {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(width, height)};
    }
    box.extend(toPixel(clip.head<3>() / clip.w(), width, height));
  }
  return {box.min() - Eigen::Vector2d::Constant(margin),
          box.max() + Eigen::Vector2d::Constant(margin)};
}

}  // namespace rotviz::render
