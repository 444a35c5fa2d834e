#include "render_command.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "json_writer.hpp"
#include "rotation_options.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::cli {
namespace {

struct RenderFlags {
  RotationOptions rotation;
  std::string output = "rotviz.png";
  std::string size = "1600x1200";
  int samples = 4;
  std::string background = "white";
  std::string view;
  bool ortho = false;
  std::string mesh;
  bool noMesh = false;
  bool noLabels = false;
  std::string vector;
  std::string manifest;
  double fontScale = 1.0;
  std::string compression = "default";
  bool verbose = false;
  CLI::Option* meshOption = nullptr;
  CLI::Option* vectorOption = nullptr;
  CLI::Option* viewOption = nullptr;
  CLI::Option* manifestOption = nullptr;
};

Result<std::pair<int, int>> parseSize(const std::string& text) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos) {
    return Error{"expected WxH such as 1600x1200, got " + rotviz::quoted(text)};
  }
  Result<double> w = parseNumber(text.substr(0, x));
  Result<double> h = parseNumber(text.substr(x + 1));
  if (!w || !h || *w != std::floor(*w) || *h != std::floor(*h)) {
    return Error{"expected WxH with whole numbers such as 1600x1200, got " + rotviz::quoted(text)};
  }
  if (*w < 1 || *h < 1) {
    return Error{"width and height must be at least 1, got " + rotviz::quoted(text)};
  }
  if (*w > 1e6 || *h > 1e6) {
    return Error{rotviz::quoted(text) + " is far beyond any supported image size"};
  }
  return std::make_pair(static_cast<int>(*w), static_cast<int>(*h));
}

Result<Color> parseBackground(const std::string& text) {
  if (text == "transparent") {
    return Color{1.0f, 1.0f, 1.0f, 0.0f};
  }
  return parseColor(text);
}

// The folder of an output path must exist and be writable before any work is done.
Result<bool> checkOutputFolder(const std::string& flag, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::filesystem::path folder = parent.empty() ? std::filesystem::path(".") : parent;
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return Error{flag + ": " + path + ": the folder " + folder.string() + " does not exist"};
  }
  if (std::filesystem::is_directory(path, error)) {
    return Error{flag + ": " + path + " is a folder, not a file name"};
  }
  return true;
}

std::string manifestJson(const render::RenderedImage& rendered, const std::string& file) {
  JsonWriter json;
  json.beginObject();
  json.key("file").string(file);
  json.key("width").integer(rendered.image.width);
  json.key("height").integer(rendered.image.height);
  json.key("view").matrixRows(rendered.view);
  json.key("projection").matrixRows(rendered.projection);
  json.key("anchors").beginObject();
  for (const auto& [name, anchor] : rendered.anchors) {
    json.key(name).beginObject();
    json.key("world").vector(anchor.world);
    json.key("pixel").vector(anchor.pixel);
    json.key("visible").boolean(anchor.visible);
    if (anchor.textBox) {
      json.key("text_box").vector(*anchor.textBox);
    }
    json.endObject();
  }
  json.endObject();
  json.endObject();
  return json.str() + "\n";
}

// FNV-1a, 64 bits: a stable hash of the inputs for the PNG's fingerprint (not for security).
std::string inputsHash(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : text) {
    hash = (hash ^ c) * 1099511628211ull;
  }
  char buffer[20];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

// Everything that decides the picture, written canonically (17 digits), for inputsHash.
std::string describeInputs(const Orthogonal& t, const Eigen::Vector3d& vi,
                           const render::RenderOptions& o, const FigureOptions& f) {
  std::string text;
  char buffer[64];
  const auto add = [&](double v) {
    std::snprintf(buffer, sizeof buffer, "%.17g,", v);
    text += buffer;
  };
  for (int k = 0; k < 9; ++k) {
    add(t.matrix()(k / 3, k % 3));
  }
  for (int k = 0; k < 3; ++k) {
    add(vi[k]);
  }
  for (const double v :
       {double(o.width), double(o.height), double(o.samples), double(o.background.r),
        double(o.background.g), double(o.background.b), double(o.background.a), o.camera.azimuthDeg,
        o.camera.elevationDeg, double(o.camera.orthographic), o.fontScale, double(f.showMesh),
        double(f.showLabels)}) {
    add(v);
  }
  if (f.mesh) {
    text += f.mesh->source + "," + std::to_string(f.mesh->triangleCount());
  }
  return text;
}

int fail(const std::string& message) {
  std::cerr << "rotviz: " << message << "\n";
  return 2;
}

int runRender(const RenderFlags& flags) {
  render::RenderOptions options;
  Result<std::pair<int, int>> size = parseSize(flags.size);
  if (!size) {
    return fail("--size: " + size.error().message);
  }
  options.width = size->first;
  options.height = size->second;
  options.samples = flags.samples;
  if (flags.samples < 1 || flags.samples > render::kMaxSamples) {
    return fail("--samples: must be between 1 and " + std::to_string(render::kMaxSamples) +
                ", got " + std::to_string(flags.samples));
  }
  Result<Color> background = parseBackground(flags.background);
  if (!background) {
    return fail("--background: " + background.error().message + " (or transparent)");
  }
  options.background = *background;
  if (flags.viewOption->count() > 0) {
    Result<std::vector<double>> view = parseNumberList(flags.view, 2);
    if (!view) {
      return fail("--view: " + view.error().message + " (azimuth,elevation in degrees)");
    }
    options.camera.azimuthDeg = (*view)[0];
    options.camera.elevationDeg = (*view)[1];
    if (std::abs((*view)[1]) > 90.0) {
      return fail("--view: elevation must be within -90..90 degrees, got " + flags.view);
    }
  }
  options.camera.orthographic = flags.ortho;
  if (!(flags.fontScale > 0.0 && flags.fontScale <= 10.0)) {
    return fail("--font-scale: must be in (0, 10], got " + std::to_string(flags.fontScale));
  }
  options.fontScale = flags.fontScale;

  image::PngCompression compression = image::PngCompression::Default;
  if (flags.compression == "fast") {
    compression = image::PngCompression::Fast;
  } else if (flags.compression == "small") {
    compression = image::PngCompression::Small;
  } else if (flags.compression != "default") {
    return fail("--compression: expected fast, default or small, got " +
                rotviz::quoted(flags.compression));
  }

  FigureOptions figureOptions;
  figureOptions.showMesh = !flags.noMesh;
  figureOptions.showLabels = !flags.noLabels;
  if (flags.vectorOption->count() > 0) {
    Result<Eigen::Vector3d> v = parseVector3(flags.vector);
    if (!v) {
      return fail("--vector: " + v.error().message);
    }
    if (v->cwiseAbs().maxCoeff() == 0.0) {
      return fail("--vector: the zero vector cannot be drawn as v_i");
    }
    figureOptions.vector = *v;
  }
  if (flags.meshOption->count() > 0) {
    if (flags.noMesh) {
      return fail("--mesh: conflicts with --no-mesh");
    }
    Result<std::shared_ptr<const MeshData>> mesh = loadMesh(flags.mesh);
    if (!mesh) {
      return fail("--mesh: " + mesh.error().message);
    }
    figureOptions.mesh = *mesh;
  }
  Result<RotationOptions::Resolved> rotation = flags.rotation.resolve();
  if (!rotation) {
    return fail(rotation.error().message);
  }
  if (Result<bool> ok = checkOutputFolder("-o", flags.output); !ok) {
    return fail(ok.error().message);
  }
  if (flags.manifestOption->count() > 0) {
    if (Result<bool> ok = checkOutputFolder("--manifest", flags.manifest); !ok) {
      return fail(ok.error().message);
    }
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
  const Figure figure = buildRotationFigure(rotation->composition, figureOptions);
  Result<std::unique_ptr<render::GlContext>> context = render::createContext();
  stage("context");
  if (!context) {
    return fail(context.error().message);
  }
  if (flags.verbose) {
    std::cerr << "rotviz: " << (*context)->backend() << ": GL_RENDERER " << (*context)->renderer()
              << ", GL_VERSION " << (*context)->version() << ", max samples "
              << (*context)->maxSamples() << ", max size " << (*context)->maxImageSize() << "\n";
  }
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(**context);
  if (!renderer) {
    return fail(renderer.error().message);
  }
  stage("shaders");
  Result<render::RenderedImage> rendered = (*renderer)->render(figure, options);
  if (!rendered) {
    return fail(rendered.error().message);
  }
  stage("render");
  render::RenderedImage result = std::move(rendered).value();
  // The stack fingerprint, so that a diff against a golden can tell a changed scene from a
  // changed Mesa (DESIGN.md, determinism).
  result.image.text = {
      {"Software", "rotviz 0.1.0"},
      {"rotviz-stack",
       (*context)->backend() + "; " + (*context)->renderer() + "; " + (*context)->version()},
      {"rotviz-inputs",
       inputsHash(describeInputs(rotation->composition.result,
                                 figureVector(rotation->composition, figureOptions.vector), options,
                                 figureOptions))}};
  if (const image::Status status = image::writePng(result.image, flags.output, compression);
      !status) {
    return fail("-o: " + status.error);
  }
  stage("png");
  if (flags.manifestOption->count() > 0) {
    const std::string json = manifestJson(result, flags.output);
    if (const image::Status status =
            image::writeFileAtomically(flags.manifest, json.data(), json.size());
        !status) {
      return fail("--manifest: " + status.error);
    }
  }
  if (flags.verbose) {
    std::cerr << "rotviz: wrote " << flags.output << " (" << options.width << "x" << options.height
              << "): " << timings << "\n";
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
  flags->rotation.addTo(*render);
  render->add_option("-o,--output", flags->output, "the PNG to write (default rotviz.png)")
      ->type_name("FILE.png");
  render->add_option("--size", flags->size, "image size (default 1600x1200)")->type_name("WxH");
  render
      ->add_option("--samples", flags->samples,
                   "anti-aliasing samples per pixel (default 4: 4x MSAA; more supersamples)")
      ->type_name("N");
  render
      ->add_option("--background", flags->background,
                   "white (default), transparent, a colour name or #RRGGBB")
      ->type_name("COLOUR");
  flags->viewOption = render
                          ->add_option("--view", flags->view,
                                       "camera azimuth,elevation in degrees (default -120,25)")
                          ->type_name("AZ,EL");
  render->add_flag("--ortho", flags->ortho, "orthographic projection (default perspective)");
  flags->meshOption =
      render
          ->add_option("--mesh", flags->mesh,
                       "the body to draw before and after (any format assimp reads; "
                       "default the wedge)")
          ->type_name("FILE");
  render->add_flag("--no-mesh", flags->noMesh, "draw no body");
  render->add_flag("--no-labels", flags->noLabels, "draw no labels");
  flags->vectorOption =
      render
          ->add_option(
              "--vector", flags->vector,
              "the vector drawn as v_i when the rotation is not given by --from/--to (default "
              "(1,-1,1)/sqrt(3), or one perpendicular to the axis when that lies near it)")
          ->type_name("X,Y,Z");
  flags->manifestOption =
      render
          ->add_option("--manifest", flags->manifest,
                       "also write a JSON manifest: view and projection matrices and the world "
                       "and pixel positions of the anchors")
          ->type_name("FILE.json");
  render->add_option("--font-scale", flags->fontScale, "label size factor (default 1)")
      ->type_name("F");
  render
      ->add_option("--compression", flags->compression,
                   "PNG deflate effort: fast, default or small (same pixels, other sizes)")
      ->type_name("MODE");
  render->add_flag("--verbose", flags->verbose, "print the GL backend, renderer and version");
  return [flags, render]() -> int {
    if (!render->parsed()) {
      return -1;
    }
    return runRender(*flags);
  };
}

}  // namespace rotviz::cli
