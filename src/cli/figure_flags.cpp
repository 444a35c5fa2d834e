#include "figure_flags.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "rotviz/scene/values.hpp"

namespace rotviz::cli {
namespace {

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
std::string describeInputs(const FigureFlags::Resolved& in) {
  const Orthogonal& t = in.rotation.composition.result;
  const Eigen::Vector3d vi = figureVector(in.rotation.composition, in.figure.vector);
  const render::RenderOptions& o = in.render;
  const FigureOptions& f = in.figure;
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

}  // namespace

void FigureFlags::addTo(CLI::App& app, const std::string& defaultSize) {
  size_ = defaultSize;
  rotation_.addTo(app);
  app.add_option("--size", size_, "image size (default " + defaultSize + ")")->type_name("WxH");
  app.add_option("--samples", samples_,
                 "anti-aliasing samples per pixel (default 4: 4x MSAA; more supersamples)")
      ->type_name("N");
  app.add_option("--background", background_,
                 "white (default), transparent, a colour name or #RRGGBB")
      ->type_name("COLOUR");
  viewOption_ =
      app.add_option("--view", view_, "camera azimuth,elevation in degrees (default -120,25)")
          ->type_name("AZ,EL");
  app.add_flag("--ortho", ortho_, "orthographic projection (default perspective)");
  meshOption_ = app.add_option("--mesh", mesh_,
                               "the body to draw before and after (any format assimp reads; "
                               "default the wedge)")
                    ->type_name("FILE");
  app.add_flag("--no-mesh", noMesh_, "draw no body");
  app.add_flag("--no-labels", noLabels_, "draw no labels");
  vectorOption_ =
      app.add_option(
             "--vector", vector_,
             "the vector drawn as v_i when the rotation is not given by --from/--to (default "
             "(1,-1,1)/sqrt(3), or one perpendicular to the axis when that lies near it)")
          ->type_name("X,Y,Z");
  manifestOption_ = app.add_option("--manifest", manifest_,
                                   "also write a JSON manifest: view and projection matrices and "
                                   "the world and pixel positions of the anchors")
                        ->type_name("FILE.json");
  app.add_option("--font-scale", fontScale_, "label size factor (default 1)")->type_name("F");
  compressionOption_ =
      app.add_option("--compression", compression_,
                     "PNG deflate effort: fast, default or small (same pixels, other sizes)")
          ->type_name("MODE");
  app.add_flag("--verbose", verbose, "print the GL backend, renderer and version, and timings");
}

Result<FigureFlags::Resolved> FigureFlags::resolve() const {
  Resolved out;
  render::RenderOptions& options = out.render;
  Result<std::pair<int, int>> size = parseSize(size_);
  if (!size) {
    return Error{"--size: " + size.error().message};
  }
  options.width = size->first;
  options.height = size->second;
  if (samples_ < 1 || samples_ > render::kMaxSamples) {
    return Error{"--samples: must be between 1 and " + std::to_string(render::kMaxSamples) +
                 ", got " + std::to_string(samples_)};
  }
  options.samples = samples_;
  Result<Color> background = parseBackground(background_);
  if (!background) {
    return Error{"--background: " + background.error().message + " (or transparent)"};
  }
  options.background = *background;
  if (viewOption_->count() > 0) {
    Result<std::vector<double>> view = parseNumberList(view_, 2);
    if (!view) {
      return Error{"--view: " + view.error().message + " (azimuth,elevation in degrees)"};
    }
    if (std::abs((*view)[1]) > 90.0) {
      return Error{"--view: elevation must be within -90..90 degrees, got " + view_};
    }
    options.camera.azimuthDeg = (*view)[0];
    options.camera.elevationDeg = (*view)[1];
  }
  options.camera.orthographic = ortho_;
  if (!(fontScale_ > 0.0 && fontScale_ <= 10.0)) {
    return Error{"--font-scale: must be in (0, 10], got " + std::to_string(fontScale_)};
  }
  options.fontScale = fontScale_;
  if (compression_ == "fast") {
    out.compression = image::PngCompression::Fast;
  } else if (compression_ == "small") {
    out.compression = image::PngCompression::Small;
  } else if (compression_ != "default") {
    return Error{"--compression: expected fast, default or small, got " +
                 rotviz::quoted(compression_)};
  }
  out.figure.showMesh = !noMesh_;
  out.figure.showLabels = !noLabels_;
  if (vectorOption_->count() > 0) {
    Result<Eigen::Vector3d> v = parseVector3(vector_);
    if (!v) {
      return Error{"--vector: " + v.error().message};
    }
    if (v->cwiseAbs().maxCoeff() == 0.0) {
      return Error{"--vector: the zero vector cannot be drawn as v_i"};
    }
    out.figure.vector = *v;
  }
  if (meshOption_->count() > 0) {
    if (noMesh_) {
      return Error{"--mesh: conflicts with --no-mesh"};
    }
    Result<std::shared_ptr<const MeshData>> mesh = loadMesh(mesh_);
    if (!mesh) {
      return Error{"--mesh: " + mesh.error().message};
    }
    out.figure.mesh = *mesh;
  }
  Result<RotationOptions::Resolved> rotation = rotation_.resolve();
  if (!rotation) {
    return rotation.error();
  }
  out.rotation = std::move(rotation).value();
  if (manifestOption_->count() > 0) {
    if (Result<bool> ok = checkOutputFolder("--manifest", manifest_); !ok) {
      return ok.error();
    }
    out.manifest = manifest_;
  }
  return out;
}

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

std::vector<std::pair<std::string, std::string>> stackFingerprint(
    const render::GlContext& context, const FigureFlags::Resolved& inputs,
    const std::string& extra) {
  return {
      {"Software", "rotviz 0.1.0"},
      {"rotviz-stack", context.backend() + "; " + context.renderer() + "; " + context.version()},
      {"rotviz-inputs", inputsHash(describeInputs(inputs) + extra)}};
}

void writeAnchors(JsonWriter& json, const std::map<std::string, render::Anchor>& anchors) {
  json.beginObject();
  for (const auto& [name, anchor] : anchors) {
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
}

int fail(const std::string& message) {
  std::cerr << "rotviz: " << message << "\n";
  return 2;
}

}  // namespace rotviz::cli
