#include "label_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rotviz/core/orthogonal.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::render {
namespace {

constexpr double kPi = std::numbers::pi;
// The share of its box a title may fill across before it is drawn smaller.
constexpr double kTitleShare = 0.94;

// Square cells over a width×height image; what lies outside it falls into the border cells.
class CellGrid {
 public:
  CellGrid(int width, int height, double cell)
      : cell_(cell),
        columns_(std::max(1, static_cast<int>(std::ceil(width / cell)))),
        rows_(std::max(1, static_cast<int>(std::ceil(height / cell)))) {}

  [[nodiscard]] std::size_t cells() const { return static_cast<std::size_t>(columns_) * rows_; }
  // The cell of a finite point.
  [[nodiscard]] std::size_t cellOf(double x, double y) const {
    return static_cast<std::size_t>(row(y)) * columns_ + column(x);
  }
  // Calls visit(cell) once for each cell that [x0, x1] × [y0, y1] (finite) touches.
  template <typename Visit>
  void forCells(double x0, double y0, double x1, double y1, Visit&& visit) const {
    for (int r = row(y0); r <= row(y1); ++r) {
      for (int c = column(x0); c <= column(x1); ++c) {
        visit(static_cast<std::size_t>(r) * columns_ + c);
      }
    }
  }

 private:
  [[nodiscard]] int column(double x) const {
    return static_cast<int>(std::clamp(std::floor(x / cell_), 0.0, columns_ - 1.0));
  }
  [[nodiscard]] int row(double y) const {
    return static_cast<int>(std::clamp(std::floor(y / cell_), 0.0, rows_ - 1.0));
  }
  double cell_;
  int columns_;
  int rows_;
};

}  // namespace

Eigen::Vector4d labelBox(const LaidOutLabel& layout, const LabelSpot& spot, double fontPx) {
  const Eigen::Vector2d& anchor = spot.anchor;
  const double extraGap = spot.extraGap;
  const bool corner = spot.corner;
  Eigen::Vector2d u = anchor - spot.away;
  u = u.norm() < 1.0 ? Eigen::Vector2d(1.0, -1.0).normalized() : Eigen::Vector2d(u.normalized());
  if (spot.turnRad != 0.0) {  // the camera fit's boxes, of every label many times, turn none
    u = Eigen::Rotation2Dd(spot.turnRad) * u;
  }
  const double w = layout.right - layout.left;
  const double h = layout.bottom - layout.top;
  const double gap = 0.35 * fontPx + extraGap;
  // Corner-aligned: the box's side moves over smoothly from centred (along an axis) to its
  // corner (beyond 24° from it).
  const auto side = [](double c) { return std::clamp(c / 0.4, -1.0, 1.0); };
  const Eigen::Vector2d center =
      corner
          ? Eigen::Vector2d(anchor + u * gap +
                            0.5 * Eigen::Vector2d(w * side(u.x()), h * side(u.y())))
          : Eigen::Vector2d(anchor + u * (gap + 0.5 * (std::abs(u.x()) * w + std::abs(u.y()) * h)));
  return Eigen::Vector4d(center.x() - 0.5 * w, center.y() - 0.5 * h, w, h);
}

PlacedLabel placeLabel(const Label& label, const LaidOutLabel& layout, const LabelSpot& spot,
                       double fontPx, double width, double height) {
  Eigen::Vector4d box = labelBox(layout, spot, fontPx);
  const double pad = 0.25 * fontPx;
  box[0] = std::clamp(box[0], pad, std::max(pad, width - pad - box[2]));
  box[1] = std::clamp(box[1], pad, std::max(pad, height - pad - box[3]));
  return PlacedLabel{&label, layout, Eigen::Vector2d(box[0] - layout.left, box[1] - layout.top),
                     box};
}

namespace {

// Points along every arrow and arc of the figure, every ~4 pixels: the ink a label should not
// cover.
std::vector<Eigen::Vector2d> inkPoints(const Figure& figure, const Framing& f, int width,
                                       int height) {
  std::vector<Eigen::Vector2d> ink;
  const auto addSegment = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector2d pa = toPixel(projectNdc(f, a), width, height);
    const Eigen::Vector2d pb = toPixel(projectNdc(f, b), width, height);
    const int steps = std::clamp(static_cast<int>((pb - pa).norm() / 4.0), 1, 2000);
    for (int k = 0; k <= steps; ++k) {
      ink.emplace_back(pa + (pb - pa) * (static_cast<double>(k) / steps));
    }
  };
  for (const Arrow& a : figure.arrows) {
    addSegment(a.from, a.to);
  }
  for (const Arc& arc : figure.arcs) {
    Eigen::Vector3d previous = arc.start;
    for (int k = 1; k <= 32; ++k) {
      const Eigen::Vector3d next =
          arc.center + rodrigues(1, arc.axis, arc.angleRad * k / 32.0) * (arc.start - arc.center);
      addSegment(previous, next);
      previous = next;
    }
  }
  return ink;
}

// A place a label may take: turned from its own direction, `step` gaps further out, the box
// beyond the anchor or with its corner there; `cost` orders them.
struct Candidate {
  double turnDeg;
  int step;
  bool corner;
  long long cost;
};

// The places a label may take, cheapest first (stable: among equals, the order written): its own
// direction, turned either way, further out step by step, the box beyond the anchor or with its
// corner there. Made once.
const std::vector<Candidate>& labelCandidates() {
  static const std::vector<Candidate> list = [] {
    std::vector<Candidate> candidates;
    for (const double turnDeg :
         {0.0, 35.0, -35.0, 70.0, -70.0, 90.0, -90.0, 110.0, -110.0, 145.0, -145.0, 180.0}) {
      for (int step = 0; step <= 6; ++step) {
        for (const bool corner : {false, true}) {
          candidates.push_back(Candidate{
              turnDeg, step, corner,
              step + static_cast<long long>(std::abs(turnDeg) / 10.0) + (corner ? 1 : 0)});
        }
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
    return candidates;
  }();
  return list;
}

// The distance from a point (the anchor) to the box's nearest point.
double distanceToBox(const Eigen::Vector2d& p, const Eigen::Vector4d& box) {
  const double dx = std::max({box[0] - p.x(), 0.0, p.x() - box[0] - box[2]});
  const double dy = std::max({box[1] - p.y(), 0.0, p.y() - box[1] - box[3]});
  return std::hypot(dx, dy);
}

// Places labels one by one, each where it overlaps least of what is drawn and placed. The
// placed boxes, the arrowheads and the ink sit in cells of a grid over the image, so that a
// candidate looks only at what is near it (the answers are those of looking at everything).
class LabelPlacer {
 public:
  LabelPlacer(const Figure& figure, const Framing& f, double fontPx, int width, int height,
              const std::vector<HeadBox>& heads)
      : framing_(f),
        fontPx_(fontPx),
        width_(width),
        height_(height),
        heads_(heads),
        grid_(width, height, std::max(8.0, 2.0 * fontPx)),
        boxesIn_(grid_.cells()),
        headsIn_(grid_.cells()),
        inkIn_(grid_.cells()) {
    for (std::size_t k = 0; k < heads.size(); ++k) {
      const Eigen::AlignedBox2d& h = heads[k].box;
      if (h.min().allFinite() && h.max().allFinite()) {
        grid_.forCells(h.min().x(), h.min().y(), h.max().x(), h.max().y(),
                       [&](std::size_t cell) { headsIn_[cell].push_back(k); });
      }
    }
    for (const Eigen::Vector2d& p : inkPoints(figure, f, width, height)) {
      if (std::isfinite(p.x()) && std::isfinite(p.y())) {
        inkIn_[grid_.cellOf(p.x(), p.y())].push_back(p);
      }
    }
  }

  // Places the label at its best candidate and keeps it there.
  void place(const Label& label, const LaidOutLabel& layout) {
    const Eigen::Vector2d anchor = toPixel(projectNdc(framing_, label.anchor), width_, height_);
    const Eigen::Vector2d away = toPixel(projectNdc(framing_, label.awayFrom), width_, height_);
    // A sight marker round the anchor: the label goes beyond its ring.
    const HeadBox* own = nullptr;
    for (const HeadBox& h : heads_) {
      if (h.ringRadius > 0.0 &&
          (h.tip - label.anchor).norm() <= 1e-12 * std::max(1.0, label.anchor.norm())) {
        own = &h;
      }
    }
    const double clearance = own ? (own->ringCentre - anchor).norm() + own->ringRadius : 0.0;
    PlacedLabel best =
        placeLabel(label, layout, LabelSpot{anchor, away, clearance}, fontPx_, width_, height_);
    long long bestScore = std::numeric_limits<long long>::max();
    for (const Candidate& c : labelCandidates()) {
      if (c.cost >= bestScore) {
        break;  // sorted by cost: no later candidate can score less
      }
      const PlacedLabel candidate =
          placeLabel(label, layout,
                     LabelSpot{anchor, away, clearance + 0.35 * fontPx_ * c.step,
                               c.turnDeg * kPi / 180.0, c.corner},
                     fontPx_, width_, height_);
      // Overlapping a label or an arrowhead is worst; then lying far from the anchor; then each
      // covered point; then distance from the preferred place (a covered point outweighs
      // every move). Each part is added while the candidate can still score less than the best.
      long long score = c.cost + (overlaps(candidate.box) ? 1'000'000'000LL : 0);
      if (score < bestScore) {
        score += 100'000'000LL * headsCovered(candidate.box, own);
      }
      if (score < bestScore &&
          distanceToBox(anchor, candidate.box) - clearance > kMaxLabelDistance * candidate.box[3]) {
        score += 1'000'000LL;
      }
      if (score < bestScore) {
        score += 1000LL * covered(candidate.box, (bestScore - score) / 1000 + 1);
      }
      if (score < bestScore) {
        bestScore = score;
        best = candidate;
      }
      if (score == c.cost) {
        break;  // free and clear: no later candidate costs less
      }
    }
    keep(best);
  }

  std::vector<PlacedLabel> placed() && { return std::move(placed_); }

 private:
  // Whether the box comes within the pad of a placed label.
  [[nodiscard]] bool overlaps(const Eigen::Vector4d& box) const {
    if (!box.allFinite()) {
      return false;  // a NaN compares false: it overlaps nothing
    }
    const double pad = padding();
    bool found = false;
    grid_.forCells(box[0], box[1], box[0] + box[2], box[1] + box[3], [&](std::size_t cell) {
      for (const std::size_t index : boxesIn_[cell]) {
        const Eigen::Vector4d& o = placed_[index].box;
        found = found || (box[0] < o[0] + o[2] + pad && o[0] < box[0] + box[2] + pad &&
                          box[1] < o[1] + o[3] + pad && o[1] < box[1] + box[3] + pad);
      }
    });
    return found;
  }

  // How many arrowheads the box covers (each once). The label's own sight marker (`own`)
  // counts only where the box meets its ring.
  int headsCovered(const Eigen::Vector4d& box, const HeadBox* own) {
    seen_.clear();
    if (!box.allFinite()) {
      return 0;
    }
    grid_.forCells(box[0], box[1], box[0] + box[2], box[1] + box[3], [&](std::size_t cell) {
      for (const std::size_t k : headsIn_[cell]) {
        const Eigen::AlignedBox2d& h = heads_[k].box;
        if (box[0] < h.max().x() && h.min().x() < box[0] + box[2] && box[1] < h.max().y() &&
            h.min().y() < box[1] + box[3] &&
            std::find(seen_.begin(), seen_.end(), k) == seen_.end()) {
          if (&heads_[k] == own && distanceToBox(own->ringCentre, box) >= own->ringRadius) {
            continue;
          }
          seen_.push_back(k);
        }
      }
    });
    return static_cast<int>(seen_.size());
  }

  // The points of the drawn lines the box covers, counted up to `enough`.
  [[nodiscard]] long long covered(const Eigen::Vector4d& box, long long enough) const {
    long long count = 0;
    if (!box.allFinite()) {
      return count;
    }
    const double margin = 0.15 * fontPx_;
    const double x0 = box[0] - margin;
    const double y0 = box[1] - margin;
    const double x1 = box[0] + box[2] + margin;
    const double y1 = box[1] + box[3] + margin;
    grid_.forCells(x0, y0, x1, y1, [&](std::size_t cell) {
      for (const Eigen::Vector2d& p : inkIn_[cell]) {
        if (count >= enough) {
          return;
        }
        count += p.x() > x0 && p.x() < x1 && p.y() > y0 && p.y() < y1 ? 1 : 0;
      }
    });
    return count;
  }

  void keep(const PlacedLabel& label) {
    placed_.push_back(label);
    const Eigen::Vector4d& o = label.box;
    const double pad = padding();
    if (o.allFinite()) {
      grid_.forCells(o[0] - pad, o[1] - pad, o[0] + o[2] + pad, o[1] + o[3] + pad,
                     [&](std::size_t cell) { boxesIn_[cell].push_back(placed_.size() - 1); });
    }
  }

  // What keeps neighbouring labels visibly apart.
  [[nodiscard]] double padding() const { return 0.3 * fontPx_; }

  const Framing& framing_;
  double fontPx_;
  int width_;
  int height_;
  const std::vector<HeadBox>& heads_;
  CellGrid grid_;
  std::vector<std::vector<std::size_t>> boxesIn_;
  std::vector<std::vector<std::size_t>> headsIn_;
  std::vector<std::vector<Eigen::Vector2d>> inkIn_;
  std::vector<PlacedLabel> placed_;
  std::vector<std::size_t> seen_;
};

}  // namespace

std::vector<PlacedLabel> placeLabels(const Figure& figure, const std::vector<LaidOutLabel>& layouts,
                                     const Framing& f, double fontPx, int width, int height,
                                     const std::vector<HeadBox>& heads) {
  LabelPlacer placer(figure, f, fontPx, width, height, heads);
  for (std::size_t i = 0; i < figure.labels.size(); ++i) {
    placer.place(figure.labels[i], layouts[i]);
  }
  return std::move(placer).placed();
}

double titleFontPx(const std::string& text, int width, double fontPx) {
  if (characterCount(text) > kMaxLabelLength) {
    return fontPx;
  }
  Result<TextAtlas> atlas = TextAtlas::build({text}, static_cast<float>(fontPx));
  if (!atlas) {
    return fontPx;
  }
  const LaidOutLabel layout = atlas->layout(text);
  const double textWidth = layout.right - layout.left;
  return textWidth > kTitleShare * width ? fontPx * kTitleShare * width / textWidth : fontPx;
}

Result<CentredText> centredText(const std::string& text, int width, int height, double fontPx) {
  if (characterCount(text) > kMaxLabelLength) {
    return Error{"the title is " + std::to_string(characterCount(text)) +
                 " characters long, more than the limit of " + std::to_string(kMaxLabelLength)};
  }
  Result<TextAtlas> atlas = TextAtlas::build({text}, static_cast<float>(fontPx));
  if (!atlas) {
    return atlas.error();
  }
  LaidOutLabel layout = atlas->layout(text);
  const double textWidth = layout.right - layout.left;
  if (textWidth > kTitleShare * width) {
    const double fitted = fontPx * kTitleShare * width / textWidth;
    atlas = TextAtlas::build({text}, static_cast<float>(fitted));
    if (!atlas) {
      return atlas.error();
    }
    layout = atlas->layout(text);
  }
  const float ox =
      std::round(0.5f * (static_cast<float>(width) - (layout.right - layout.left)) - layout.left);
  const float oy =
      std::round(0.5f * (static_cast<float>(height) - (layout.bottom - layout.top)) - layout.top);
  return CentredText{std::move(atlas).value(), std::move(layout), ox, oy};
}

LaidOutLabel layoutInPixels(const TextAtlas& atlas, const std::string& text, int supersample) {
  LaidOutLabel layout = atlas.layout(text);
  const auto scale = static_cast<float>(1.0 / supersample);
  layout.left *= scale;
  layout.right *= scale;
  layout.top *= scale;
  layout.bottom *= scale;
  for (std::vector<GlyphQuad>* quads : {&layout.quads, &layout.rules}) {
    for (GlyphQuad& q : *quads) {
      q.x0 *= scale;
      q.x1 *= scale;
      q.y0 *= scale;
      q.y1 *= scale;
    }
  }
  for (PlacedGlyph& g : layout.glyphs) {
    g.x *= scale;
    g.y *= scale;
    g.emPx *= scale;
  }
  return layout;
}

}  // namespace rotviz::render
