#include "rotviz/pipeline/render_scene.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "rotviz/core/version.hpp"
#include "rotviz/pipeline/latex.hpp"
#include "rotviz/pipeline/panels.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz {
namespace {

std::string manifestJson(const std::string& file, int width, int height,
                         const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection,
                         const std::map<std::string, render::Anchor>& anchors) {
  JsonWriter json;
  json.beginObject();
  json.key("file").string(file);
  json.key("width").integer(width);
  json.key("height").integer(height);
  json.key("view").matrixRows(view);
  json.key("projection").matrixRows(projection);
  json.key("anchors");
  writeAnchors(json, anchors);
  json.endObject();
  return json.str() + "\n";
}

// A projection for the pixels of the crop (x, y, w, h) of a W × H image: the same points at the
// same pixels less the crop's corner, by the manifest's pixel = ((ndc.x + 1)/2 · w,
// (1 − ndc.y)/2 · h).
Eigen::Matrix4d croppedProjection(const Eigen::Matrix4d& projection, int fullWidth, int fullHeight,
                                  const Eigen::Vector2i& corner, int width, int height) {
  if (width == fullWidth && height == fullHeight && corner.isZero()) {
    return projection;
  }
  Eigen::Matrix4d clip = Eigen::Matrix4d::Identity();
  clip(0, 0) = static_cast<double>(fullWidth) / width;
  clip(0, 3) = static_cast<double>(fullWidth - 2 * corner.x()) / width - 1.0;
  clip(1, 1) = static_cast<double>(fullHeight) / height;
  clip(1, 3) = 1.0 - static_cast<double>(fullHeight - 2 * corner.y()) / height;
  return clip * projection;
}

// A titled figure is a figure of one panel, filling the image.
ResolvedScene asOnePanel(const ResolvedScene& in) {
  ResolvedScene single = in;
  SceneFile& scene = *single.scene;
  SceneFile panel = scene;
  panel.title = scene.title;
  scene.title.clear();  // drawn as the panel's
  scene.panels = {panel};
  scene.columns = 1;
  scene.spacingPx = 0.0;
  // The panel is the figure itself, with what overrides it (as animate draws a titled scene).
  ResolvedScene figure = in;
  figure.scene = panel;
  single.panels = {std::move(figure)};
  return single;
}

// A panel's entry in the manifest's "panels".
void writePanel(JsonWriter& json, std::size_t index, const std::string& title,
                const Eigen::Vector4i& box, const Eigen::Matrix4d& view,
                const Eigen::Matrix4d& projection,
                const std::map<std::string, render::Anchor>& anchors) {
  json.beginObject();
  json.key("index").integer(static_cast<long long>(index));
  json.key("title").string(title);
  json.key("box").vector(box.cast<double>());
  json.key("view").matrixRows(view);
  json.key("projection").matrixRows(projection);
  json.key("anchors");
  writeAnchors(json, movedAnchors(anchors, box[0], box[1]));
  json.endObject();
}

// The figure with its labels laid out but not drawn (their TeX is drawn by the document).
Figure withoutDrawnLabels(Figure figure) {
  for (Label& label : figure.labels) {
    label.drawn = false;
  }
  return figure;
}

// A scene with panels: each panel rendered into its cell of the grid (its own rotation, objects,
// camera and title; the image and style are the figure's), the cells evenly spaced, under the
// scene's title when it has one.
Result<RenderedScene> renderPanels(const ResolvedScene& in, render::Renderer& renderer,
                                   const std::string& file, bool texLabels) {
  ROTVIZ_TRY_ASSIGN(PanelFigure prepared, preparePanels(in, renderer));
  const PanelGrid& grid = prepared.grid;
  const std::vector<ResolvedScene>& panels = prepared.panels;
  image::Image image = prepared.backdrop;
  int samples = std::numeric_limits<int>::max();
  JsonWriter json;
  json.beginObject();
  json.key("file").string(file);
  json.key("width").integer(grid.width);
  json.key("height").integer(grid.height);
  writeGridTitle(json, in, grid);
  json.key("panels").beginArray();
  std::vector<TexLabel> tex;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const ResolvedScene& p = panels[i];
    const Figure figure = sceneFigure(p);
    Result<render::RenderedImage> rendered =
        renderer.render(texLabels ? withoutDrawnLabels(figure) : figure, p.render);
    if (!rendered) {
      return ofScenePart(in, "panels[" + std::to_string(i) + "]", rendered.error());
    }
    const Eigen::Vector4i box = grid.figureBox(static_cast<int>(i));
    samples = std::min(samples, rendered->samples);
    paste(image, rendered->image, box[0], box[1]);
    writePanel(json, i, in.scene->panels[i].title, box, rendered->view, rendered->projection,
               rendered->anchors);
    if (texLabels) {
      addTexLabels(tex, figure, rendered->anchors, box.head<2>().cast<double>());
    }
  }
  json.endArray();
  json.endObject();
  return RenderedScene{std::move(image), json.str() + "\n", samples, std::move(tex)};
}

}  // namespace

namespace {

// How much wider than high a grid of panels (or a titled figure, as one) is for what it draws,
// GL-free: over the panels, the mean empty share of a figure's box across less that down (each
// share the mean of its two sides': a figure set off-centre by its labels would otherwise be
// made higher until it is as empty down as on its emptier side across); 1 when the panels do
// not fit. It falls as the grid gets higher: a
// panel's figure grows while its height bounds it, and its box gets higher once its width does.
double gridExcess(const ResolvedScene& in) {
  Result<PanelLayout> cells = layoutPanels(in);
  if (!cells || cells->panels.empty()) {
    return 1.0;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < cells->panels.size(); ++i) {
    const ResolvedScene& p = cells->panels[i];
    const Eigen::AlignedBox2d c = render::contentBox(sceneFigure(p), p.render);
    if (c.isEmpty()) {
      continue;
    }
    const double w = p.render.width;
    const double h = p.render.height;
    const double across = (c.min().x() + w - c.max().x()) / (2.0 * w);
    const double down = (c.min().y() + h - c.max().y()) / (2.0 * h);
    sum += across - down;
  }
  return sum / static_cast<double>(cells->panels.size());
}

// How wide (side 0) or high (side 1) what a page of `in` draws is, in its pixels, estimated
// without drawing: its figure's content box (render::contentBox), or the span of its panels'
// in their cells.
double estimatedContent(const ResolvedScene& in, int side) {
  if (!in.scene || in.scene->panels.empty()) {
    const Eigen::AlignedBox2d box = render::contentBox(sceneFigure(in), in.render);
    return box.isEmpty() ? 0.0 : box.sizes()[side];
  }
  Result<PanelLayout> cells = layoutPanels(in);
  if (!cells) {
    return 0.0;
  }
  Eigen::AlignedBox1d span;
  for (std::size_t i = 0; i < cells->panels.size(); ++i) {
    const ResolvedScene& p = cells->panels[i];
    const Eigen::AlignedBox2d c = render::contentBox(sceneFigure(p), p.render);
    if (!c.isEmpty()) {
      const double at = cells->grid.figureBox(static_cast<int>(i))[side];
      span.extend(Eigen::Matrix<double, 1, 1>(at + c.min()[side]))
          .extend(Eigen::Matrix<double, 1, 1>(at + c.max()[side]));
    }
  }
  return span.isEmpty() ? 0.0 : span.sizes()[0];
}

}  // namespace

int followedHeight(const ResolvedScene& in) {
  const int width = in.render.width;
  const double most =
      std::min<double>(kMaxImageSide, static_cast<double>(render::kMaxImagePixels) / width);
  if (in.scene && (!in.scene->panels.empty() || !in.scene->title.empty())) {
    // A grid: the height at which its panels are as empty across as down, found by halving.
    const ResolvedScene grid = in.scene->panels.empty() ? asOnePanel(in) : in;
    const auto excess = [&](int height) {
      ResolvedScene sized = grid;
      sized.render.height = height;
      return gridExcess(sized);
    };
    int low = std::max(16, width / 6);
    int high = static_cast<int>(std::min(most, 3.0 * width));
    if (excess(low) <= 0.0) {
      return low;
    }
    if (excess(high) >= 0.0) {
      return high;
    }
    while (high - low > 1) {
      const int middle = low + (high - low) / 2;
      (excess(middle) > 0.0 ? low : high) = middle;
    }
    return high;
  }
  const Figure figure = sceneFigure(in);
  render::RenderOptions options = in.render;
  // The content keeps its shape as the height changes (but for the labels, of a fixed size,
  // and the perspective), so a few steps find the height at which it fills both ways.
  for (int pass = 0; pass < 4; ++pass) {
    const Eigen::AlignedBox2d box = render::contentBox(figure, options);
    if (box.isEmpty() || box.sizes().x() <= 0.0) {
      break;
    }
    const int next = static_cast<int>(
        std::clamp(std::round(box.sizes().y() * width / box.sizes().x()), 16.0, most));
    if (next == options.height) {
      break;
    }
    options.height = next;
  }
  return options.height;
}

std::vector<std::string> crowdedLabelWarnings(const ResolvedScene& in) {
  if (in.scene && in.scene->panels.empty() && !in.scene->title.empty()) {
    return crowdedLabelWarnings(asOnePanel(in));
  }
  ResolvedScene sized = in;
  if (in.heightFollows && in.crop.value_or(true)) {
    sized.heightFollows = false;
    sized.render.height = followedHeight(in);
  }
  const auto share = [](const ResolvedScene& s) {
    return render::labelShare(sceneFigure(s), s.render);
  };
  const auto warning = [&](const std::string& where, const ResolvedScene& s, double covered) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "%sthe labels cover %.0f%% of the %s at %dx%d pixels and crowd it (a wider "
                  "--width%s or a smaller --font-size gives them room)",
                  where.c_str(), 100.0 * covered, where.empty() ? "figure" : "panel",
                  s.render.width, s.render.height, where.empty() ? "" : ", fewer panels a row");
    return std::string(text);
  };
  std::vector<std::string> out;
  if (!sized.scene || sized.scene->panels.empty()) {
    if (const double covered = share(sized); covered > kCrowdedLabelShare) {
      out.push_back(warning("", sized, covered));
    }
    return out;
  }
  Result<PanelLayout> cells = layoutPanels(sized);
  if (!cells) {
    return out;
  }
  for (std::size_t i = 0; i < cells->panels.size(); ++i) {
    if (const double covered = share(cells->panels[i]); covered > kCrowdedLabelShare) {
      out.push_back(warning("panels[" + std::to_string(i) + "]: ", cells->panels[i], covered));
    }
  }
  return out;
}

std::vector<std::string> figureWarnings(const ResolvedScene& in) {
  std::vector<std::string> warnings = sceneWarnings(in);
  if (in.physicalWidth) {
    for (std::string& crowded : crowdedLabelWarnings(in)) {
      warnings.push_back(std::move(crowded));
    }
  }
  return warnings;
}

Result<RenderedScene> renderScene(const ResolvedScene& in, render::Renderer& renderer,
                                  const render::GlContext& context, const std::string& file,
                                  bool texLabels) {
  if (in.heightFollows && in.crop.value_or(true)) {
    ResolvedScene fitted = in;
    fitted.heightFollows = false;
    fitted.render.height = followedHeight(in);
    return renderScene(fitted, renderer, context, file, texLabels);
  }
  if (in.scene && in.scene->panels.empty() && !in.scene->title.empty()) {
    return renderScene(asOnePanel(in), renderer, context, file, texLabels);
  }
  if (in.scene && !in.scene->panels.empty()) {
    Result<RenderedScene> panels = renderPanels(in, renderer, file, texLabels);
    if (!panels) {
      return panels.error();
    }
    ROTVIZ_TRY_ASSIGN(std::string inputs, inputsHash(in));
    RenderedScene composed = std::move(panels).value();
    composed.image.text = stackFingerprint(context, inputs);
    composed.image.dpi = in.render.dpi;
    return composed;
  }
  ROTVIZ_TRY_ASSIGN(std::string inputs, inputsHash(in));
  const Figure figure = sceneFigure(in);
  Result<render::RenderedImage> rendered =
      renderer.render(texLabels ? withoutDrawnLabels(figure) : figure, in.render);
  if (!rendered) {
    return rendered.error();
  }
  std::string manifest = manifestJson(file, rendered->image.width, rendered->image.height,
                                      rendered->view, rendered->projection, rendered->anchors);
  std::vector<TexLabel> tex;
  if (texLabels) {
    addTexLabels(tex, figure, rendered->anchors, Eigen::Vector2d::Zero());
  }
  render::RenderedImage result = std::move(rendered).value();
  result.image.text = stackFingerprint(context, inputs);
  result.image.dpi = in.render.dpi;
  return RenderedScene{std::move(result.image), std::move(manifest), result.samples,
                       std::move(tex)};
}

namespace {

// The raster layer of each panel with a body too detailed for polygons: the GL picture of it
// without its labels, on transparent, by `renderer`.
Result<void> addRasterLayers(std::vector<render::VectorPanel>& panels, render::Renderer* renderer) {
  for (render::VectorPanel& panel : panels) {
    if (!render::needsRasterLayer(panel.figure)) {
      continue;
    }
    if (renderer == nullptr) {
      return Error{"the raster layer of a body of more than " +
                   std::to_string(render::kMaxVectorMeshTriangles) +
                   " triangles needs a GL renderer"};
    }
    render::RenderOptions options = panel.options;
    options.background = Color{0.0f, 0.0f, 0.0f, 0.0f};
    // Framed as the whole figure is, though the layer leaves its translucent parts to the page.
    Figure whole = withoutDrawnLabels(panel.figure);
    Result<render::SequencePlan> plan = renderer->plan(
        1, [&](int) { return whole; }, [&](int) { return options.camera; }, options);
    if (!plan) {
      return plan.error();
    }
    render::RenderedImage drawn;
    ROTVIZ_TRY(renderer->renderFrame(*plan, 0, render::rasterLayerFigure(panel.figure), drawn));
    panel.raster = std::make_shared<const image::Image>(std::move(drawn.image));
  }
  return {};
}

// The page of renderSceneVector, cropped (unless in.crop is false) and made `cropWidth` wide;
// `measureOnly`: its crop and content alone, the page not written.
Result<RenderedVector> drawVectorPage(const ResolvedScene& in, const std::string& file,
                                      render::VectorFormat format, bool latex,
                                      const render::CropSize& cropSize, render::Renderer* renderer,
                                      bool measureOnly = false) {
  const std::string name =
      in.scene ? std::filesystem::path(in.scene->name).stem().string() : std::string("rotviz");
  const bool grid = in.scene && !in.scene->panels.empty();
  // What is drawn: the figure, or the panels in their grid under their titles.
  std::vector<render::VectorPanel> panels;
  std::vector<render::VectorTitle> titles;
  std::vector<Eigen::Vector4i> boxes;
  int width = in.render.width;
  int height = in.render.height;
  std::optional<PanelGrid> layout;
  if (grid) {
    ROTVIZ_TRY_ASSIGN(PanelLayout cells, layoutPanels(in));
    for (std::size_t i = 0; i < cells.panels.size(); ++i) {
      const ResolvedScene& p = cells.panels[i];
      boxes.push_back(cells.grid.figureBox(static_cast<int>(i)));
      panels.push_back({sceneFigure(p), p.render, boxes.back().head<2>().cast<double>(), !latex});
    }
    for (const GridTitle& t : gridTitles(in, cells.grid, cells.panels)) {
      titles.push_back(t.title);
      titles.back().drawn = !latex;  // with --latex, typeset by the document as the labels are
    }
    width = cells.grid.width;
    height = cells.grid.height;
    layout = cells.grid;
  } else {
    boxes.emplace_back(0, 0, width, height);
    panels.push_back({sceneFigure(in), in.render, Eigen::Vector2d::Zero(), !latex});
  }
  ROTVIZ_TRY(addRasterLayers(panels, renderer));
  render::VectorPageOptions pageOptions =
      render::VectorPageOptions::of(width, height, in.render, format);
  pageOptions.title = in.scene && !in.scene->title.empty() ? in.scene->title : name;
  pageOptions.creationTime = in.creationTime;
  if (in.crop.value_or(true)) {
    pageOptions.cropMarginPt = in.cropMarginPt;
  }
  pageOptions.cropSize = cropSize;
  pageOptions.measureOnly = measureOnly;
  Result<render::VectorPage> page = render::renderVectorPage(pageOptions, panels, titles);
  if (!page) {
    return grid ? ofScenePart(in, "", page.error()) : page.error();
  }
  render::VectorPage drawn = std::move(page).value();
  RenderedVector out;
  out.bytes = std::move(drawn.bytes);
  out.polygons = drawn.polygons;
  // The manifest and the labels in the page's own pixels: those of the crop, whole pixels of
  // the figure's.
  const Eigen::Vector2i shift(-static_cast<int>(std::lround(drawn.cropPx[0])),
                              -static_cast<int>(std::lround(drawn.cropPx[1])));
  const int fullWidth = width;
  const int fullHeight = height;
  width = static_cast<int>(std::lround(drawn.cropPx[2]));
  height = static_cast<int>(std::lround(drawn.cropPx[3]));
  for (Eigen::Vector4i& box : boxes) {
    box.head<2>() += shift;
  }
  out.crop = Eigen::Vector4i(-shift.x(), -shift.y(), width, height);
  out.content = drawn.contentPx.cast<int>();
  if (measureOnly) {
    return out;
  }
  if (!grid) {
    const render::VectorFigure& f = drawn.figures.front();
    out.manifest =
        manifestJson(file, width, height, f.view,
                     croppedProjection(f.projection, fullWidth, fullHeight, -shift, width, height),
                     movedAnchors(f.anchors, shift.x(), shift.y()));
  } else {
    JsonWriter json;
    json.beginObject();
    json.key("file").string(file);
    json.key("width").integer(width);
    json.key("height").integer(height);
    writeGridTitle(json, in, *layout, shift);
    json.key("panels").beginArray();
    for (std::size_t i = 0; i < drawn.figures.size(); ++i) {
      const render::VectorFigure& f = drawn.figures[i];
      writePanel(json, i, in.scene->panels[i].title, boxes[i], f.view, f.projection, f.anchors);
    }
    json.endArray();
    json.endObject();
    out.manifest = json.str() + "\n";
  }
  if (latex) {
    out.tex =
        pdfTexPicture(std::filesystem::path(file).filename().string(), width, height, drawn.widthPt,
                      pageTexLabels(panels, drawn.figures, titles, shift.cast<double>()));
  }
  return out;
}

}  // namespace

Result<RenderedVector> renderSceneVector(const ResolvedScene& in, const std::string& file,
                                         render::VectorFormat format, bool latex,
                                         render::Renderer* renderer) {
  if (in.scene && in.scene->panels.empty() && !in.scene->title.empty()) {
    return renderSceneVector(asOnePanel(in), file, format, latex, renderer);
  }
  // One context for every pass's raster layers, made when one is needed and none was given.
  std::optional<GlStack> own;
  if (renderer == nullptr) {
    const bool rastered =
        in.panels.empty()
            ? render::needsRasterLayer(sceneFigure(in))
            : std::any_of(in.panels.begin(), in.panels.end(), [](const ResolvedScene& p) {
                return render::needsRasterLayer(sceneFigure(p));
              });
    if (rastered) {
      Result<render::Backend> backend = chooseBackend("");
      Result<GlStack> made = backend ? createGlStack(*backend) : Result<GlStack>(backend.error());
      if (!made) {
        return Error{"the raster layer of a body of more than " +
                     std::to_string(render::kMaxVectorMeshTriangles) +
                     " triangles needs a GL context: " + made.error().message()};
      }
      own = std::move(made).value();
      renderer = own->renderer.get();
    }
  }
  if (!in.crop.value_or(true) || !in.physicalWidth) {
    return drawVectorPage(in, file, format, latex, {}, renderer);
  }
  // A cropped page keeps the width asked for (--width 3.3in), and the height when one is asked
  // for too (--height 2.5in): the figure is drawn larger, its labels at their size in points,
  // until what it draws is that wide (or that high, where the height is what it reaches first),
  // and the crop is made the exact size. The pages drawn to find it are measured, not written
  // (writing takes most of a page's time); the page is written once, at the size found. What a
  // page draws is whole pixels each side, so its size moves in steps of up to two as the figure
  // grows: it is aimed at one pixel less than wanted, and a page within two of it is widened.
  const Eigen::Vector2d wanted(in.render.width, in.render.height);
  const render::CropSize size{
      in.render.width, in.heightFollows ? std::nullopt : std::optional<int>(in.render.height)};
  // The side that governs: the width, or the height where the content reaches it first.
  const auto governing = [&](const RenderedVector& page) {
    return !in.heightFollows && page.content[3] * wanted.x() > page.content[2] * wanted.y() ? 1 : 0;
  };
  const auto fits = [&](const RenderedVector& page) {
    const int side = governing(page);
    return page.content[2 + side] <= wanted[side] && page.content[2 + side] >= wanted[side] - 2 &&
           page.content[3 - side] <= wanted[1 - side];
  };
  // A grid whose height follows it is made as high as its panels need at each width (the
  // labels, of a size in points, take less of a larger one): its titles stand over the panels,
  // so the crop cannot take away what a panel leaves empty above its figure (0.64 in at 6.9 in
  // for a grid kept at 4:3). A single figure keeps its share: the crop takes what it leaves.
  const bool followGrid = in.heightFollows && in.scene && !in.scene->panels.empty();
  const auto at = [&](double width) {
    ResolvedScene sized = in;
    sized.render.width = static_cast<int>(std::lround(width));
    sized.render.height =
        followGrid ? followedHeight(sized)
                   : static_cast<int>(std::lround(in.render.height * width / wanted.x()));
    return sized;
  };
  // What a page draws grows with the figure's width but for the labels: a proportional first
  // step, then secant steps on that straight line.
  const auto step = [&](double aim, double width, double content, double lastWidth,
                        double lastContent) {
    const double slope = lastWidth > 0.0 && width != lastWidth
                             ? (content - lastContent) / (width - lastWidth)
                             : content / width;
    return std::min(width + (aim - content) / std::max(slope, 0.05),
                    static_cast<double>(kMaxImageSide));
  };
  ResolvedScene larger = followGrid ? at(wanted.x()) : in;
  Result<RenderedVector> measured =
      drawVectorPage(larger, file, format, latex, size, renderer, true);
  double lastWidth = 0.0;
  double lastContent = 0.0;
  int lastSide = -1;
  for (int pass = 0; pass < 5 && measured && !fits(*measured); ++pass) {
    const int side = governing(*measured);
    const double aim = wanted[side] - 1.0;
    const double width = larger.render.width;
    const double content = measured->content[2 + side];
    double next = 0.0;
    if (side != lastSide) {
      // The first step on the estimate of what a page draws (estimatedContent, GL-free and
      // drawing nothing), corrected by what this page drew beyond it: the margin, the strokes'
      // widths, the arrowheads, the titles.
      const double beyond = content - estimatedContent(larger, side);
      double w = width;
      double c = content;
      double lw = 0.0;
      double lc = 0.0;
      for (int k = 0; k < 8 && std::abs(c - aim) > 0.25; ++k) {
        const double n = step(aim, w, c, lw, lc);
        lw = w;
        lc = c;
        w = n;
        c = estimatedContent(at(w), side) + beyond;
      }
      next = w;
    } else {
      next = step(aim, width, content, lastWidth, lastContent);
    }
    lastWidth = width;
    lastContent = content;
    lastSide = side;
    if (std::lround(next) == larger.render.width) {
      break;
    }
    larger = at(next);
    if (larger.render.width > kMaxImageSide || larger.render.height > kMaxImageSide) {
      break;
    }
    measured = drawVectorPage(larger, file, format, latex, size, renderer, true);
  }
  if (!measured) {
    return measured.error();
  }
  return drawVectorPage(larger, file, format, latex, size, renderer);
}

std::string samplesWarning(int asked, int drawn, int width, int height) {
  if (drawn >= asked) {
    return {};
  }
  return "rotviz: warning: --samples " + std::to_string(asked) + ": drawn with " +
         std::to_string(drawn) + " samples per pixel, the most this context gives at " +
         std::to_string(width) + "x" + std::to_string(height) +
         " (its multisampling, then supersampling within the " +
         std::to_string(render::kMaxImagePixels >> 20) + "-Mpixel limit)";
}

Result<render::Backend> chooseBackend(const std::string& flag) {
  return flag.empty() ? render::defaultBackend() : render::parseBackend(flag, "--backend");
}

std::string describeContext(const render::GlContext& context) {
  return context.description() + ": GL_RENDERER " + context.renderer() + ", GL_VERSION " +
         context.version() + ", max samples " + std::to_string(context.maxSamples()) +
         ", max size " + std::to_string(context.maxImageSize());
}

Result<GlStack> createGlStack(render::Backend backend) {
  Result<std::unique_ptr<render::GlContext>> context = render::createContext(backend);
  if (!context) {
    return context.error();
  }
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(**context);
  if (!renderer) {
    return renderer.error();
  }
  return GlStack{std::move(context).value(), std::move(renderer).value()};
}

std::vector<std::pair<std::string, std::string>> stackFingerprint(const render::GlContext& context,
                                                                  const std::string& inputs,
                                                                  const std::string& extra) {
  return {{"Software", kVersionName},
          {"rotviz-stack",
           context.description() + "; " + context.renderer() + "; " + context.version()},
          {"rotviz-inputs", extra.empty() ? inputs : fingerprintHash(inputs + extra)}};
}

void writeAnchors(JsonWriter& json, const std::map<std::string, render::Anchor>& anchors) {
  json.beginObject();
  for (const auto& [name, anchor] : anchors) {
    json.key(name).beginObject();
    json.key("world").vector(anchor.world);
    json.key("pixel").vector(anchor.pixel);
    json.key("visible").boolean(anchor.visible);
    if (anchor.headBox) {
      json.key("head_box").vector(*anchor.headBox);
    }
    if (anchor.textBox) {
      json.key("text_box").vector(*anchor.textBox);
      json.key("text").string(anchor.text);
      json.key("tex").string(anchor.tex);
      if (!anchor.drawn) {
        json.key("drawn").boolean(false);
      }
    }
    json.endObject();
  }
  json.endObject();
}

Result<RenderedScene> renderSceneFile(const std::string& path, const Overrides& overrides,
                                      GlStack& gl, MeshStore& meshes, const std::string& file,
                                      const SceneTrust& trust) {
  ROTVIZ_TRY_ASSIGN(SceneFile scene, loadSceneFile(path, trust));
  ROTVIZ_TRY_ASSIGN(ResolvedScene resolved, resolveScene(&scene, overrides, meshes));
  return renderScene(resolved, *gl.renderer, *gl.context, file);
}

}  // namespace rotviz
