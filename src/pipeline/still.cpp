#include "rotviz/pipeline/still.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/image/image.hpp"
#include "rotviz/image/temporaries.hpp"
#include "rotviz/pipeline/latex.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/render/web.hpp"

namespace rotviz {
namespace {

// The files written all or none; an error names the flag of the one that failed (the first
// whose path starts the message; -o by default) and says that none was written.
Result<void> writeAll(const std::vector<image::FileBytes>& files,
                      const std::vector<std::pair<std::string, std::string>>& flags,
                      bool namesFlags) {
  // What a run killed while it wrote these (SIGKILL) left beside them goes first.
  std::vector<std::string> paths;
  paths.reserve(files.size());
  for (const image::FileBytes& file : files) {
    paths.push_back(file.path);
  }
  image::removeLeftTemporaries(paths);
  const Result<void> status = image::writeFilesAtomically(files);
  if (status) {
    return {};
  }
  std::string flag = "-o";
  for (const auto& [name, path] : flags) {
    flag = !path.empty() && status.error().file == path ? name : flag;
  }
  Error error = namesFlags ? withContext(flag, status.error()) : status.error();
  error.what += files.size() == 1 ? "" : " (none of the files was written)";
  return error;
}

}  // namespace

Result<void> checkStillFiles(const ResolvedScene& in, const StillFiles& files) {
  const std::string& output = files.output;
  if (Result<void> ok = checkFigureOutput("-o", output); !ok) {
    return ok;
  }
  const std::optional<render::VectorFormat> vector = render::vectorFormatOf(output);
  if (files.latex && vector != render::VectorFormat::Pdf) {
    return withContext("--latex", Error{"writes the labels as LaTeX beside a PDF figure, and " +
                                        output + " is not a .pdf file"});
  }
  if (files.latex) {
    if (Result<void> ok = checkTexFileName("-o", output); !ok) {
      return ok;
    }
    if (Result<void> ok = checkOutputFolder("--latex", output + "_tex"); !ok) {
      return ok;
    }
  }
  if (const std::optional<render::WebFormat> web = render::webFormatOf(output)) {
    if (!files.overlay.empty()) {
      return withContext(
          "--overlay",
          Error{files.overlay + ": TeX labels go over a PNG; " + output +
                (web == render::WebFormat::Html ? " typesets its own labels"
                                                : " carries its labels' texts inside")});
    }
    if (!in.manifest.empty()) {
      return withContext("--manifest",
                         Error{in.manifest + ": a manifest describes a PNG, PDF or SVG figure; " +
                               output + " carries its anchors inside"});
    }
  }
  if (!files.overlay.empty()) {
    if (vector) {
      return withContext("--overlay", Error{"puts TeX labels over a PNG: -o names " + output +
                                            " (for a PDF, --latex writes its labels as LaTeX)"});
    }
    if (Result<void> ok = checkTexOutput("--overlay", files.overlay, ".tikz"); !ok) {
      return ok;
    }
    for (const auto& [flag, path] :
         {std::pair<std::string, std::string>{"-o", output}, {"--overlay", files.overlay}}) {
      if (Result<void> ok = checkTexFileName(flag, path); !ok) {
        return ok;
      }
    }
  }
  const std::vector<std::pair<std::string, std::string>> outputs = {
      {"-o", output},
      {"--manifest", in.manifest},
      {"--overlay", files.overlay},
      {"--latex", files.latex ? output + "_tex" : std::string()}};
  for (const auto& [flag, input] :
       {std::pair<std::string, std::string>{"--scene", in.scene ? in.scene->name : ""},
        {"--mesh", in.figure.mesh ? in.figure.mesh->source : ""}}) {
    for (const auto& [outFlag, path] : outputs) {
      if (Result<void> ok = checkNotSame(outFlag, path, flag, input); !ok) {
        return ok;
      }
    }
  }
  // No output over another: the manifest and the overlay are neither -o nor each other.
  for (std::size_t a = 1; a < outputs.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (Result<void> ok = checkNotSame(outputs[a].first, outputs[a].second, outputs[b].first,
                                         outputs[b].second);
          !ok) {
        return ok;
      }
    }
  }
  return {};
}

std::string staleTexWarning(const StillFiles& files) {
  std::error_code ignored;
  if (files.latex || render::vectorFormatOf(files.output) != render::VectorFormat::Pdf ||
      !std::filesystem::exists(files.output + "_tex", ignored)) {
    return {};
  }
  return files.output +
         "_tex is left from an earlier --latex run: a document that inputs it "
         "sets its labels over those this PDF now draws (render with --latex, or remove it)";
}

Result<WrittenStill> writeStill(const ResolvedScene& in, const StillFiles& files, GlStack* gl,
                                bool namesFlags) {
  const std::vector<std::pair<std::string, std::string>> flags = {{"--manifest", in.manifest},
                                                                  {"--overlay", files.overlay}};
  WrittenStill written;
  if (const std::optional<render::WebFormat> web = render::webFormatOf(files.output)) {
    ROTVIZ_TRY_ASSIGN(std::string bytes, renderSceneWeb(in, *web, files.output));
    ROTVIZ_TRY(writeAll({image::bytesOf(files.output, bytes)}, flags, namesFlags));
    written.bytes = bytes.size();
    return written;
  }
  if (const std::optional<render::VectorFormat> format = render::vectorFormatOf(files.output)) {
    Result<RenderedVector> drawn = renderSceneVector(in, files.output, *format, files.latex,
                                                     gl != nullptr ? gl->renderer.get() : nullptr);
    if (!drawn) {
      return withContext("-o: " + files.output, drawn.error());
    }
    std::vector<image::FileBytes> out = {image::bytesOf(files.output, drawn->bytes)};
    if (files.latex) {
      out.push_back(image::bytesOf(files.output + "_tex", drawn->tex));
    }
    if (!in.manifest.empty()) {
      out.push_back(image::bytesOf(in.manifest, drawn->manifest));
    }
    ROTVIZ_TRY(writeAll(out, flags, namesFlags));
    written.bytes = drawn->bytes.size();
    written.polygons = drawn->polygons;
    return written;
  }
  if (gl == nullptr || !gl->context || !gl->renderer) {
    return withContext("-o", Error{files.output + ": a PNG needs a GL context to be drawn on"});
  }
  ROTVIZ_TRY_ASSIGN(RenderedScene rendered, renderScene(in, *gl->renderer, *gl->context,
                                                        files.output, !files.overlay.empty()));
  const std::vector<std::uint8_t> png = image::encodePng(rendered.image, in.compression);
  std::vector<image::FileBytes> out = {{files.output, png.data(), png.size()}};
  if (!in.manifest.empty()) {
    out.push_back(image::bytesOf(in.manifest, rendered.manifest));
  }
  std::string tikz;
  if (!files.overlay.empty()) {
    const double dpi = in.render.dpi > 0 ? in.render.dpi : render::kDefaultDpi;
    tikz =
        tikzPicture(std::filesystem::path(files.output).filename().string(),
                    std::filesystem::path(files.overlay).filename().string(), rendered.image.width,
                    rendered.image.height, rendered.image.width * 72.0 / dpi, rendered.texLabels);
    out.push_back(image::bytesOf(files.overlay, tikz));
  }
  ROTVIZ_TRY(writeAll(out, flags, namesFlags));
  written.bytes = png.size();
  written.samples = rendered.samples;
  written.width = rendered.image.width;
  written.height = rendered.image.height;
  return written;
}

}  // namespace rotviz
