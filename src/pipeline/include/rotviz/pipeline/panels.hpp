// The grid of a multi-panel figure, shared by `render` (a still) and `animate` (every frame):
// where each panel's figure and title go and where the figure's title goes, the backdrop that
// holds the titles, and pasting a panel's picture into it.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/scene/json_writer.hpp"

namespace rotviz {

// An error in drawing `part` of the scene given by --scene ("panels[2]", "title"; empty: the
// scene as a whole): "--scene: fig.json: panels[2]: …".
Error ofScenePart(const ResolvedScene& in, const std::string& part, Error error);

// The height of a title band over a figure or panel `cellHeight` pixels tall: a tenth of it,
// at least 12 pixels. The title's text is 0.6 of the band.
int titleBandHeight(int cellHeight);

// The title band over a still figure of one panel (0 where the scene has no title), the same
// for every backend; an error where the image leaves under it less than 32 rows for the figure.
Result<int> stillTitleBand(const ResolvedScene& in);

struct PanelGrid {
  int width = 0;  // the whole image
  int height = 0;
  int columns = 1;
  int rows = 1;
  double spacing = 0.0;  // between the cells and around them
  int cellW = 0;         // a panel's cell: its title band over its figure
  int cellH = 0;
  int titleH = 0;  // a panel's title band (0 when no panel has a title)
  int headH = 0;   // the figure's title band above the grid (0: no title)
  int headY = 0;

  // The top left corner of panel i's cell.
  [[nodiscard]] Eigen::Vector2i cell(int i) const;
  // Where panel i's figure goes: [x, y, w, h].
  [[nodiscard]] Eigen::Vector4i figureBox(int i) const;
};

// The grid of in.scene's panels in the image's size; an error when the cells would be smaller
// than 32x32 pixels.
Result<PanelGrid> panelGrid(const ResolvedScene& in);

// Every panel as resolved (ResolvedScene::panels), sized to its figure box.
Result<std::vector<ResolvedScene>> resolvePanels(const ResolvedScene& in, const PanelGrid& grid);

// The figure's title and each panel's: text, band, size and colour, and where it comes from
// in the scene (for messages).
struct GridTitle {
  render::VectorTitle title;
  std::string where;  // "title", "panels[2]: title"
};
std::vector<GridTitle> gridTitles(const ResolvedScene& in, const PanelGrid& grid,
                                  const std::vector<ResolvedScene>& panels);

// The whole image before the panels' figures go in: the background, the figure's title and
// each panel's title (in its theme's colour).
Result<image::Image> panelBackdrop(const ResolvedScene& in, const PanelGrid& grid,
                                   const std::vector<ResolvedScene>& panels,
                                   render::Renderer& renderer);

// The grid and its panels resolved and sized, GL-free: what the PNG's preparePanels and the
// vector pages both start from.
struct PanelLayout {
  PanelGrid grid;
  std::vector<ResolvedScene> panels;
};
Result<PanelLayout> layoutPanels(const ResolvedScene& in);

// What a multi-panel figure is drawn from: its grid, its panels resolved and sized, and the
// backdrop with the titles.
struct PanelFigure {
  PanelGrid grid;
  std::vector<ResolvedScene> panels;
  image::Image backdrop;
};
Result<PanelFigure> preparePanels(const ResolvedScene& in, render::Renderer& renderer);

// Copies `part` into `out` with its top left corner at (x0, y0); it must fit.
void paste(image::Image& out, const image::Image& part, int x0, int y0);

// Anchors moved by (dx, dy) pixels: a panel's anchors in the whole image's pixels.
std::map<std::string, render::Anchor> movedAnchors(std::map<std::string, render::Anchor> anchors,
                                                   int dx, int dy);

// The grid's part of a manifest: "title" and "title_box" when the figure has a title.
void writeGridTitle(JsonWriter& json, const ResolvedScene& in, const PanelGrid& grid,
                    const Eigen::Vector2i& offset = Eigen::Vector2i::Zero());

}  // namespace rotviz
