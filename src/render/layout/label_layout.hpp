// Where labels go (private to rotviz::render): each beside its anchor, away from what it
// labels, clear of the other labels and of the drawn lines. GL-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "framing.hpp"
#include "rotviz/scene/figure.hpp"
#include "text.hpp"

namespace rotviz::render {

// An arrowhead (an arrow's or an arc's) as the image shows it: the world point of its tip and
// the pixel box (x right, y down) of its projected cone, which labels keep clear of. An arrow
// along the line of sight has a sight marker there too: its ring (pixel centre and radius, 0 for
// none) is in the box, and a label anchored at the tip is placed beyond the ring.
struct HeadBox {
  Eigen::Vector3d tip;
  Eigen::AlignedBox2d box;
  Eigen::Vector2d ringCentre = Eigen::Vector2d::Zero();
  double ringRadius = 0.0;
};

struct PlacedLabel {
  const Label* label;
  LaidOutLabel layout;
  Eigen::Vector2d origin;  // pixel position of the baseline's left end
  Eigen::Vector4d box;     // x, y, w, h
};

// How far a label's box may lie from its anchor (the nearest point of the box), in heights of
// the box: placeLabels keeps within it where it can.
inline constexpr double kMaxLabelDistance = 2.0;

// Where a label is tried, in pixels: beside `anchor` on the side away from `away`, turned by
// turnRad, `extraGap` further out; wholly beyond the anchor along that direction, or with
// `corner`, with its nearest corner (or side, near the axes) there, which keeps a wide label
// close to its anchor on a diagonal.
struct LabelSpot {
  Eigen::Vector2d anchor;
  Eigen::Vector2d away;
  double extraGap = 0.0;
  double turnRad = 0.0;
  bool corner = false;
};
// The box (x, y, w, h) at `spot`, before it is kept inside the image.
Eigen::Vector4d labelBox(const LaidOutLabel& layout, const LabelSpot& spot, double fontPx);
// The label's box and origin there, kept inside the `width` × `height` image.
PlacedLabel placeLabel(const Label& label, const LaidOutLabel& layout, const LabelSpot& spot,
                       double fontPx, double width, double height);
// Labels in order. Each takes, among its own direction and directions turned away from it,
// each further out step by step, the first place that overlaps no earlier label and no
// arrowhead (`heads`), lies within kMaxLabelDistance of its anchor, and covers the fewest points
// of the drawn lines (arrows, arcs); ties go to the earliest candidate.
std::vector<PlacedLabel> placeLabels(const Figure& figure, const std::vector<LaidOutLabel>& layouts,
                                     const Framing& f, double fontPx, int width, int height,
                                     const std::vector<HeadBox>& heads = {});
// A line of text centred in a width×height band (a title): its glyphs at fontPx, or smaller to
// fit within 94% of the width, and the origin that puts its box's middle at the band's, on the
// pixel grid.
struct CentredText {
  TextAtlas atlas;
  LaidOutLabel layout;
  float originX = 0;
  float originY = 0;
};
Result<CentredText> centredText(const std::string& text, int width, int height, double fontPx);
// The size centredText draws `text` at in a band `width` wide (fontPx where it cannot be laid
// out: centredText says why).
double titleFontPx(const std::string& text, int width, double fontPx);

// A label's glyphs and box in output pixels (the atlas was packed at the supersampled size).
LaidOutLabel layoutInPixels(const TextAtlas& atlas, const std::string& text, int supersample);

}  // namespace rotviz::render
