// rotviz::render::renderVectorPage — figures (camera, options) → a PDF or SVG page, through
// Cairo, with no GL context. Each figure is framed and its labels placed exactly as
// Renderer::render frames and places them in an image of options.width × options.height
// pixels; the page is its pixels at a dpi (kDefaultDpi when it is 0). Every surface is drawn as
// flat-shaded polygons, lit as the PNG is, with exact hiding (a BSP tree orders them and splits
// them where they cross); outlines are strokes cut where bodies cover them; the parts of vectors
// hidden by bodies show faintly over them as in the PNG; labels are text in the embedded DejaVu
// fonts, so that a PDF viewer can search and copy them.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/layout.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::render {

enum class VectorFormat { Pdf, Svg };

// The format a file name asks for (.pdf, .svg, any case); nullopt for another.
std::optional<VectorFormat> vectorFormatOf(const std::string& path);

// A body of more triangles than this is drawn in a raster layer (VectorPanel::raster): as
// polygons it would take minutes and tens of megabytes. The wedge and the figure's own parts
// (vectors, arcs, discs, points, labels) are always vectors.
inline constexpr std::size_t kMaxVectorMeshTriangles = 20'000;
// Whether the figure has such a body.
bool needsRasterLayer(const Figure& figure);
// What the GL renderer draws as the raster layer of such a figure (VectorPanel::raster): the
// figure without its labels, and without its translucent parts other than those bodies (the
// wedge before, the mirror plane), which the page draws as vectors over it, but where a
// translucent detailed body could show them through it: then they stay in the layer.
Figure rasterLayerFigure(const Figure& figure);
// Whether a figure's translucent parts are vectors over its raster layer (no detailed body of
// it is translucent), as rasterLayerFigure leaves them out.
bool translucentPartsAreVectors(const Figure& figure);

// A page of several figures (a scene's panels) and lines of text (titles).
struct VectorPanel {
  Figure figure;
  RenderOptions options;                             // its size is its box's
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // its box's top left corner, in pixels
  bool labels = true;  // false: placed as usual (the anchors say where) but not drawn
  // The camera as a sequence's plan framed it (an animation's frame, framed to fit every frame,
  // as its PNG is); without it the figure is framed on its own.
  std::optional<Framing> framing{};
  // For a figure that needsRasterLayer: the GL renderer's picture of rasterLayerFigure(figure)
  // on transparent, of options' size and the whole figure's framing. It is painted under the vector
  // parts, which are drawn over it where no raster body covers them; the bodies come from it alone.
  std::shared_ptr<const image::Image> raster{};
};

struct VectorTitle {
  std::string text;  // label markup, centred in the box (smaller when it does not fit)
  Eigen::Vector4i box;
  double fontPx = 0.0;
  Color color;
  bool drawn = true;  // false: laid out, its place kept in the crop, but left to LaTeX
};
struct VectorFigure {
  Eigen::Matrix4d view;
  Eigen::Matrix4d projection;
  std::map<std::string, Anchor> anchors;  // in the panel's own pixels
};
struct VectorPage {
  std::string bytes;
  std::vector<VectorFigure> figures;  // one for each panel
  std::size_t polygons = 0;           // drawn, after hiding split them
  double widthPt = 0.0;               // the page's width in PostScript points
  // The page in the pixels of the whole figure (x, y, w, h): all of it, or the crop; and what
  // it draws (with the margin, less what a narrowed crop took off it), which the crop is wider
  // than when it was asked to be.
  Eigen::Vector4d cropPx = Eigen::Vector4d::Zero();
  Eigen::Vector4d contentPx = Eigen::Vector4d::Zero();
};
// The size in pixels of the figure that a cropped page is made, side by side: a side not given
// is what the page draws with its margin.
struct CropSize {
  std::optional<int> width;
  std::optional<int> height;
};

// What a page is: its size, format, metadata and crop.
struct VectorPageOptions {
  int width = 0;  // of the whole figure, in pixels
  int height = 0;
  double dpi = 0.0;  // the page's size: width / dpi inches (kDefaultDpi when 0)
  Color background{1.0f, 1.0f, 1.0f, 1.0f};
  VectorFormat format = VectorFormat::Pdf;
  std::string title;  // into the PDF's metadata (not SVG's: Cairo writes none there)
  // The PDF's creation date, in seconds since 1970 (UTC), for a file that is the same at every
  // run (reproducible-builds.org's SOURCE_DATE_EPOCH, which the CLI passes); none: the time it
  // is written, as Cairo sets it.
  std::optional<long long> creationTime;
  // With a margin, the page is cropped to what is drawn (and the places of the labels, drawn or
  // not) with that margin round it (big points), in whole pixels of the figure, within the
  // figure; and made `cropSize` wide and high where it gives a side, widened about its centre
  // when narrower or narrowed by its margin when wider (page_crop.hpp).
  std::optional<double> cropMarginPt;
  CropSize cropSize;
  // The page is laid out, drawn and cropped but not written (no bytes), for what the rest says;
  // writing it takes most of the time.
  bool measureOnly = false;
  // A page of a whole figure width × height pixels, at the options' pixels per inch and on
  // their background.
  static VectorPageOptions of(int width, int height, const RenderOptions& options,
                              VectorFormat format) {
    VectorPageOptions page;
    page.width = width;
    page.height = height;
    page.dpi = options.dpi;
    page.background = options.background;
    page.format = format;
    return page;
  }
};

Result<VectorPage> renderVectorPage(const VectorPageOptions& page,
                                    const std::vector<VectorPanel>& panels,
                                    const std::vector<VectorTitle>& titles);

}  // namespace rotviz::render
