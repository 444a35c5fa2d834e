#include "render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>

#include "figure_flags.hpp"
#include "json_writer.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::cli {
namespace {

struct RenderFlags {
  FigureFlags figure;
  std::string output = "rotviz.png";
};

std::string manifestJson(const render::RenderedImage& rendered, const std::string& file) {
  JsonWriter json;
  json.beginObject();
  json.key("file").string(file);
  json.key("width").integer(rendered.image.width);
  json.key("height").integer(rendered.image.height);
  json.key("view").matrixRows(rendered.view);
  json.key("projection").matrixRows(rendered.projection);
  json.key("anchors");
  writeAnchors(json, rendered.anchors);
  json.endObject();
  return json.str() + "\n";
}

// A scene with panels: each panel rendered into its cell of the grid (its own rotation, objects,
// camera and title; the image and style are the figure's), the cells evenly spaced, under the
// scene's title when it has one.
Result<image::Image> renderPanels(const FigureFlags::Resolved& in, render::Renderer& renderer,
                                  std::string* manifest, const std::string& file) {
  const SceneFile& scene = *in.scene;
  const int count = static_cast<int>(scene.panels.size());
  const int columns = scene.columns > 0 ? std::min(scene.columns, count) : count;
  const int rows = (count + columns - 1) / columns;
  const int width = in.render.width;
  const int height = in.render.height;
  const double spacing = scene.spacingPx;
  const bool titled = std::any_of(scene.panels.begin(), scene.panels.end(),
                                  [](const SceneFile& p) { return !p.title.empty(); });
  // Panel titles take a tenth of their cell; the figure's title, above the grid, a band a third
  // taller than they are (7% of the height when the panels have none).
  const auto cellHeight = [&](int head) {
    return static_cast<int>((height - head - (rows + 1) * spacing) / rows);
  };
  const auto panelTitleHeight = [&](int cell) { return titled ? titleBandHeight(cell) : 0; };
  const int headH =
      scene.title.empty()
          ? 0
          : std::max(16,
                     static_cast<int>(std::lround(
                         titled ? 4.0 / 3.0 * panelTitleHeight(cellHeight(0)) : 0.07 * height)));
  const int cellW = static_cast<int>((width - (columns + 1) * spacing) / columns);
  const int cellH = cellHeight(headH);
  if (cellW < 32 || cellH < 32) {
    return Error{"--scene: " + scene.name + ": " + std::to_string(count) + " panels in " +
                 std::to_string(columns) + " columns do not fit " + std::to_string(width) + "x" +
                 std::to_string(height) + " (each needs at least 32x32 pixels)"};
  }
  const int titleH = panelTitleHeight(cellH);
  image::Image out(width, height);
  const Color& bg = in.render.background;
  for (std::size_t k = 0; k < out.rgba.size(); k += 4) {
    const float channels[4] = {bg.r, bg.g, bg.b, bg.a};
    for (int c = 0; c < 4; ++c) {
      out.rgba[k + c] = static_cast<std::uint8_t>(std::lround(channels[c] * 255.0f));
    }
  }
  const auto paste = [&](const image::Image& part, int x0, int y0) {
    for (int y = 0; y < part.height; ++y) {
      std::memcpy(out.pixel(x0, y0 + y), part.pixel(0, y),
                  static_cast<std::size_t>(part.width) * 4);
    }
  };
  JsonWriter json;
  json.beginObject();
  json.key("file").string(file);
  json.key("width").integer(width);
  json.key("height").integer(height);
  if (headH > 0) {
    const int headY = static_cast<int>(std::lround(0.5 * spacing));
    Result<image::Image> head =
        renderer.renderText(scene.title, width, headH, 0.6 * headH, paletteFor(in.figure.theme).arc,
                            in.render.background);
    if (!head) {
      return Error{"--scene: " + scene.name + ": title: " + head.error().message};
    }
    paste(*head, 0, headY);
    json.key("title").string(scene.title);
    json.key("title_box").vector(Eigen::Vector4d(0, headY, width, headH));
  }
  json.key("panels").beginArray();
  for (int i = 0; i < count; ++i) {
    const SceneFile& panel = scene.panels[static_cast<std::size_t>(i)];
    const std::string where = "--scene: " + scene.name + ": panels[" + std::to_string(i) + "]: ";
    Result<FigureFlags::Resolved> resolved = resolvePanel(in, static_cast<std::size_t>(i));
    if (!resolved) {
      return resolved.error();
    }
    FigureFlags::Resolved p = std::move(resolved).value();
    p.render.width = cellW;
    p.render.height = cellH - titleH;
    Result<render::RenderedImage> rendered = renderer.render(sceneFigure(p), p.render);
    if (!rendered) {
      return Error{where + rendered.error().message};
    }
    const int x0 = static_cast<int>(spacing + (i % columns) * (cellW + spacing));
    const int row = i / columns;
    const int y0 = headH + static_cast<int>(spacing + row * (cellH + spacing));
    paste(rendered->image, x0, y0 + titleH);
    if (!panel.title.empty()) {
      Result<image::Image> title =
          renderer.renderText(panel.title, cellW, titleH, 0.6 * titleH,
                              paletteFor(p.figure.theme).arc, in.render.background);
      if (!title) {
        return Error{where + "title: " + title.error().message};
      }
      paste(*title, x0, y0);
    }
    json.beginObject();
    json.key("index").integer(i);
    json.key("title").string(panel.title);
    json.key("box").vector(Eigen::Vector4d(x0, y0 + titleH, cellW, cellH - titleH));
    json.key("view").matrixRows(rendered->view);
    json.key("projection").matrixRows(rendered->projection);
    // Pixels in the whole figure's grid.
    std::map<std::string, render::Anchor> anchors = rendered->anchors;
    for (auto& [name, anchor] : anchors) {
      anchor.pixel += Eigen::Vector2d(x0, y0 + titleH);
      if (anchor.textBox) {
        (*anchor.textBox)[0] += x0;
        (*anchor.textBox)[1] += y0 + titleH;
      }
    }
    json.key("anchors");
    writeAnchors(json, anchors);
    json.endObject();
  }
  json.endArray();
  json.endObject();
  *manifest = json.str() + "\n";
  return out;
}

int runRender(const RenderFlags& flags) {
  Result<FigureFlags::Resolved> resolved = flags.figure.resolve();
  if (!resolved) {
    return fail(resolved.error().message);
  }
  const FigureFlags::Resolved& in = *resolved;
  if (flags.figure.printScene) {
    Result<std::string> printed =
        resolvedSceneJson(in, in.scene ? in.scene->animation : SceneFile::Animation{});
    if (!printed) {
      return fail(printed.error().message);
    }
    std::cout << *printed;
    return 0;
  }
  if (Result<bool> ok = checkOutputFolder("-o", flags.output); !ok) {
    return fail(ok.error().message);
  }

  const auto start = std::chrono::steady_clock::now();
  auto lap = start;
  std::string timings;
  const auto stage = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    timings +=
        std::string(timings.empty() ? "" : ", ") + name + " " +
        std::to_string(std::chrono::duration<double, std::milli>(now - lap).count()).substr(0, 5) +
        " ms";
    lap = now;
  };
  Result<std::unique_ptr<render::GlContext>> context = render::createContext();
  stage("context");
  if (!context) {
    return fail(context.error().message);
  }
  if (flags.figure.verbose) {
    std::cerr << "rotviz: " << (*context)->backend() << ": GL_RENDERER " << (*context)->renderer()
              << ", GL_VERSION " << (*context)->version() << ", max samples "
              << (*context)->maxSamples() << ", max size " << (*context)->maxImageSize() << "\n";
  }
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(**context);
  if (!renderer) {
    return fail(renderer.error().message);
  }
  stage("shaders");
  std::string manifest;
  Result<image::Image> image = renderScene(in, **renderer, **context, flags.output, &manifest);
  if (!image) {
    return fail(image.error().message);
  }
  stage("render");
  if (const image::Status status = image::writePng(*image, flags.output, in.compression); !status) {
    return fail("-o: " + status.error);
  }
  stage("png");
  if (!in.manifest.empty()) {
    if (const image::Status status =
            image::writeFileAtomically(in.manifest, manifest.data(), manifest.size());
        !status) {
      return fail("--manifest: " + status.error);
    }
  }
  if (flags.figure.verbose) {
    std::cerr << "rotviz: wrote " << flags.output << " (" << in.render.width << "x"
              << in.render.height << "): " << timings << "\n";
  }
  return 0;
}

}  // namespace

int titleBandHeight(int cellHeight) {
  return std::max(12, static_cast<int>(std::lround(0.1 * cellHeight)));
}

Result<image::Image> renderScene(const FigureFlags::Resolved& in, render::Renderer& renderer,
                                 const render::GlContext& context, const std::string& file,
                                 std::string* manifest) {
  if (in.scene && in.scene->panels.empty() && !in.scene->title.empty()) {
    // A titled figure is a figure of one panel, filling the image.
    FigureFlags::Resolved single = in;
    SceneFile& scene = *single.scene;
    SceneFile panel = scene;
    panel.title = scene.title;
    scene.title.clear();  // drawn as the panel's
    scene.panels = {panel};
    scene.columns = 1;
    scene.spacingPx = 0.0;
    return renderScene(single, renderer, context, file, manifest);
  }
  if (in.scene && !in.scene->panels.empty()) {
    Result<image::Image> panels = renderPanels(in, renderer, manifest, file);
    if (!panels) {
      return panels.error();
    }
    image::Image composed = std::move(panels).value();
    composed.text = stackFingerprint(context, in, "panels");
    return composed;
  }
  Result<render::RenderedImage> rendered = renderer.render(sceneFigure(in), in.render);
  if (!rendered) {
    return rendered.error();
  }
  if (manifest != nullptr) {
    *manifest = manifestJson(*rendered, file);
  }
  render::RenderedImage result = std::move(rendered).value();
  result.image.text = stackFingerprint(context, in);
  return std::move(result.image);
}

std::function<int()> addRenderCommand(CLI::App& app) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* render = app.add_subcommand(
      "render",
      "Draw the figure of a rotation into a PNG (default: Tseng's v_i -> v_f example, "
      "to rotviz.png)");
  render->add_option("-o,--output", flags->output, "the PNG to write (default rotviz.png)")
      ->type_name("FILE.png");
  flags->figure.addTo(*render, "1600x1200");
  return [flags, render]() -> int {
    if (!render->parsed()) {
      return -1;
    }
    return runRender(*flags);
  };
}

}  // namespace rotviz::cli
