#include "render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "figure_flags.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/latex.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/terminal.hpp"
#include "rotviz/pipeline/watch.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/scene/figure.hpp"

namespace rotviz::cli {
namespace {

struct RenderFlags {
  FigureFlags figure;
  std::string output = "rotviz.png";
  bool latex = false;   // --latex: the labels as LaTeX, in OUTPUT_tex
  std::string overlay;  // --overlay FILE.tikz: a PNG's labels as TeX in a TikZ picture
  bool watch = false;   // --watch: again whenever an input changes
};

// A PDF or SVG: drawn through Cairo, with no GL context.
int writeVector(const ResolvedScene& in, const RenderFlags& flags, render::VectorFormat format) {
  const auto start = std::chrono::steady_clock::now();
  Result<RenderedVector> drawn = renderSceneVector(in, flags.output, format, flags.latex);
  if (!drawn) {
    return fail(drawn.error().message);
  }
  for (const std::string& warning : sceneWarnings(in)) {
    std::cerr << "rotviz: warning: " << terminalSafe(warning) << "\n";
  }
  std::vector<image::FileBytes> files = {
      {flags.output, reinterpret_cast<const std::uint8_t*>(drawn->bytes.data()),
       drawn->bytes.size()}};
  const std::string tex = flags.output + "_tex";
  if (flags.latex) {
    files.push_back(
        {tex, reinterpret_cast<const std::uint8_t*>(drawn->tex.data()), drawn->tex.size()});
  }
  if (!in.manifest.empty()) {
    files.push_back({in.manifest, reinterpret_cast<const std::uint8_t*>(drawn->manifest.data()),
                     drawn->manifest.size()});
  }
  if (const image::Status status = image::writeFilesAtomically(files); !status) {
    const bool manifestFailed = !in.manifest.empty() && status.error.rfind(in.manifest, 0) == 0;
    return fail((manifestFailed ? "--manifest: " : "-o: ") + status.error +
                (files.size() == 1 ? "" : " (none of the files was written)"));
  }
  if (flags.figure.verbose) {
    std::cerr << "rotviz: wrote " << terminalSafe(flags.output) << " (" << drawn->bytes.size()
              << " bytes, " << drawn->polygons << " polygons and strokes): "
              << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count()
              << " ms\n";
  }
  return 0;
}

// `inputs`, when given, is set to the files the scene was made from once it is read.
int runRender(const RenderFlags& flags, std::vector<std::string>* inputs = nullptr) {
  MeshStore meshes;
  Result<ResolvedScene> resolved = flags.figure.resolve(meshes);
  if (!resolved) {
    return fail(resolved.error().message);
  }
  const ResolvedScene& in = *resolved;
  if (inputs != nullptr) {
    *inputs = sceneInputs(in);
  }
  if (flags.figure.printScene) {
    Result<std::string> printed =
        printScene(in, in.scene ? in.scene->animation : SceneFile::Animation{});
    if (!printed) {
      return fail(printed.error().message);
    }
    std::cout << *printed;
    return 0;
  }
  if (Result<bool> ok = checkFigureOutput("-o", flags.output); !ok) {
    return fail(ok.error().message);
  }
  if (flags.latex && render::vectorFormatOf(flags.output) != render::VectorFormat::Pdf) {
    return fail("--latex: writes the labels as LaTeX beside a PDF: -o must name a .pdf file, not " +
                flags.output);
  }
  if (const std::string crop = flags.figure.cropFlag(); !crop.empty() &&
                                                        !render::vectorFormatOf(flags.output) &&
                                                        (crop == "--margin" || !in.heightFollows)) {
    return fail(crop + ": crops a PDF or SVG page; a PNG keeps its --size, or with --width and " +
                "no --height is as high as its figure (-o names " + flags.output + ")");
  }
  if (!flags.overlay.empty()) {
    if (render::vectorFormatOf(flags.output)) {
      return fail("--overlay: puts TeX labels over a PNG: -o names " + flags.output +
                  " (for a PDF, --latex writes its labels as LaTeX)");
    }
    if (Result<bool> ok = checkTexOutput("--overlay", flags.overlay, ".tikz"); !ok) {
      return fail(ok.error().message);
    }
  }
  for (const auto& [flag, other] :
       {std::pair<std::string, std::string>{"--scene", in.scene ? in.scene->name : ""},
        {"--mesh", in.figure.mesh ? in.figure.mesh->source : ""}}) {
    for (const auto& [outFlag, output] : {std::pair<std::string, std::string>{"-o", flags.output},
                                          {"--manifest", in.manifest},
                                          {"--overlay", flags.overlay}}) {
      if (Result<bool> ok = checkNotSame(outFlag, output, flag, other); !ok) {
        return fail(ok.error().message);
      }
    }
  }
  for (const auto& [a, b] : {std::pair<const char*, const std::string*>{"--manifest", &in.manifest},
                             {"--overlay", &flags.overlay}}) {
    if (Result<bool> ok = checkNotSame(a, *b, "-o", flags.output); !ok) {
      return fail(ok.error().message);
    }
  }
  if (Result<bool> ok = checkNotSame("--overlay", flags.overlay, "--manifest", in.manifest); !ok) {
    return fail(ok.error().message);
  }

  if (const std::optional<render::VectorFormat> format = render::vectorFormatOf(flags.output)) {
    return writeVector(in, flags, *format);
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
  Result<render::Backend> backend = chooseBackend(flags.figure.backend);
  if (!backend) {
    return fail(backend.error().message);
  }
  Result<std::unique_ptr<render::GlContext>> context = render::createContext(*backend);
  stage("context");
  if (!context) {
    return fail(context.error().message);
  }
  if (flags.figure.verbose) {
    std::cerr << "rotviz: " << terminalSafe(describeContext(**context)) << "\n";
  }
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(**context);
  if (!renderer) {
    return fail(renderer.error().message);
  }
  stage("shaders");
  Result<RenderedScene> rendered =
      renderScene(in, **renderer, **context, flags.output, !flags.overlay.empty());
  if (!rendered) {
    return fail(rendered.error().message);
  }
  stage("render");
  for (const std::string& warning : sceneWarnings(in)) {
    std::cerr << "rotviz: warning: " << terminalSafe(warning) << "\n";
  }
  if (const std::string warning =
          samplesWarning(in.render.samples, rendered->samples, in.render.width, in.render.height);
      !warning.empty()) {
    std::cerr << warning << "\n";
  }
  // The PNG, the manifest and the overlay: all or none.
  const std::vector<std::uint8_t> png = image::encodePng(rendered->image, in.compression);
  std::vector<image::FileBytes> files = {{flags.output, png.data(), png.size()}};
  if (!in.manifest.empty()) {
    files.push_back({in.manifest, reinterpret_cast<const std::uint8_t*>(rendered->manifest.data()),
                     rendered->manifest.size()});
  }
  std::string tikz;
  if (!flags.overlay.empty()) {
    const double dpi = in.render.dpi > 0 ? in.render.dpi : render::kDefaultDpi;
    tikz = tikzPicture(std::filesystem::path(flags.output).filename().string(),
                       std::filesystem::path(flags.overlay).filename().string(),
                       rendered->image.width, rendered->image.height,
                       rendered->image.width * 72.0 / dpi, rendered->texLabels);
    files.push_back(
        {flags.overlay, reinterpret_cast<const std::uint8_t*>(tikz.data()), tikz.size()});
  }
  if (const image::Status status = image::writeFilesAtomically(files); !status) {
    std::string flag = "-o: ";
    for (const auto& [name, path] :
         {std::pair<const char*, const std::string*>{"--manifest: ", &in.manifest},
          {"--overlay: ", &flags.overlay}}) {
      flag = !path->empty() && status.error.rfind(*path, 0) == 0 ? name : flag;
    }
    return fail(flag + status.error +
                (files.size() == 1 ? "" : " (none of the files was written)"));
  }
  stage("png");
  if (flags.figure.verbose) {
    std::cerr << "rotviz: wrote " << terminalSafe(flags.output) << " (" << in.render.width << "x"
              << in.render.height << "): " << timings << "\n";
  }
  return 0;
}

// --watch: renders, then renders again each time a file it was made from changes, until it is
// stopped (Ctrl-C, SIGTERM: what is being written is removed, what was written stays whole). A
// render that fails says why, and the next change is waited for.
int watchRender(const RenderFlags& flags) {
  if (flags.figure.printScene) {
    return fail("--watch: not with --print-scene, which renders nothing");
  }
  if (flags.figure.inputFiles().empty()) {
    return fail("--watch: there is nothing to watch: give --scene FILE (or --mesh FILE)");
  }
  Result<FileWatch> created = FileWatch::create();
  if (!created) {
    return fail(created.error().message);
  }
  FileWatch watch = std::move(created).value();
  std::vector<std::string> watched;
  for (;;) {
    std::vector<std::string> files;
    const int status = runRender(flags, &files);
    for (const std::string& given : flags.figure.inputFiles()) {
      if (std::find(files.begin(), files.end(), given) == files.end()) {
        files.push_back(given);  // a scene that did not read is watched until it does
      }
    }
    if (files != watched) {
      if (Result<bool> ok = watch.watch(files); !ok) {
        return fail(ok.error().message);
      }
      watched = files;
    }
    std::cerr << "rotviz: " << (status == 0 ? "wrote " : "did not write ")
              << terminalSafe(flags.output) << "; watching " << files.size() << " file"
              << (files.size() == 1 ? "" : "s") << " for changes (Ctrl-C stops)" << std::endl;
    const std::optional<std::string> changed = watch.wait(-1);
    std::cerr << "rotviz: " << terminalSafe(changed.value_or("a file")) << " changed" << std::endl;
  }
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* render = app.add_subcommand(
      "render",
      "Draw the figure of a rotation into a PNG (default: Tseng's v_i -> v_f example, "
      "to rotviz.png)");
  render
      ->add_option("-o,--output", flags->output,
                   "the figure to write: a PNG, or a PDF or SVG drawn as vectors (default "
                   "rotviz.png)")
      ->type_name("FILE.png|.pdf|.svg");
  render
      ->add_option("--overlay", flags->overlay,
                   "with a PNG: leave its labels out (their places kept) and write FILE.tikz, a "
                   "TikZ picture of the image with the labels as TeX at their anchors "
                   "(\\input{FILE.tikz})")
      ->type_name("FILE.tikz");
  render->add_flag("--latex", flags->latex,
                   "with -o FIG.pdf: leave the labels out of the PDF and write FIG.pdf_tex, which "
                   "puts them back as LaTeX (\\input{FIG.pdf_tex}; Inkscape's PDF+LaTeX)");
  render->add_flag("--watch", flags->watch,
                   "render again whenever the scene file or a mesh it names changes, until "
                   "stopped (Ctrl-C); errors are reported and the next change is waited for");
  flags->figure.addTo(*render, "1600x1200");
  return [flags, render]() -> int {
    if (!render->parsed()) {
      return -1;
    }
    return flags->watch ? watchRender(*flags) : runRender(*flags);
  };
}

}  // namespace rotviz::cli
