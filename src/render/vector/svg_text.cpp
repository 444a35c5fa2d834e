#include "svg_text.hpp"

#include <cstdio>

#include "label_layout.hpp"
#include "rotviz/base/xml_text.hpp"
#include "rotviz/scene/markup.hpp"
#include "text.hpp"

namespace rotviz::render {
namespace {

// The share of a label's box (the font's ascent to its descent) above its baseline.
double ascentShare() {
  static const double share = [] {
    Result<CentredText> probe = centredText("x", 400, 400, 100.0);
    if (!probe || probe->layout.bottom <= probe->layout.top) {
      return 0.8;
    }
    return -static_cast<double>(probe->layout.top) /
           static_cast<double>(probe->layout.bottom - probe->layout.top);
  }();
  return share;
}

}  // namespace

std::vector<SvgTextRun> svgTextRuns(const std::vector<VectorPanel>& panels,
                                    const std::vector<VectorFigure>& figures,
                                    const std::vector<VectorTitle>& titles, double scale,
                                    const Eigen::Vector2d& shift) {
  std::vector<SvgTextRun> runs;
  const auto add = [&](const std::string& markup, const Eigen::Vector2d& topLeft, double width,
                       double height) {
    std::string text = labelPlainText(markup);
    if (text.empty() || width <= 0.0 || height <= 0.0) {
      return;
    }
    runs.push_back({std::move(text),
                    (topLeft + Eigen::Vector2d(0.0, ascentShare() * height) + shift) * scale,
                    height / labelHeightPerEm() * scale, width * scale});
  };
  for (const VectorTitle& t : titles) {
    Result<CentredText> centred = centredText(t.text, t.box[2], t.box[3], t.fontPx);
    if (!t.drawn || !centred) {
      continue;
    }
    const LaidOutLabel& layout = centred->layout;
    add(t.text,
        Eigen::Vector2d(t.box[0] + static_cast<double>(centred->originX + layout.left),
                        t.box[1] + static_cast<double>(centred->originY + layout.top)),
        layout.right - layout.left, layout.bottom - layout.top);
  }
  for (std::size_t i = 0; i < panels.size() && i < figures.size(); ++i) {
    if (!panels[i].labels) {
      continue;
    }
    for (const auto& [name, anchor] : figures[i].anchors) {
      if (anchor.textBox && anchor.drawn) {
        const Eigen::Vector4d& box = *anchor.textBox;
        add(anchor.text, panels[i].offset + box.head<2>(), box[2], box[3]);
      }
    }
  }
  return runs;
}

void addSvgText(std::string& svg, const std::vector<SvgTextRun>& runs) {
  const std::size_t end = svg.rfind("</svg>");
  if (runs.empty() || end == std::string::npos) {
    return;
  }
  std::string group =
      "<g id=\"rotviz-text\" fill=\"#000\" fill-opacity=\"0\" font-family=\"DejaVu Sans\">\n";
  for (const SvgTextRun& run : runs) {
    char attributes[160];
    std::snprintf(attributes, sizeof attributes,
                  "x=\"%.3f\" y=\"%.3f\" font-size=\"%.3f\" textLength=\"%.3f\"", run.baseline.x(),
                  run.baseline.y(), run.sizePt, run.widthPt);
    group += std::string("<text ") + attributes + " lengthAdjust=\"spacingAndGlyphs\">" +
             xmlText(run.text) + "</text>\n";
  }
  group += "</g>\n";
  svg.insert(end, group);
}

}  // namespace rotviz::render
