#include "render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "figure_flags.hpp"
#include "json_writer.hpp"
#include "panel_grid.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/figure.hpp"
#include "terminal.hpp"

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
Result<RenderedScene> renderPanels(const FigureFlags::Resolved& in, render::Renderer& renderer,
                                   const std::string& file) {
  Result<PanelFigure> prepared = preparePanels(in, renderer);
  if (!prepared) {
    return prepared.error();
  }
  const PanelGrid& grid = prepared->grid;
  const std::vector<FigureFlags::Resolved>& panels = prepared->panels;
  image::Image image = prepared->backdrop;
  int samples = std::numeric_limits<int>::max();
  JsonWriter json;
  json.beginObject();
  json.key("file").string(file);
  json.key("width").integer(grid.width);
  json.key("height").integer(grid.height);
  writeGridTitle(json, in, grid);
  json.key("panels").beginArray();
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const FigureFlags::Resolved& p = panels[i];
    Result<render::RenderedImage> rendered = renderer.render(sceneFigure(p), p.render);
    if (!rendered) {
      return Error{"--scene: " + in.scene->name + ": panels[" + std::to_string(i) +
                   "]: " + rendered.error().message};
    }
    const Eigen::Vector4i box = grid.figureBox(static_cast<int>(i));
    samples = std::min(samples, rendered->samples);
    paste(image, rendered->image, box[0], box[1]);
    json.beginObject();
    json.key("index").integer(static_cast<long long>(i));
    json.key("title").string(in.scene->panels[i].title);
    json.key("box").vector(box.cast<double>());
    json.key("view").matrixRows(rendered->view);
    json.key("projection").matrixRows(rendered->projection);
    json.key("anchors");
    writeAnchors(json, movedAnchors(rendered->anchors, box[0], box[1]));
    json.endObject();
  }
  json.endArray();
  json.endObject();
  return RenderedScene{std::move(image), json.str() + "\n", samples};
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
  if (Result<bool> ok = checkImageOutput("-o", flags.output); !ok) {
    return fail(ok.error().message);
  }
  for (const auto& [flag, other] :
       {std::pair<std::string, std::string>{"--scene", in.scene ? in.scene->name : ""},
        {"--mesh", in.figure.mesh ? in.figure.mesh->source : ""}}) {
    for (const auto& [outFlag, output] :
         {std::pair<std::string, std::string>{"-o", flags.output}, {"--manifest", in.manifest}}) {
      if (Result<bool> ok = checkNotSame(outFlag, output, flag, other); !ok) {
        return fail(ok.error().message);
      }
    }
  }
  if (Result<bool> ok = checkNotSame("--manifest", in.manifest, "-o", flags.output); !ok) {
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
    std::cerr << "rotviz: "
              << terminalSafe((*context)->backend() + ": GL_RENDERER " + (*context)->renderer() +
                              ", GL_VERSION " + (*context)->version())
              << ", max samples " << (*context)->maxSamples() << ", max size "
              << (*context)->maxImageSize() << "\n";
  }
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(**context);
  if (!renderer) {
    return fail(renderer.error().message);
  }
  stage("shaders");
  Result<RenderedScene> rendered = renderScene(in, **renderer, **context, flags.output);
  if (!rendered) {
    return fail(rendered.error().message);
  }
  stage("render");
  if (const std::string warning =
          samplesWarning(in.render.samples, rendered->samples, in.render.width, in.render.height);
      !warning.empty()) {
    std::cerr << warning << "\n";
  }
  // The PNG and the manifest: both or neither.
  const image::FileBytes manifest{in.manifest,
                                  reinterpret_cast<const std::uint8_t*>(rendered->manifest.data()),
                                  rendered->manifest.size()};
  if (const image::Status status = image::writePngAndFile(
          rendered->image, flags.output, in.compression, in.manifest.empty() ? nullptr : &manifest);
      !status) {
    const bool manifestFailed = !in.manifest.empty() && status.error.rfind(in.manifest, 0) == 0;
    return fail((manifestFailed ? "--manifest: " : "-o: ") + status.error +
                (in.manifest.empty() ? "" : " (neither file was written)"));
  }
  stage("png");
  if (flags.figure.verbose) {
    std::cerr << "rotviz: wrote " << terminalSafe(flags.output) << " (" << in.render.width << "x"
              << in.render.height << "): " << timings << "\n";
  }
  return 0;
}

}  // namespace

int titleBandHeight(int cellHeight) {
  return std::max(12, static_cast<int>(std::lround(0.1 * cellHeight)));
}

Result<RenderedScene> renderScene(const FigureFlags::Resolved& in, render::Renderer& renderer,
                                  const render::GlContext& context, const std::string& file) {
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
    return renderScene(single, renderer, context, file);
  }
  if (in.scene && !in.scene->panels.empty()) {
    Result<RenderedScene> panels = renderPanels(in, renderer, file);
    if (!panels) {
      return panels.error();
    }
    Result<std::string> inputs = inputsHash(in);
    if (!inputs) {
      return inputs.error();
    }
    RenderedScene composed = std::move(panels).value();
    composed.image.text = stackFingerprint(context, *inputs);
    return composed;
  }
  Result<std::string> inputs = inputsHash(in);
  if (!inputs) {
    return inputs.error();
  }
  Result<render::RenderedImage> rendered = renderer.render(sceneFigure(in), in.render);
  if (!rendered) {
    return rendered.error();
  }
  std::string manifest = manifestJson(*rendered, file);
  render::RenderedImage result = std::move(rendered).value();
  result.image.text = stackFingerprint(context, *inputs);
  return RenderedScene{std::move(result.image), std::move(manifest), result.samples};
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
