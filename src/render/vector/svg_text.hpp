// The text of an SVG page's labels and titles (private to rotviz::render; GL-free). Cairo
// draws text in an SVG as glyph outlines, which look as the PNG does anywhere but cannot be
// searched, selected or read aloud; so each drawn label and title is also written as a
// transparent <text> of its plain text (labelPlainText) over its glyphs, fitted to the same box.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rotviz/render/vector.hpp"

namespace rotviz::render {

// A line of text in the page's points: its box's left end on the baseline, its font size and
// its width.
struct SvgTextRun {
  std::string text;  // plain UTF-8
  Eigen::Vector2d baseline = Eigen::Vector2d::Zero();
  double sizePt = 0.0;
  double widthPt = 0.0;
};

// The runs of the drawn labels (from the figures' anchors) and titles of a page whose panels
// and titles are in pixels of `scale` points, moved by `shift` pixels (the crop).
std::vector<SvgTextRun> svgTextRuns(const std::vector<VectorPanel>& panels,
                                    const std::vector<VectorFigure>& figures,
                                    const std::vector<VectorTitle>& titles, double scale,
                                    const Eigen::Vector2d& shift);

// `svg` with the runs as one group of transparent <text> elements before its closing </svg>.
void addSvgText(std::string& svg, const std::vector<SvgTextRun>& runs);

}  // namespace rotviz::render
