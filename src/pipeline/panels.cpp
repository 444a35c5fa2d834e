#include "rotviz/pipeline/panels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

namespace rotviz {

int titleBandHeight(int cellHeight) {
  return std::max(12, static_cast<int>(std::lround(0.1 * cellHeight)));
}

Result<int> stillTitleBand(const ResolvedScene& in) {
  if (!in.scene || in.scene->title.empty()) {
    return 0;
  }
  const int height = in.render.height;
  const int band = titleBandHeight(height);
  if (height - band < 32) {
    return withContext("--size",
                       Error{std::to_string(in.render.width) + "x" + std::to_string(height) +
                             " leaves no room for the figure under its title (it needs at least " +
                             std::to_string(band + 32) + " rows)"});
  }
  return band;
}

Eigen::Vector2i PanelGrid::cell(int i) const {
  const int column = i % columns;
  const int row = i / columns;  // whole rows above
  const int x = static_cast<int>(spacing + column * (cellW + spacing));
  const int y = headH + static_cast<int>(spacing + row * (cellH + spacing));
  return {x, y};
}

Eigen::Vector4i PanelGrid::figureBox(int i) const {
  const Eigen::Vector2i corner = cell(i);
  return {corner.x(), corner.y() + titleH, cellW, cellH - titleH};
}

Result<PanelGrid> panelGrid(const ResolvedScene& in) {
  const SceneFile& scene = *in.scene;
  const int count = static_cast<int>(scene.panels.size());
  PanelGrid grid;
  grid.width = in.render.width;
  grid.height = in.render.height;
  grid.columns = scene.columns > 0 ? std::min(scene.columns, count) : count;
  grid.rows = (count + grid.columns - 1) / grid.columns;
  grid.spacing = scene.spacingPx;
  const bool titled = std::any_of(scene.panels.begin(), scene.panels.end(),
                                  [](const SceneFile& p) { return !p.title.empty(); });
  // Panel titles take a tenth of their cell; the figure's title, above the grid, a band a third
  // taller than they are (7% of the height when the panels have none).
  const auto cellHeight = [&](int head) {
    return static_cast<int>((grid.height - head - (grid.rows + 1) * grid.spacing) / grid.rows);
  };
  const auto panelTitleHeight = [&](int cell) { return titled ? titleBandHeight(cell) : 0; };
  if (!scene.title.empty()) {
    grid.headH = std::max(
        16, static_cast<int>(std::lround(titled ? 4.0 / 3.0 * panelTitleHeight(cellHeight(0))
                                                : 0.07 * grid.height)));
    grid.headY = static_cast<int>(std::lround(0.5 * grid.spacing));
  }
  grid.cellW = static_cast<int>((grid.width - (grid.columns + 1) * grid.spacing) / grid.columns);
  grid.cellH = cellHeight(grid.headH);
  if (grid.cellW < 32 || grid.cellH < 32) {
    return withContext(
        "--scene",
        Error{scene.name + ": " + std::to_string(count) + " panels in " +
              std::to_string(grid.columns) + " columns do not fit " + std::to_string(grid.width) +
              "x" + std::to_string(grid.height) + " (each needs at least 32x32 pixels)"});
  }
  grid.titleH = panelTitleHeight(grid.cellH);
  return grid;
}

Result<std::vector<ResolvedScene>> resolvePanels(const ResolvedScene& in, const PanelGrid& grid) {
  std::vector<ResolvedScene> panels;
  for (std::size_t i = 0; i < in.scene->panels.size(); ++i) {
    ResolvedScene p = in.panels[i];
    const Eigen::Vector4i box = grid.figureBox(static_cast<int>(i));
    p.render.width = box[2];
    p.render.height = box[3];
    panels.push_back(std::move(p));
  }
  return panels;
}

Result<PanelLayout> layoutPanels(const ResolvedScene& in) {
  ROTVIZ_TRY_ASSIGN(PanelGrid grid, panelGrid(in));
  Result<std::vector<ResolvedScene>> panels = resolvePanels(in, grid);
  if (!panels) {
    return panels.error();
  }
  return PanelLayout{grid, std::move(panels).value()};
}

Result<PanelFigure> preparePanels(const ResolvedScene& in, render::Renderer& renderer) {
  Result<PanelLayout> layout = layoutPanels(in);
  if (!layout) {
    return layout.error();
  }
  Result<image::Image> backdrop = panelBackdrop(in, layout->grid, layout->panels, renderer);
  if (!backdrop) {
    return backdrop.error();
  }
  PanelLayout laid = std::move(layout).value();
  return PanelFigure{laid.grid, std::move(laid.panels), std::move(backdrop).value()};
}

void paste(image::Image& out, const image::Image& part, int x0, int y0) {
  for (int y = 0; y < part.height; ++y) {
    std::memcpy(out.pixel(x0, y0 + y), part.pixel(0, y), static_cast<std::size_t>(part.width) * 4);
  }
}

std::vector<GridTitle> gridTitles(const ResolvedScene& in, const PanelGrid& grid,
                                  const std::vector<ResolvedScene>& panels) {
  const SceneFile& scene = *in.scene;
  std::vector<GridTitle> titles;
  if (grid.headH > 0) {
    titles.push_back({{scene.title, Eigen::Vector4i(0, grid.headY, grid.width, grid.headH),
                       0.6 * grid.headH, paletteFor(in.figure.theme).arc},
                      "title"});
  }
  // The panels' titles at one size: the least at which each fits its cell (a long one was drawn
  // smaller than its neighbours, 12.5 pt beside 15.5 pt).
  double fontPx = 0.6 * grid.titleH;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (const std::string& text = scene.panels[i].title; !text.empty()) {
      fontPx = std::min(fontPx, render::fittedTitlePx(text, grid.cellW, 0.6 * grid.titleH));
    }
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const std::string& text = scene.panels[i].title;
    if (text.empty()) {
      continue;
    }
    const Eigen::Vector2i corner = grid.cell(static_cast<int>(i));
    titles.push_back({{text, Eigen::Vector4i(corner.x(), corner.y(), grid.cellW, grid.titleH),
                       fontPx, paletteFor(panels[i].figure.theme).arc},
                      "panels[" + std::to_string(i) + "]: title"});
  }
  return titles;
}

Error ofScenePart(const ResolvedScene& in, const std::string& part, Error error) {
  if (!part.empty()) {
    error = withContext(part, std::move(error));
  }
  return withContext("--scene", withContext(in.scene->name, std::move(error)));
}

Result<image::Image> panelBackdrop(const ResolvedScene& in, const PanelGrid& grid,
                                   const std::vector<ResolvedScene>& panels,
                                   render::Renderer& renderer) {
  image::Image out(grid.width, grid.height);
  const Color& bg = in.render.background;
  const float channels[4] = {bg.r, bg.g, bg.b, bg.a};
  for (std::size_t k = 0; k < out.rgba.size(); k += 4) {
    for (int c = 0; c < 4; ++c) {
      out.rgba[k + c] = static_cast<std::uint8_t>(std::lround(channels[c] * 255.0f));
    }
  }
  for (const GridTitle& t : gridTitles(in, grid, panels)) {
    Result<image::Image> drawn =
        renderer.renderText(t.title.text, t.title.box[2], t.title.box[3], t.title.fontPx,
                            t.title.color, in.render.background);
    if (!drawn) {
      return ofScenePart(in, t.where, drawn.error());
    }
    paste(out, *drawn, t.title.box[0], t.title.box[1]);
  }
  return out;
}

std::map<std::string, render::Anchor> movedAnchors(std::map<std::string, render::Anchor> anchors,
                                                   int dx, int dy) {
  for (auto& [name, anchor] : anchors) {
    anchor.pixel += Eigen::Vector2d(dx, dy);
    for (std::optional<Eigen::Vector4d>* box : {&anchor.textBox, &anchor.headBox}) {
      if (*box) {
        (**box)[0] += dx;
        (**box)[1] += dy;
      }
    }
  }
  return anchors;
}

void writeGridTitle(JsonWriter& json, const ResolvedScene& in, const PanelGrid& grid,
                    const Eigen::Vector2i& offset) {
  if (grid.headH > 0) {
    json.key("title").string(in.scene->title);
    json.key("title_box")
        .vector(Eigen::Vector4d(offset.x(), grid.headY + offset.y(), grid.width, grid.headH));
  }
}

}  // namespace rotviz
