#include "render_command.hpp"

#include <chrono>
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

int runRender(const RenderFlags& flags) {
  Result<FigureFlags::Resolved> resolved = flags.figure.resolve();
  if (!resolved) {
    return fail(resolved.error().message);
  }
  const FigureFlags::Resolved& in = *resolved;
  if (flags.figure.printScene) {
    std::cout << resolvedSceneJson(in, in.scene ? in.scene->animation : SceneFile::Animation{});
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
  const Figure figure = sceneFigure(in);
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
  Result<render::RenderedImage> rendered = (*renderer)->render(figure, in.render);
  if (!rendered) {
    return fail(rendered.error().message);
  }
  stage("render");
  render::RenderedImage result = std::move(rendered).value();
  result.image.text = stackFingerprint(**context, in);
  if (const image::Status status = image::writePng(result.image, flags.output, in.compression);
      !status) {
    return fail("-o: " + status.error);
  }
  stage("png");
  if (!in.manifest.empty()) {
    const std::string json = manifestJson(result, flags.output);
    if (const image::Status status =
            image::writeFileAtomically(in.manifest, json.data(), json.size());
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
