#include "render_command.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "environment.hpp"
#include "figure_flags.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/still.hpp"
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

// `inputs`, when given, is set to the files the scene was made from once it is read.
int runRender(const RenderFlags& flags, std::vector<std::string>* inputs = nullptr) {
  MeshStore meshes(meshLimitsFromEnvironment());
  Result<ResolvedScene> resolved = flags.figure.resolve(meshes);
  if (!resolved) {
    return fail(resolved.error());
  }
  const ResolvedScene& in = *resolved;
  if (inputs != nullptr) {
    *inputs = sceneInputs(in);
  }
  if (flags.figure.printScene) {
    Result<std::string> printed =
        printScene(in, in.scene ? in.scene->animation : SceneFile::Animation{});
    if (!printed) {
      return fail(printed.error());
    }
    std::cout << *printed;
    return 0;
  }
  const StillFiles files{flags.output, flags.overlay, flags.latex};
  if (Result<void> ok = checkStillFiles(in, files); !ok) {
    return fail(ok.error());
  }
  const bool vector = render::vectorFormatOf(flags.output).has_value();
  // --crop and --no-crop say what a PNG does at --width without --height (and are no-ops
  // otherwise); a margin is a cropped page's alone.
  if (const std::string crop = flags.figure.cropFlag(); crop == "--margin" && !vector) {
    return fail(crop + ": is the margin round a cropped PDF or SVG page; a PNG keeps its --size, " +
                "or with --width and no --height is as high as its figure (-o names " +
                flags.output + ")");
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
  // A PDF or SVG is drawn through Cairo, with no GL context (but for a detailed body's raster
  // layer, which makes its own).
  GlStack gl;
  if (drawsWithGl(flags.output)) {
    Result<render::Backend> backend = chooseBackend(flags.figure.backend);
    if (!backend) {
      return fail(backend.error());
    }
    Result<std::unique_ptr<render::GlContext>> context = render::createContext(*backend);
    stage("context");
    if (!context) {
      return fail(context.error());
    }
    if (flags.figure.verbose) {
      std::cerr << "rotviz: " << terminalSafe(describeContext(**context)) << "\n";
    }
    if (!(*context)->fallback().empty()) {
      std::cerr << "rotviz: warning: " << terminalSafe((*context)->fallback()) << "\n";
    }
    Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(**context);
    if (!renderer) {
      return fail(renderer.error());
    }
    stage("shaders");
    gl.context = std::move(context).value();
    gl.renderer = std::move(renderer).value();
  }
  Result<WrittenStill> written = writeStill(in, files, &gl);
  if (!written) {
    return fail(written.error());
  }
  const bool raster = drawsWithGl(flags.output);
  stage(raster ? "rendered and written" : "drawn and written");
  for (const std::string& warning : figureWarnings(in)) {
    std::cerr << "rotviz: warning: " << terminalSafe(warning) << "\n";
  }
  if (const std::string stale = staleTexWarning(files); !stale.empty()) {
    std::cerr << "rotviz: warning: " << terminalSafe(stale) << "\n";
  }
  if (const std::string warning =
          samplesWarning(in.render.samples, written->samples, in.render.width, in.render.height);
      raster && !warning.empty()) {
    std::cerr << warning << "\n";
  }
  if (flags.figure.verbose) {
    std::cerr << "rotviz: wrote " << terminalSafe(flags.output) << " (";
    if (vector) {
      std::cerr << written->bytes << " bytes, " << written->polygons << " polygons and strokes";
    } else if (!raster) {
      std::cerr << written->bytes << " bytes";
    } else {
      std::cerr << written->width << "x" << written->height;
    }
    std::cerr << "): " << timings << "\n";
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
    return fail(created.error());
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
    // A render that failed read less than the last (a mesh saved broken stops the scene's
    // resolution before its meshes are listed): what was watched stays watched, so that the
    // repair is seen.
    if (status != 0) {
      for (const std::string& before : watched) {
        if (std::find(files.begin(), files.end(), before) == files.end()) {
          files.push_back(before);
        }
      }
    }
    if (files != watched) {
      if (Result<void> ok = watch.watch(files); !ok) {
        return fail(ok.error());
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

// render's options, on its subcommand and into its flags.
void addRenderFlags(CLI::App& render, RenderFlags& flags) {
  addOptions(render,
             {{"-o,--output", &flags.output,
               "the figure to write: a PNG, a PDF or SVG drawn as vectors, a web page the "
               "reader turns and plays (.html), or glTF 2.0 (.glb) (default rotviz.png)",
               "FILE.png|.pdf|.svg|.html|.glb"},
              {"--overlay", &flags.overlay,
               "with a PNG: leave its labels out (their places kept) and write FILE.tikz, a "
               "TikZ picture of the image with the labels as TeX at their anchors "
               "(\\input{FILE.tikz})",
               "FILE.tikz"},
              {"--latex", &flags.latex,
               "with -o FIG.pdf: leave the labels out of the PDF and write FIG.pdf_tex, which "
               "puts them back as LaTeX (\\input{FIG.pdf_tex}; Inkscape's PDF+LaTeX)"},
              {"--watch", &flags.watch,
               "render again whenever the scene file or a mesh it names changes, until "
               "stopped (Ctrl-C); errors are reported and the next change is waited for"}});
  flags.figure.addTo(render, "1600x1200");
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
  return addCommand<RenderFlags>(
      app, "render",
      "Draw the figure of a rotation into a PNG, PDF, SVG, HTML or glTF file, chosen by -o's "
      "extension "
      "(default: Tseng's v_i -> v_f example, to rotviz.png)",
      addRenderFlags,
      [](const RenderFlags& given) { return given.watch ? watchRender(given) : runRender(given); });
}

}  // namespace rotviz::cli
