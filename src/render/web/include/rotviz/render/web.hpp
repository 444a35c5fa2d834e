// rotviz::render's web backend — a figure for the web, with no GL context and no Cairo:
// - an HTML page (writeHtmlPage): one file that needs no network, with the figure's geometry
//   from the same draw list as the PNG and the PDF, a viewer on three.js that draws it with the
//   PNG's passes and lighting, the labels typeset by KaTeX from their TeX forms where the layout
//   places them, and the motion of `rotviz animate` on a slider;
// - a glTF 2.0 binary (writeGlb): the same geometry as named nodes with their materials, and
//   the anchors and labels as the nodes' extras.
// docs/documents.md says how to use either.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/render/layout.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

enum class WebFormat { Html, Glb };

// The format a file name asks for (.html, .htm, .glb, any case); nullopt for another.
std::optional<WebFormat> webFormatOf(const std::string& path);

// The motion on an HTML page's slider: the figures of frames t = k/(n−1), k = 0 … n−1, all
// drawn in one camera fitted to them (as `rotviz animate` fits its sequence), and the t of each
// frame the play button shows, at `fps` frames a second.
inline constexpr int kWebMotionFrames = 61;
struct WebMotion {
  std::vector<Figure> frames;
  std::vector<double> played;
  double fps = 30.0;
};

struct WebTitle {
  std::string text;  // label markup
  int bandPx = 0;    // the band over the figure that it is centred in
  double fontPx = 0.0;
  Color color;
};

struct WebPage {
  Figure still;           // what the page opens on: the PNG's figure, in the PNG's camera
  RenderOptions options;  // its size, camera, background, font
  std::optional<WebMotion> motion{};
  std::optional<WebTitle> title{};
  std::string name{};  // the page's <title>: the file's name
};

// The page as one HTML file: three.js, KaTeX and the label fonts inside it, gzip-compressed.
Result<std::string> writeHtmlPage(const WebPage& page);

// The page's data alone (the JSON the viewer reads), for tests that check it against the draw
// list.
Result<std::string> webPageData(const WebPage& page);

// The still figure as a glTF 2.0 binary: a node for each part (v_i, v_f, the axis, the arc, the
// bodies before and after, …) with its material (alpha blended where translucent), in the
// figure's world coordinates (z up, as rotviz draws; the root node turns them to glTF's y up).
Result<std::string> writeGlb(const Figure& figure, const RenderOptions& options);

}  // namespace rotviz::render
