// The vector backend: a DrawList (the same as the GL renderer executes) drawn through Cairo as a
// PDF or SVG. Each surface becomes flat polygons in view space, lit once at their centres with
// mesh.frag's lighting; hidden_surface orders and splits them; the passes follow renderer.cpp's
// (surfaces and outlines with hiding, then the hidden parts of vectors faintly over the bodies
// that hide them, then the labels).
#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <utility>

#include "draw_list.hpp"
#include "framing.hpp"
#include "geometry.hpp"
#include "hidden_surface.hpp"
#include "label_layout.hpp"
#include "page_crop.hpp"
#include "pdf_page_group.hpp"
#include "plan.hpp"
#include "rotviz/base/limits.hpp"
#include "rotviz/core/version.hpp"
#include "rotviz/render/vector.hpp"
#include "svg_text.hpp"
#include "text.hpp"
#include "vector_canvas.hpp"
#include "vector_polygons.hpp"
#include "vector_raster.hpp"
#include "vector_visibility.hpp"

namespace rotviz::render {
namespace {

// Opaque polygons are stroked in their own colour this wide (pixels), so that the edges shared by
// neighbours do not show the background through a PDF viewer's anti-aliasing.
constexpr double kSeamPx = 0.5;
// The hidden parts of vectors: GL draws both the front and the back faces of a vector's surface
// there, each with kHiddenAlpha; here only the front faces are drawn, with the alpha of both.
const float kHiddenFrontAlpha = 1.0f - (1.0f - kHiddenAlpha) * (1.0f - kHiddenAlpha);

// mesh.frag's lighting, once for a polygon: its normal and the direction to the eye at its centre.
Color shade(const Color& color, Eigen::Vector3d n, const Eigen::Vector3d& toEye, float specular) {
  static const Eigen::Vector3d key = Eigen::Vector3d(-0.3, 0.4, 0.9).normalized();
  static const Eigen::Vector3d fill = Eigen::Vector3d(0.6, -0.55, 0.6).normalized();
  if (n.dot(toEye) < 0.0) {
    n = -n;
  }
  const double diffuse = 0.32 * std::max(n.dot(key), 0.0) + 0.14 * std::max(n.dot(fill), 0.0);
  const double highlight =
      specular * std::pow(std::max(n.dot((key + toEye).normalized()), 0.0), 48.0);
  const auto channel = [&](float c) {
    return static_cast<float>(std::min(c * (0.60 + diffuse) + highlight, 1.0));
  };
  return Color{channel(color.r), channel(color.g), channel(color.b), color.a};
}

// How far a casing reaches from its axis: a shaft's or a head's base radius, a tube's.
double casingRadius(const DrawItem& item) {
  if (item.shape == Shape::Tube) {
    const std::vector<float>& v = item.tube->vertices;
    if (v.size() < std::size_t{6} * 17) {
      return 0.0;
    }
    // The first ring of tube(path, r, 16): 17 vertices of 6 floats round the path's start.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < 16; ++k) {
      centre += Eigen::Vector3d(v[k * 6], v[k * 6 + 1], v[k * 6 + 2]);
    }
    centre /= 16.0;
    return (Eigen::Vector3d(v[0], v[1], v[2]) - centre).norm();
  }
  return item.model.block<3, 1>(0, 0).norm();
}

// The polygon `corners` with each edge that `inner` marks (all when it is empty) moved `by`
// outwards, the others kept: a polygon that covers the seams it shares with its neighbours,
// where a viewer's smoothing would show the background between the two. A corner moves at most
// four times `by`.
std::vector<Eigen::Vector2d> grownAcross(const std::vector<Eigen::Vector2d>& corners,
                                         const std::vector<std::uint8_t>& inner, double by) {
  const std::size_t n = corners.size();
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[(i + 1) % n];
    area += a.x() * b.y() - b.x() * a.y();
  }
  if (n < 3 || area == 0.0) {
    return corners;
  }
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& w) {
    return u.x() * w.y() - u.y() * w.x();
  };
  // Each edge's direction and its shift outwards.
  std::vector<Eigen::Vector2d> along(n);
  std::vector<Eigen::Vector2d> shift(n);
  for (std::size_t i = 0; i < n; ++i) {
    along[i] = corners[(i + 1) % n] - corners[i];
    const double length = along[i].norm();
    const bool moved = (inner.size() != n || inner[i] != 0) && length > 0.0;
    shift[i] = moved ? Eigen::Vector2d(Eigen::Vector2d(along[i].y(), -along[i].x()) *
                                       ((area > 0.0 ? by : -by) / length))
                     : Eigen::Vector2d::Zero();
  }
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = (j + n - 1) % n;  // the edge that ends at corner j
    const Eigen::Vector2d& p = shift[i];
    const Eigen::Vector2d& q = shift[j];
    Eigen::Vector2d move = Eigen::Vector2d::Zero();
    const double den = cross(along[i], along[j]);
    if (std::abs(den) > 1e-9 * along[i].norm() * along[j].norm()) {
      move = p + along[i] * (cross(q - p, along[j]) / den);
    } else {
      move = p.squaredNorm() >= q.squaredNorm() ? p : q;  // in line: as far as the further
    }
    if (move.norm() > 4.0 * by) {
      move *= 4.0 * by / move.norm();
    }
    out[j] = corners[j] + move;
  }
  return out;
}

// Marks each edge of primitives[first..] that another of them shares (ViewPrimitive::inner):
// the neighbours of one surface, whose seams are stroked, and not its outline. Each seam is at
// most as wide as the polygon and the neighbours it shares edges with are across (in pixels, by
// `toScreen`), so that it stays inside the surface where facets are thin (a thin shaft's, the
// facets next to its outline).
void markInnerEdges(std::vector<ViewPrimitive>& primitives, std::size_t first,
                    const std::function<Eigen::Vector2d(const Eigen::Vector3d&)>& toScreen) {
  using Key = std::array<double, 6>;
  const auto keyOf = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Key ab{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
    const Key ba{b.x(), b.y(), b.z(), a.x(), a.y(), a.z()};
    return std::min(ab, ba);
  };
  std::map<Key, std::vector<std::size_t>> uses;
  // Of primitives[first..] only: a figure's items are marked one by one, and across all of them
  // the whole list was quadratic (2000 vectors: gigabytes zeroed).
  std::vector<double> across(primitives.size() - first, 0.0);
  for (std::size_t k = first; k < primitives.size(); ++k) {
    const std::vector<Eigen::Vector3d>& p = primitives[k].points;
    double area = 0.0;
    double longest = 0.0;
    Eigen::Vector2d previous = toScreen(p.back());
    for (std::size_t e = 0; e < p.size(); ++e) {
      uses[keyOf(p[e], p[(e + 1) % p.size()])].push_back(k);
      const Eigen::Vector2d s = toScreen(p[e]);
      area += previous.x() * s.y() - s.x() * previous.y();
      longest = std::max(longest, (s - previous).norm());
      previous = s;
    }
    across[k - first] = longest > 0.0 ? std::abs(area) / longest : 0.0;
  }
  for (std::size_t k = first; k < primitives.size(); ++k) {
    const std::vector<Eigen::Vector3d>& p = primitives[k].points;
    std::vector<std::uint8_t>& inner = primitives[k].inner;
    inner.assign(p.size(), 0);
    double width = std::min(kSeamPx, across[k - first]);
    for (std::size_t e = 0; e < p.size(); ++e) {
      const Key key = keyOf(p[e], p[(e + 1) % p.size()]);
      const std::vector<std::size_t>& sharing = uses[key];
      inner[e] = sharing.size() > 1 ? 1 : 0;
      for (const std::size_t other : sharing) {
        width = std::min(width, across[other - first]);
      }
    }
    if (width < kSeamPx) {
      primitives[k].seamPx = width;
    }
  }
}

cairo_status_t appendTo(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Pixels of a figure (or of the page) to the page's points. Cairo is given points with an
// identity matrix, so that it writes each stroke without a matrix of its own.
struct PageMapping {
  double scale = 72.0 / kDefaultDpi;                 // points a pixel
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // of the figure's box, in pixels
  [[nodiscard]] Eigen::Vector2d operator()(const Eigen::Vector2d& px) const {
    return (px + offset) * scale;
  }
};

}  // namespace

std::optional<VectorFormat> vectorFormatOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".pdf") {
    return VectorFormat::Pdf;
  }
  if (extension == ".svg") {
    return VectorFormat::Svg;
  }
  return std::nullopt;
}

namespace {

// A label's glyphs at the pen positions of its layout, in runs of one face and size, and its
// radicals' bars, in `color`. With `haloWidth` (in the page's units), the label's outline
// stroked that wide instead of its glyphs filled: its halo.
void showLabel(VectorCanvas& canvas, const LaidOutLabel& layout, const Eigen::Vector2d& origin,
               const PageMapping& page, const Color& color, double haloWidth = 0.0) {
  const std::vector<PlacedGlyph>& glyphs = layout.glyphs;
  for (std::size_t start = 0; start < glyphs.size();) {
    std::size_t end = start;
    std::vector<CanvasGlyph> run;
    while (end < glyphs.size() && glyphs[end].style == glyphs[start].style &&
           glyphs[end].emPx == glyphs[start].emPx) {
      run.push_back(CanvasGlyph{static_cast<unsigned>(glyphs[end].glyph),
                                page(origin + Eigen::Vector2d(glyphs[end].x, glyphs[end].y))});
      ++end;
    }
    canvas.glyphs(glyphs[start].style, glyphs[start].emPx * page.scale, run, color, haloWidth);
    start = end;
  }
  for (const GlyphQuad& r : layout.rules) {
    const Eigen::Vector2d a = page(origin + Eigen::Vector2d(r.x0, r.y0));
    const Eigen::Vector2d b = page(origin + Eigen::Vector2d(r.x1, r.y1));
    canvas.rectangle(a, b - a, color, haloWidth);
  }
}

// One figure drawn in its own pixels (the caller has moved the origin to its box), over the
// background the caller painted: its draw list's polygons in view space, sorted into what is
// painted in the hiding's order, what shows faintly through the bodies and what is drawn again
// over the translucent films, then painted in the order the PNG's passes draw them.
class FigurePainter {
 public:
  FigurePainter(VectorCanvas& onto, const Figure& drawn, const RenderOptions& given,
                SequencePlan plan, const PageMapping& mapping)
      : canvas(onto),
        figure(drawn),
        options(given),
        planned(std::move(plan)),
        list(buildDrawList(figure, planned, 0)),
        framing(*list.framing),
        page(mapping),
        occlusion(framing.projection(3, 3) != 0.0, screen()),  // `orthographic` comes later
        rims(list.items.size()),
        outlinePx(given.outlinePx * given.height / 1200.0),
        partlyCovered(list.items.size(), false),
        rimOverBoxes(list.items.size()),
        width(given.width),
        height(given.height),
        orthographic(framing.projection(3, 3) != 0.0),
        translucentVectors(translucentPartsAreVectors(drawn)) {}

  // Paints the raster layer (when there is one) and takes its bodies' depths.
  void rasterLayer(const image::Image& raster) {
    bodies.emplace(list, framing, width, height);
    paintRaster(canvas, raster, page.offset, page.scale);
  }

  // The items' polygons and the casings' bands, by what they are drawn as.
  void collect() {
    for (std::size_t i = 0; i < list.items.size(); ++i) {
      const DrawItem& item = list.items[i];
      const bool opaque = item.color.a >= 1.0f;
      if (bodies && !item.casing && (rasterBody(item) || (!opaque && !translucentVectors))) {
        continue;  // the layer's: the bodies, and what is translucent where a body is too
      }
      if (item.casing) {
        // A rim, as the band it shows.
        std::vector<ViewPrimitive> bands;
        for (FlatPolygon& polygon : item.shape == Shape::Tube
                                        ? casingRibbon(item, framing.view, orthographic)
                                        : casingOutline(item, framing.view, orthographic)) {
          const Eigen::Vector3d centre = centreOf(polygon.points);
          scale = std::max(scale, centre.norm());
          bands.push_back(ViewPrimitive{std::move(polygon.points),
                                        shade(item.color, polygon.normal, toEyeAt(centre), 0.0f),
                                        static_cast<int>(i)});
        }
        markInnerEdges(bands, 0, screen());
        for (ViewPrimitive& p : bands) {
          // Not drawn again over the films in front of it, as GL's pass 3b does: one polygon for
          // the whole rim would cover the parts of the vector that no film covers. Cut where
          // bodies hide it, once all of them are known (below).
          rimParts.push_back(
              RimPart{std::move(p), static_cast<std::size_t>(item.rims), casingRadius(item)});
        }
        continue;
      }
      const std::size_t firstOfItem = primitives.size();
      for (FlatPolygon& whole : viewPolygons(item, framing.view)) {
        const Eigen::Vector3d toEye = toEyeAt(centreOf(whole.points));
        const bool front = whole.normal.dot(toEye) >= 0.0;
        if (opaque && !front && isClosed(item.shape)) {
          continue;
        }
        // Over a raster layer, the parts no raster body covers (the layer has the rest, faint or
        // tinted as it draws them), each lit as the whole polygon is.
        std::vector<FlatPolygon> parts;
        if (bodies) {
          bool covered = false;
          parts = uncoveredParts(whole, *bodies, screen(), covered);
          partlyCovered[i] = partlyCovered[i] || covered;
        } else {
          parts.push_back(std::move(whole));
        }
        for (FlatPolygon& polygon : parts) {
          scale = std::max(scale, centreOf(polygon.points).norm());
          // A copy of the polygon with alpha `a`, lit as the GL pass that draws it lights it.
          const auto copy = [&](float a, float specular) {
            ViewPrimitive c{polygon.points, shade(item.color, polygon.normal, toEye, specular),
                            static_cast<int>(i)};
            c.color.a = a;
            return c;
          };
          const float overAlpha = item.emphasised ? kEmphasisedOverFilmAlpha : kOverFilmAlpha;
          if (item.xray && opaque && front) {
            hidden.push_back(item.emphasised ? copy(kEmphasisedAlpha, item.specular)
                                             : copy(kHiddenFrontAlpha, 0.0f));
            overFilm.push_back(copy(overAlpha, item.specular));
          }
          if (!opaque) {
            Occluder o{Eigen::AlignedBox2d(), -std::numeric_limits<double>::infinity()};
            for (const Eigen::Vector3d& q : polygon.points) {
              o.box.extend(toScreen(q));
              o.nearest = std::max(o.nearest, q.z());
            }
            films.push_back(o);
          }
          if (opaque) {
            occlusion.add(polygon.points, static_cast<int>(i), !item.xray);
          }
          primitives.push_back(ViewPrimitive{
              std::move(polygon.points), shade(item.color, polygon.normal, toEye, item.specular),
              static_cast<int>(i)});
        }
      }
      if (opaque) {
        markInnerEdges(primitives, firstOfItem, screen());
      }
    }
  }

  // The bodies' outlines, lifted towards the eye so that they are drawn over their faces.
  void outlines() {
    // Outlines, lifted towards the eye so that they are drawn over the faces they border (as the
    // GL renderer pushes the faces back).
    lift = 2e-4 * std::max(scale, 1.0);
    occlusion.setEps(1e-9 * std::max(scale, 1e-6));
    for (std::size_t i = 0; i < list.items.size(); ++i) {
      const DrawItem& item = list.items[i];
      if (!item.outline || item.shape != Shape::Mesh || (bodies && rasterBody(item))) {
        continue;
      }
      const Eigen::Matrix4d modelView = framing.view * item.model;
      const std::vector<std::uint32_t> edges = featureEdges(*item.mesh, kOutlineCreaseDeg);
      for (std::size_t e = 0; e + 1 < edges.size(); e += 2) {
        ViewPrimitive segment;
        segment.segment = true;
        segment.color = outlineInk(item);
        segment.source = static_cast<int>(i);
        for (const std::uint32_t v : {edges[e], edges[e + 1]}) {
          const Eigen::Vector3d q =
              (modelView * item.mesh->positions[v].cast<double>().homogeneous()).head<3>();
          segment.points.push_back(orthographic ? Eigen::Vector3d(q + Eigen::Vector3d(0, 0, lift))
                                                : Eigen::Vector3d(q * (1.0 - lift / q.norm())));
        }
        if (bodies && (bodies->covers(segment.points[0]) || bodies->covers(segment.points[1]))) {
          continue;
        }
        primitives.push_back(std::move(segment));
      }
    }
  }

  // Where points lie on the screen, and the farthest and nearest of their depths.
  struct Extent {
    Eigen::AlignedBox2d box;
    double farthest = std::numeric_limits<double>::infinity();
    double nearest = -std::numeric_limits<double>::infinity();
  };
  [[nodiscard]] Extent extentOf(const std::vector<Eigen::Vector3d>& points) const {
    Extent extent;
    for (const Eigen::Vector3d& q : points) {
      extent.box.extend(toScreen(q));
      extent.farthest = std::min(extent.farthest, q.z());
      extent.nearest = std::max(extent.nearest, q.z());
    }
    return extent;
  }
  // Whether a film lies in front of what spans `extent`, over it on the screen.
  [[nodiscard]] bool underFilm(const Extent& extent) const {
    return std::any_of(films.begin(), films.end(), [&](const Occluder& o) {
      return o.nearest > extent.farthest && o.box.intersects(extent.box);
    });
  }
  // The part of a primitive that `part.by` hides, lifted `by` onto it to be painted there.
  ViewPrimitive liftedPiece(OcclusionIndex::Hidden& part, const ViewPrimitive& of, double by) {
    ViewPrimitive piece{std::move(part.points), of.color, of.source};
    piece.sortDepth = occlusion.liftOnto(piece.points, part.by, by);
    piece.splits = false;
    return piece;
  }

  // Cuts each primitive of `cut` against what hides it (the bodies alone, or every opaque
  // surface) and hands `use` the primitive, its hidden parts and the parts that show.
  template <typename Use>
  void cutEach(std::vector<ViewPrimitive>& cut, bool byBodies, Use&& use) {
    std::vector<OcclusionIndex::Hidden> behind;
    std::vector<std::vector<Eigen::Vector3d>> seen;
    for (ViewPrimitive& primitive : cut) {
      behind.clear();
      seen.clear();
      occlusion.cut(primitive.points, primitive.source, byBodies, 0.0, &behind, &seen);
      use(primitive, behind, seen);
    }
  }

  // The faint copies of the vectors' faces where bodies hide them.
  void hiddenFaces() {
    // The faces of vectors hidden by bodies show faintly over them, as the PNG draws them over
    // what is nearer after the opaque surfaces and before the translucent ones: each part of a
    // face that a body's polygon hides is moved along the lines of sight onto that polygon, just
    // in front of it, and painted there in the order of hiding. An emphasised vector's faces are
    // lifted twice as far as its casing's, to be painted over them.
    cutEach(hidden, true,
            [&](ViewPrimitive& ghost, std::vector<OcclusionIndex::Hidden>& behind,
                std::vector<std::vector<Eigen::Vector3d>>& /*seen*/) {
              const bool casing = list.items[static_cast<std::size_t>(ghost.source)].casing;
              for (OcclusionIndex::Hidden& part : behind) {
                primitives.push_back(liftedPiece(part, ghost, (casing ? 1.0 : 2.0) * lift));
              }
            });
  }

  // Where each rim shows, and its copies over the films.
  void placeRims() {
    std::vector<OcclusionIndex::Hidden> behind;
    std::vector<std::vector<Eigen::Vector3d>> seen;
    // A rim shows where its casing does in the PNG: not where a body hides it by more than the
    // casing's radius (but an emphasised vector's); where a body's face passes within that of its
    // axis (v_f on the body after), over the face, as GL's offset draws it; elsewhere painted just
    // before the first piece of what it rims, over what lies behind that. The parts of the rims
    // that show, drawn again over the films in front of them as pass 3b draws the casings (then the
    // faces of the vector that they cover over them, as it draws the vectors).
    const auto overFilmOf = [&](const ViewPrimitive& piece, std::size_t rimmed) {
      const Extent extent = extentOf(piece.points);
      if (underFilm(extent)) {
        ViewPrimitive copy = piece;
        copy.color.a = list.items[rimmed].emphasised ? kEmphasisedOverFilmAlpha : kOverFilmAlpha;
        rimOvers.emplace_back(extent.nearest, std::move(copy));
        rimOverBoxes[rimmed].push_back(extent.box);
      }
    };
    for (RimPart& rim : rimParts) {
      behind.clear();
      seen.clear();
      occlusion.cut(rim.band.points, -1, true, rim.radius, &behind, &seen);
      // An emphasised vector's rim shows strongly through the bodies, as GL's pass 2b draws its
      // casing both ways: under the vector's own faces there.
      if (list.items[rim.rimmed].emphasised) {
        for (OcclusionIndex::Hidden& part : behind) {
          ViewPrimitive piece = liftedPiece(part, rim.band, lift);
          piece.color.a = 1.0f - (1.0f - kEmphasisedAlpha) * (1.0f - kEmphasisedAlpha);
          primitives.push_back(std::move(piece));
        }
      }
      const bool whole = behind.empty() && seen.size() == 1;
      for (std::vector<Eigen::Vector3d>& near : seen) {
        std::vector<OcclusionIndex::Hidden> close;
        std::vector<std::vector<Eigen::Vector3d>> free;
        occlusion.cut(near, -1, true, 0.0, &close, &free);
        if (whole && close.empty() && free.size() == 1) {
          rims[rim.rimmed].push_back(std::move(rim.band));
          rims[rim.rimmed].back().points = std::move(free.front());
          overFilmOf(rims[rim.rimmed].back(), rim.rimmed);
          continue;
        }
        for (OcclusionIndex::Hidden& part : close) {
          ViewPrimitive piece = liftedPiece(part, rim.band, 0.5 * lift);
          overFilmOf(piece, rim.rimmed);
          primitives.push_back(std::move(piece));
        }
        for (std::vector<Eigen::Vector3d>& part : free) {
          rims[rim.rimmed].push_back(
              ViewPrimitive{std::move(part), rim.band.color, rim.band.source});
          overFilmOf(rims[rim.rimmed].back(), rim.rimmed);
        }
      }
    }
  }

  // The vectors' faces that a film covers, to draw again over it.
  void overFilms() {
    // The faces of vectors that a translucent polygon covers, drawn again over everything as
    // frame_passes.cpp's pass 3b draws them after the translucent surfaces, far to near: the parts
    // of them that nothing opaque hides.
    cutEach(overFilm, false,
            [&](ViewPrimitive& over, std::vector<OcclusionIndex::Hidden>& /*behind*/,
                std::vector<std::vector<Eigen::Vector3d>>& seen) {
              for (std::vector<Eigen::Vector3d>& part : seen) {
                const Extent extent = extentOf(part);
                const std::vector<Eigen::AlignedBox2d>& under =
                    rimOverBoxes[static_cast<std::size_t>(over.source)];
                if (std::any_of(
                        under.begin(), under.end(),
                        [&](const Eigen::AlignedBox2d& b) { return b.intersects(extent.box); }) ||
                    underFilm(extent)) {
                  overs.emplace_back(extent.nearest,
                                     ViewPrimitive{std::move(part), over.color, over.source});
                }
              }
            });
  }

  // Every polygon on the canvas, in the hiding's order, then what goes over the films; counted
  // into `polygons`.
  Result<void> paint(std::size_t& polygons) {
    if (occlusion.overBudget()) {
      return overBudgetError("cut the figure's " + std::to_string(primitives.size()) +
                                 " polygons against what hides them",
                             occlusion.budget());
    }
    std::stable_sort(overs.begin(), overs.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::stable_sort(rimOvers.begin(), rimOvers.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    overs.insert(overs.begin(), std::make_move_iterator(rimOvers.begin()),
                 std::make_move_iterator(rimOvers.end()));
    // A vector's rim is painted under its first face (below), so its faces stay in one group.
    for (ViewPrimitive& p : primitives) {
      if (!rims[static_cast<std::size_t>(p.source)].empty()) {
        p.unit = p.source;
      }
    }
    ROTVIZ_TRY_ASSIGN(std::vector<ViewPrimitive> ordered,
                      paintersOrder(std::move(primitives), orthographic, std::max(scale, 1.0),
                                    HidingBudget{}, apartSeen()));
    const std::vector<ViewPrimitive>& painted = ordered;
    // A polygon's corners on the page, and its area there in pixels.
    std::vector<Eigen::Vector2d> corners;
    const auto polygonPath = [&](const ViewPrimitive& p) {
      corners.clear();
      double area = 0.0;
      Eigen::Vector2d previous = page(toScreen(p.points.back()));
      for (const Eigen::Vector3d& q : p.points) {
        const Eigen::Vector2d s = page(toScreen(q));
        corners.push_back(s);
        area += previous.x() * s.y() - s.x() * previous.y();
        previous = s;
      }
      return std::abs(area) / 2.0 / (page.scale * page.scale);
    };
    // An opaque polygon is filled grown across its seams (half the seam's width; none for a
    // translucent one, whose overlaps would show).
    // Consecutive polygons of one colour (to the 8 bits a channel of the PNG has) are filled as
    // one shape: no seam between them, a translucent disc's triangles as one film, and a smaller
    // file.
    std::vector<std::vector<Eigen::Vector2d>> pending;
    Color pendingColor;
    const auto flush = [&]() {
      if (!pending.empty()) {
        canvas.polygons(pending, pendingColor);
        pending.clear();
      }
    };
    const auto add = [&](std::vector<Eigen::Vector2d> points, const Color& color) {
      const auto byte = [](float c) {
        return std::round(std::clamp(c, 0.0f, 1.0f) * 255.0f) / 255.0f;
      };
      const Color c{byte(color.r), byte(color.g), byte(color.b), byte(color.a)};
      if (!pending.empty() && (c.r != pendingColor.r || c.g != pendingColor.g ||
                               c.b != pendingColor.b || c.a != pendingColor.a)) {
        flush();
      }
      pendingColor = c;
      pending.push_back(std::move(points));
    };
    const auto fill = [&](const ViewPrimitive& p) {
      const double half = p.color.a < 1.0f ? 0.0 : (p.seamPx >= 0.0 ? p.seamPx : kSeamPx) / 2.0;
      add(half > 0.0 ? grownAcross(corners, p.inner, half * page.scale) : corners, p.color);
    };
    std::vector<bool> rimmed(list.items.size(), false);
    for (const ViewPrimitive& p : painted) {
      const auto source = static_cast<std::size_t>(p.source);
      if (!p.segment && !rimmed[source]) {
        rimmed[source] = true;
        if (partlyCovered[source]) {
          rims[source].clear();  // the raster layer has its rim (and where it is covered, none)
        }
        for (const ViewPrimitive& rim : rims[source]) {
          polygonPath(rim);
          fill(rim);
          ++polygons;
        }
      }
      if (p.segment) {
        Eigen::Vector2d a = page(toScreen(p.points[0]));
        Eigen::Vector2d b = page(toScreen(p.points[1]));
        const Eigen::Vector2d along = b - a;
        if (along.norm() > 1e-9) {
          // The GL outline reaches half its width past each end, so that corners close: a
          // quadrilateral as wide as the outline, as GL draws it.
          const Eigen::Vector2d half = along.normalized() * (outlinePx * page.scale / 2.0);
          a -= p.startIsEnd ? half : Eigen::Vector2d::Zero();
          b += p.endIsEnd ? half : Eigen::Vector2d::Zero();
          const Eigen::Vector2d side(-half.y(), half.x());
          add({a + side, b + side, b - side, a - side}, p.color);
        }
        ++polygons;
        continue;
      }
      if (polygonPath(p) < 1e-4) {
        continue;  // seen edge on
      }
      ++polygons;
      fill(p);
    }
    for (const auto& [depth, over] : overs) {
      if (polygonPath(over) < 1e-4) {
        continue;
      }
      ++polygons;
      fill(over);
    }
    flush();
    return {};
  }

  // The labels, as the PNG's layout sets them.
  void labels() {
    for (const PlacedLabel& placed : list.labels) {
      if (!placed.label->drawn) {
        continue;
      }
      if (placed.label->halo.a > 0.0f) {
        showLabel(canvas, placed.layout, placed.origin, page, placed.label->halo,
                  2.0 * haloPx(height) * page.scale);
      }
      showLabel(canvas, placed.layout, placed.origin, page, placed.label->color);
    }
  }

  [[nodiscard]] VectorFigure figureDrawn() const {
    return VectorFigure{framing.view, framing.projection, list.anchors(figure, width, height)};
  }

 private:
  struct Occluder {
    Eigen::AlignedBox2d box;
    double nearest;  // the largest view z
  };
  struct RimPart {
    ViewPrimitive band;
    std::size_t rimmed;  // the item it rims
    double radius;       // the casing's, round its axis
  };

  [[nodiscard]] Eigen::Vector2d toScreen(const Eigen::Vector3d& p) const {
    const Eigen::Vector4d clip = framing.projection * p.homogeneous();
    return toPixel(clip.head<3>() / clip.w(), width, height);
  }
  // How far apart as the hiding sees (x/−z and y/−z, or x and y) two primitives must be for
  // nothing painted round either to reach the other: their outline strokes, the seams, the
  // rims and the antialiasing, in pixels, with room to spare.
  [[nodiscard]] double apartSeen() const {
    const double casingPx = std::max(kMinCasingPx, kCasingPx * height / 1200.0);
    const double px = 4.0 + 2.0 * (outlinePx + casingPx + kSeamPx);
    const double perUnit = std::min(std::abs(framing.projection(0, 0)) * width,
                                    std::abs(framing.projection(1, 1)) * height) /
                           2.0;
    return perUnit > 0.0 && std::isfinite(perUnit) ? px / perUnit : -1.0;
  }
  // toScreen as a callable, for the functions that take one.
  [[nodiscard]] std::function<Eigen::Vector2d(const Eigen::Vector3d&)> screen() const {
    return [this](const Eigen::Vector3d& p) { return toScreen(p); };
  }
  [[nodiscard]] Eigen::Vector3d toEyeAt(const Eigen::Vector3d& p) const {
    return orthographic ? Eigen::Vector3d(Eigen::Vector3d::UnitZ())
                        : Eigen::Vector3d(-p.normalized());
  }

  VectorCanvas& canvas;
  const Figure& figure;
  const RenderOptions& options;
  const SequencePlan planned;
  const DrawList list;
  const Framing& framing;
  const PageMapping page;
  // The scene's size, for the tolerances of hiding and the lift of outlines off their faces.
  double scale = 0.0;
  double lift = 0.0;
  std::vector<ViewPrimitive> primitives;
  std::vector<ViewPrimitive> hidden;    // the faces of vectors that show through bodies
  std::vector<ViewPrimitive> overFilm;  // and over the translucent surfaces in front of them
  // The opaque polygons but the casings, for what they hide of the vectors and their rims.
  OcclusionIndex occlusion;
  std::vector<std::vector<ViewPrimitive>> rims;  // by the item they rim
  std::vector<Occluder> films;                   // the translucent polygons
  std::vector<RimPart> rimParts;
  const double outlinePx;
  // With a raster layer: the depth of its bodies, and the items that they cover in part (whose
  // rims would be drawn over them).
  std::optional<DepthMap> bodies;
  std::vector<bool> partlyCovered;
  // The rims' copies over the films, by depth; by item, the boxes of its rim's copies, under
  // which its own faces are drawn again.
  std::vector<std::pair<double, ViewPrimitive>> rimOvers;
  std::vector<std::vector<Eigen::AlignedBox2d>> rimOverBoxes;
  std::vector<std::pair<double, ViewPrimitive>> overs;  // what is drawn over the films, by depth
  const int width;
  const int height;
  const bool orthographic;
  const bool translucentVectors;
};

Result<VectorFigure> drawFigure(VectorCanvas& canvas, const VectorPanel& panel,
                                const PageMapping& page, std::size_t& polygons) {
  // Framed and labelled as the GL renderer does at one sample a pixel with its multisampling:
  // the glyph atlas at the image's own size gives the same label boxes as the PNG's.
  const ContextLimits limits{kMaxImageSide, kMaxSamples, "vector"};
  const Figure& figure = panel.figure;
  const RenderOptions& options = panel.options;
  ROTVIZ_TRY_ASSIGN(SequencePlan planned, planSequence(
                                              limits, 1, [&](int) { return figure; },
                                              [&](int) { return options.camera; }, options, {}));
  if (panel.framing) {
    planned.framings = {*panel.framing};
    planned.frames.clear();
  }
  FigurePainter painter(canvas, figure, options, std::move(planned), page);
  if (panel.raster != nullptr) {
    painter.rasterLayer(*panel.raster);
  }
  painter.collect();
  painter.outlines();
  painter.hiddenFaces();
  painter.placeRims();
  painter.overFilms();
  ROTVIZ_TRY(painter.paint(polygons));
  if (panel.labels) {
    painter.labels();
  }
  return painter.figureDrawn();
}

}  // namespace

// The page: `recording` cut to `crop` (in points), on the background, as PDF 1.4 with rotviz's
// metadata (`rasterNote` as its keywords, when not empty).
Result<std::string> writePdf(cairo_surface_t* recording, const Eigen::AlignedBox2d& crop,
                             const VectorPageOptions& options, const std::string& rasterNote) {
  const Eigen::Vector2d size = crop.sizes();
  std::string bytes;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(appendTo, &bytes, size.x(), size.y());
  // PDF 1.4, which has all a page needs (transparency came with it): from 1.5 on, Cairo 1.18
  // packs the objects into compressed object streams with a cross-reference stream, and the page
  // group can no longer be taken out in place (dropPageGroups); Cairo 1.16 writes 1.5 without
  // them.
  cairo_pdf_surface_restrict_to_version(surface, CAIRO_PDF_VERSION_1_4);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, kVersionName);
  if (!options.title.empty()) {
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, options.title.c_str());
  }
  if (!rasterNote.empty()) {
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_KEYWORDS, rasterNote.c_str());
  }
  // Reproducible files where the caller asks for them (reproducible-builds.org).
  if (options.creationTime) {
    std::tm utc{};
    const auto time = static_cast<std::time_t>(*options.creationTime);
    if (gmtime_r(&time, &utc) != nullptr) {
      char date[32];
      std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, date);
    }
  }
  if (const cairo_status_t opened = cairo_surface_status(surface); opened != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    return Error{std::string("Cairo could not start the PDF: ") + cairo_status_to_string(opened)};
  }
  cairo_t* cr = cairo_create(surface);
  if (options.background.a > 0.0f) {
    cairoCanvas(cr)->rectangle(Eigen::Vector2d::Zero(), size, options.background, 0.0);
  }
  cairo_set_source_surface(cr, recording, -crop.min().x(), -crop.min().y());
  cairo_paint(cr);
  const cairo_status_t painted = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (painted != CAIRO_STATUS_SUCCESS || status != CAIRO_STATUS_SUCCESS) {
    return Error{std::string("Cairo could not write the PDF: ") +
                 cairo_status_to_string(painted != CAIRO_STATUS_SUCCESS ? painted : status)};
  }
  if (bytes.empty()) {
    return Error{"Cairo wrote an empty PDF"};
  }
  // Two figures on one LaTeX page would make pdfTeX warn of their page groups.
  dropPageGroups(bytes);
  return bytes;
}

// The page's crop (options.cropMarginPt) round what `recording` draws and every label's place,
// drawn or left to LaTeX; without a crop margin, the whole page.
PageCrop cropOf(cairo_surface_t* recording, const VectorPageOptions& options,
                const std::vector<VectorPanel>& panels, const std::vector<VectorTitle>& titles,
                const std::vector<VectorFigure>& figures) {
  const double scale = 72.0 / (options.dpi > 0.0 ? options.dpi : kDefaultDpi);
  const Eigen::AlignedBox2d whole(Eigen::Vector2d::Zero(),
                                  Eigen::Vector2d(options.width * scale, options.height * scale));
  if (!options.cropMarginPt) {
    return PageCrop{whole, whole};
  }
  Eigen::AlignedBox2d content;
  double x = 0.0;
  double y = 0.0;
  double w = 0.0;
  double h = 0.0;
  cairo_recording_surface_ink_extents(recording, &x, &y, &w, &h);
  if (w > 0.0 && h > 0.0) {
    content.extend(Eigen::Vector2d(x, y)).extend(Eigen::Vector2d(x + w, y + h));
  }
  for (const VectorTitle& t : titles) {
    Result<CentredText> centred = centredText(t.text, t.box[2], t.box[3], t.fontPx);
    if (!t.drawn && centred) {
      const Eigen::Vector2d origin(t.box[0] + static_cast<double>(centred->originX),
                                   t.box[1] + static_cast<double>(centred->originY));
      content.extend((origin + Eigen::Vector2d(centred->layout.left, centred->layout.top)) * scale)
          .extend((origin + Eigen::Vector2d(centred->layout.right, centred->layout.bottom)) *
                  scale);
    }
  }
  for (std::size_t i = 0; i < figures.size(); ++i) {
    for (const auto& [name, anchor] : figures[i].anchors) {
      if (anchor.textBox) {
        const Eigen::Vector4d& b = *anchor.textBox;
        content.extend((b.head<2>() + panels[i].offset) * scale)
            .extend((b.head<2>() + b.tail<2>() + panels[i].offset) * scale);
      }
    }
  }
  return cropPage(content, whole.sizes(), scale, *options.cropMarginPt, options.cropSize.width,
                  options.cropSize.height);
}

Result<VectorPage> renderVectorPage(const VectorPageOptions& options,
                                    const std::vector<VectorPanel>& panels,
                                    const std::vector<VectorTitle>& titles) {
  // Names, not a structured binding: clang before 16 cannot capture one in the lambdas below.
  const int width = options.width;
  const int height = options.height;
  const double dpi = options.dpi;
  const Color& background = options.background;
  const VectorFormat format = options.format;
  const bool measureOnly = options.measureOnly;
  ROTVIZ_TRY(labelFontsLoaded());
  VectorPage page;
  const double scale = 72.0 / (dpi > 0.0 ? dpi : kDefaultDpi);
  const double pageWidth = width * scale;
  const double pageHeight = height * scale;
  // Everything is drawn once, in the page's points, into a recording; the file is that
  // recording, whole or cropped to what it draws.
  const cairo_rectangle_t whole{0.0, 0.0, pageWidth, pageHeight};
  cairo_surface_t* recording = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &whole);
  // The titles and the panels, their figures kept in the page. Drawn once: for an SVG the
  // calls are kept as they are made and drawn again, moved by the crop.
  std::optional<RecordedCalls> calls;
  const auto drawPage = [&](VectorCanvas& canvas) -> std::optional<Error> {
    for (const VectorTitle& t : titles) {
      ROTVIZ_TRY_ASSIGN(CentredText centred, centredText(t.text, t.box[2], t.box[3], t.fontPx));
      if (!t.drawn) {
        continue;
      }
      showLabel(canvas, centred.layout,
                Eigen::Vector2d(t.box[0] + static_cast<double>(centred.originX),
                                t.box[1] + static_cast<double>(centred.originY)),
                PageMapping{scale, Eigen::Vector2d::Zero()}, t.color);
    }
    for (const VectorPanel& panel : panels) {
      const PageMapping mapping{scale, panel.offset};
      const Eigen::Vector2d corner = mapping(Eigen::Vector2d::Zero());
      const Eigen::Vector2d size(panel.options.width * scale, panel.options.height * scale);
      canvas.pushClip(corner, size);
      const Color& own = panel.options.background;
      if (own.a > 0.0f && (own.r != background.r || own.g != background.g ||
                           own.b != background.b || own.a != background.a)) {
        canvas.rectangle(corner, size, own, 0.0);
      }
      Result<VectorFigure> drawn = drawFigure(canvas, panel, mapping, page.polygons);
      canvas.popClip();
      if (!drawn) {
        return drawn.error();
      }
      page.figures.push_back(std::move(drawn).value());
    }
    return std::nullopt;
  };
  cairo_t* cr = cairo_create(recording);
  std::optional<Error> failed;
  {
    const std::unique_ptr<VectorCanvas> cairoPage = cairoCanvas(cr);
    if (format == VectorFormat::Svg && !measureOnly) {
      calls.emplace(*cairoPage);
    }
    failed = drawPage(calls ? calls->canvas() : *cairoPage);
  }
  // A context in error ignores what comes after (out of memory, a coordinate that is not a
  // number): the page would be blank or cut short, so it is an error, not a file.
  if (const cairo_status_t drawn = cairo_status(cr); !failed && drawn != CAIRO_STATUS_SUCCESS) {
    failed = Error{std::string("Cairo could not draw the page: ") + cairo_status_to_string(drawn)};
  }
  cairo_destroy(cr);
  if (const cairo_status_t recorded = cairo_surface_status(recording);
      !failed && recorded != CAIRO_STATUS_SUCCESS) {
    failed =
        Error{std::string("Cairo could not record the page: ") + cairo_status_to_string(recorded)};
  }
  if (failed) {
    cairo_surface_destroy(recording);
    return *failed;
  }
  // The crop: the ink, and every label's place (drawn or left to LaTeX), with the margin round
  // them, within the page.
  const PageCrop crop = cropOf(recording, options, panels, titles, page.figures);
  const Eigen::AlignedBox2d& box = crop.page;
  const Eigen::AlignedBox2d& contentBox = crop.content;
  page.contentPx = Eigen::Vector4d(contentBox.min().x() / scale, contentBox.min().y() / scale,
                                   contentBox.sizes().x() / scale, contentBox.sizes().y() / scale);
  const Eigen::Vector2d size = box.sizes();
  page.widthPt = size.x();
  page.cropPx = Eigen::Vector4d(box.min().x() / scale, box.min().y() / scale, size.x() / scale,
                                size.y() / scale);
  if (measureOnly) {
    cairo_surface_destroy(recording);
    return page;
  }
  // A page with a raster layer says so: in the PDF's keywords, in a comment of the SVG.
  const bool rastered = std::any_of(panels.begin(), panels.end(),
                                    [](const VectorPanel& p) { return p.raster != nullptr; });
  const std::string rasterNote =
      "rotviz raster layer: bodies of more than " + std::to_string(kMaxVectorMeshTriangles) +
      " triangles are drawn as pixels at " +
      std::to_string(static_cast<int>(std::lround(dpi > 0.0 ? dpi : kDefaultDpi))) +
      " dpi, under the vectors and the text";
  if (format == VectorFormat::Svg) {
    // Written by rotviz itself from the same calls, moved by the crop: Cairo's SVG differs from
    // one version to the next (units, text, structure), and leaks a little of every recording it
    // is given to paint (1.16).
    cairo_surface_destroy(recording);
    SvgCanvas svg(size.x(), size.y());
    if (background.a > 0.0f) {
      svg.rectangle(Eigen::Vector2d::Zero(), size, background, 0.0);
    }
    calls->replay(svg, -box.min());
    page.bytes = svg.finish(rastered ? rasterNote : std::string());
    addSvgText(page.bytes, svgTextRuns(panels, page.figures, titles, scale, -box.min() / scale));
    return page;
  }
  Result<std::string> pdf = writePdf(recording, box, options, rastered ? rasterNote : "");
  cairo_surface_destroy(recording);
  if (!pdf) {
    return pdf.error();
  }
  page.bytes = std::move(pdf).value();
  return page;
}

}  // namespace rotviz::render
