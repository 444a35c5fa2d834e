#include "figure_flags.hpp"

#include <filesystem>
#include <iostream>
#include <tuple>

#include "rotviz/pipeline/terminal.hpp"
#include "rotviz/scene/options.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::cli {

void FigureFlags::addTo(CLI::App& app, const std::string& defaultSize) {
  size_ = defaultSize;
  rotation_.addTo(app);
  sceneOption_ = app.add_option("--scene", scene_,
                                "a scene file (JSON, docs/scene-format.md); flags given beside it "
                                "override its values")
                     ->type_name("FILE.json");
  app.add_option("--confine", confine_,
                 "the scene file and every file it names must lie inside DIR (symbolic links "
                 "followed): for scenes from elsewhere")
      ->type_name("DIR")
      ->needs(sceneOption_);
  app.add_flag("--print-scene", printScene,
               "print the scene as resolved (defaults filled, rotations decomposed) as JSON, "
               "and render nothing");
  sizeOption_ = app.add_option("--size", size_,
                               "image size (default " + defaultSize + "; each side at most " +
                                   std::to_string(kMaxImageSide) + ", at most " +
                                   std::to_string(render::kMaxImagePixels) + " pixels = 64 Mpixel)")
                    ->type_name("WxH");
  widthOption_ = app.add_option("--width", width_,
                                "the width in a document's units instead of --size: 3.3in, "
                                "8.5cm, 85mm, 240pt; the pixels are this at --dpi, and the "
                                "labels 9pt unless --font-size")
                     ->type_name("LEN")
                     ->excludes(sizeOption_);
  heightOption_ = app.add_option("--height", height_,
                                 "the height with --width (default: the figure's, as high as "
                                 "it needs to fill the width; an animation's: the width's share "
                                 "of the default size)")
                      ->type_name("LEN")
                      ->needs(widthOption_);
  dpiOption_ = app.add_option("--dpi", dpi_, flagHelp(option::kDpi))->type_name("N");
  fontSizeOption_ = app.add_option("--font-size", fontSize_,
                                   "the labels' size in a document's units, such as 9pt, at "
                                   "--dpi (default with --width 9pt, else a share of the height)")
                        ->type_name("LEN");
  cropOption_ = app.add_flag("--crop,!--no-crop", crop_,
                             "a PDF or SVG page cropped to what it draws, with --margin round it, "
                             "and a PNG at --width as high as its figure (default; --no-crop: the "
                             "whole --size, or the width's share of it)");
  cropMarginOption_ = app.add_option("--margin", cropMargin_,
                                     "round the cropped page, a length such as 4pt, 2mm or 0pt "
                                     "(default 4bp)")
                          ->type_name("LEN");
  samplesOption_ =
      app.add_option("--samples", samples_, flagHelp(option::kSamples))->type_name("N");
  backgroundOption_ =
      app.add_option("--background", background_,
                     "the theme's (white by default), transparent, a colour name or #RRGGBB")
          ->type_name("COLOUR");
  themeOption_ =
      app.add_option("--theme", theme_,
                     "colours: document (default, on white), dark, print (greyscale-safe)")
          ->type_name("THEME");
  viewOption_ =
      app.add_option("--view", view_, "camera azimuth,elevation in degrees (default -120,25)")
          ->type_name("AZ,EL");
  orthoOption_ = app.add_flag("--ortho", ortho_, "orthographic projection (default perspective)");
  meshOption_ = app.add_option("--mesh", mesh_,
                               "the body to draw before and after (any format assimp reads; "
                               "default the wedge)")
                    ->type_name("FILE");
  noMeshOption_ = app.add_flag("--no-mesh", noMesh_, "draw no body");
  meshFitOption_ =
      app.add_option("--mesh-fit", meshFit_,
                     "how the body is fitted: uniform (default: its box evenly onto the unit "
                     "cube, turned onto v_i), stretch (each side onto the cube's) or none (as "
                     "the file has it, times --mesh-scale)")
          ->type_name("FIT");
  meshUpOption_ = app.add_option("--mesh-up", meshUp_,
                                 "the mesh file's up axis, turned to +z: x, y or z (default the "
                                 "format's: y for glTF and COLLADA, z for the others)")
                      ->type_name("AXIS");
  meshScaleOption_ =
      app.add_option("--mesh-scale", meshScale_, flagHelp(option::kMeshScale))->type_name("F");
  noLabelsOption_ =
      app.add_flag("--no-labels", noLabels_,
                   "draw none of the built-in labels (a scene's own labels stay); their places "
                   "are kept and the manifest reports them");
  stepsOption_ =
      app.add_option("--steps", steps_,
                     "how a composition is drawn: factors (step by step: v_i, T1 v_i, ..., each "
                     "factor's arc and angle), net (the product's axis and angle), both, or auto "
                     "(default: both for two factors, factors for more)")
          ->type_name("MODE");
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
  fontScaleOption_ =
      app.add_option("--font-scale", fontScale_, flagHelp(option::kFontScale))->type_name("F");
  compressionOption_ =
      app.add_option("--compression", compression_,
                     "PNG deflate effort: fast, default or small (same pixels, other sizes)")
          ->type_name("MODE");
  app.add_flag("--verbose", verbose, "print the GL backend, renderer and version, and timings");
  addBackendFlag(app, backend);
}

void addBackendFlag(CLI::App& app, std::string& backend) {
  app.add_option("--backend", backend,
                 "the GL context: auto (OSMesa where it loads, else EGL), osmesa or egl "
                 "(default $ROTVIZ_BACKEND, else auto)")
      ->type_name("B");
}

std::string FigureFlags::cropFlag() const {
  if (cropMarginOption_ != nullptr && cropMarginOption_->count() > 0) {
    return "--margin";
  }
  if (cropOption_ != nullptr && cropOption_->count() > 0) {
    return crop_ ? "--crop" : "--no-crop";
  }
  return {};
}

std::vector<std::string> FigureFlags::inputFiles() const {
  std::vector<std::string> files;
  for (const std::string* file : {&scene_, &mesh_}) {
    if (!file->empty()) {
      files.push_back(*file);
    }
  }
  return files;
}

Result<Overrides> FigureFlags::overrides() const {
  Overrides out;
  const auto given = [](const CLI::Option* option) { return option->count() > 0; };
  Result<std::pair<int, int>> size = parseImageSize(size_);  // the default when not given
  if (!size) {
    return Error{"--size: " + size.error().message};
  }
  if (given(sizeOption_)) {
    out.size = *size;
  } else {
    out.defaultSize = *size;
  }
  for (const auto& [option, text, into] :
       {std::tuple{widthOption_, &width_, &out.widthInches},
        std::tuple{heightOption_, &height_, &out.heightInches}}) {
    if (given(option)) {
      Result<double> inches = parseLength(*text);
      if (!inches) {
        return Error{option->get_name() + ": " + *text + ": " + inches.error().message};
      }
      *into = *inches;
    }
  }
  if (given(dpiOption_)) {
    if (Result<double> ok = checkRange(option::kDpi, dpi_); !ok) {
      return Error{"--dpi: " + ok.error().message};
    }
    out.dpi = dpi_;
  }
  if (given(cropOption_)) {
    out.crop = crop_;
  }
  if (given(cropMarginOption_)) {
    Result<double> inches = parseLength(cropMargin_, true);
    if (!inches || *inches * 72.0 > option::kMaxCropMarginBp) {
      return Error{"--margin: " + cropMargin_ + ": " +
                   (inches ? "expected a margin of at most 10in" : inches.error().message)};
    }
    out.cropMarginPt = *inches * 72.0;
  }
  if (given(fontSizeOption_)) {
    Result<double> pt = parseLengthPoints(fontSize_);
    if (!pt || *pt < option::kMinFontSizePt || *pt > option::kMaxFontSizePt) {
      return Error{"--font-size: " + fontSize_ + ": " +
                   (pt ? "expected a font size of 1pt to 500pt" : pt.error().message)};
    }
    out.fontSizePt = *pt;
  }
  if (given(samplesOption_)) {
    if (Result<double> ok = checkRange(option::kSamples, samples_); !ok) {
      return Error{"--samples: " + ok.error().message};
    }
    out.samples = samples_;
  }
  if (given(themeOption_)) {
    Result<Theme> theme = parseTheme(theme_);
    if (!theme) {
      return Error{"--theme: " + theme.error().message};
    }
    out.theme = *theme;
  }
  if (given(backgroundOption_)) {
    Result<Color> background = parseBackground(background_);
    if (!background) {
      return Error{"--background: " + background.error().message};
    }
    out.background = *background;
  }
  if (given(viewOption_)) {
    Result<Eigen::Vector2d> view = parseView(view_);
    if (!view) {
      return Error{"--view: " + view.error().message};
    }
    out.view = *view;
  }
  if (given(orthoOption_)) {
    out.orthographic = ortho_;
  }
  if (given(fontScaleOption_)) {
    if (Result<double> ok = checkRange(option::kFontScale, fontScale_); !ok) {
      return Error{"--font-scale: " + ok.error().message};
    }
    out.fontScale = fontScale_;
  }
  if (given(compressionOption_)) {
    Result<image::PngCompression> compression = parseCompression(compression_);
    if (!compression) {
      return Error{"--compression: " + compression.error().message};
    }
    out.compression = *compression;
  }
  if (given(noMeshOption_)) {
    out.showMesh = !noMesh_;
  }
  if (given(noLabelsOption_)) {
    out.showLabels = !noLabels_;
  }
  if (given(meshFitOption_)) {
    Result<MeshFit> fit = parseMeshFit(meshFit_);
    if (!fit) {
      return Error{"--mesh-fit: " + fit.error().message};
    }
    out.meshFit = *fit;
  }
  if (given(meshUpOption_)) {
    Result<char> up = parseUpAxis(meshUp_);
    if (!up) {
      return Error{"--mesh-up: " + up.error().message};
    }
    out.meshUp = *up;
  }
  if (given(meshScaleOption_)) {
    if (Result<double> ok = checkRange(option::kMeshScale, meshScale_); !ok) {
      return Error{"--mesh-scale: " + ok.error().message};
    }
    out.meshScale = meshScale_;
  }
  if (given(stepsOption_)) {
    Result<StepsMode> steps = parseSteps(steps_);
    if (!steps) {
      return Error{"--steps: " + steps.error().message};
    }
    out.steps = *steps;
  }
  if (given(vectorOption_)) {
    Result<Eigen::Vector3d> v = parseVector3(vector_);
    if (!v) {
      return Error{"--vector: " + v.error().message};
    }
    if (v->cwiseAbs().maxCoeff() == 0.0) {
      return Error{"--vector: the zero vector cannot be drawn as v_i"};
    }
    out.vector = *v;
  }
  if (given(meshOption_)) {
    out.mesh = mesh_;
  }
  Result<RotationOverrides> rotation = rotation_.overrides();
  if (!rotation) {
    return rotation.error();
  }
  out.rotation = std::move(rotation).value();
  if (given(manifestOption_)) {
    if (Result<bool> ok = checkOutputFolder("--manifest", manifest_); !ok) {
      return ok.error();
    }
    out.manifest = manifest_;
  }
  return out;
}

Result<ResolvedScene> FigureFlags::resolve(MeshStore& meshes) const {
  std::optional<SceneFile> scene;
  if (sceneOption_->count() > 0) {
    if (!confine_.empty() && !std::filesystem::is_directory(confine_)) {
      return Error{"--confine: " + confine_ + ": not a folder"};
    }
    Result<SceneFile> loaded = loadSceneFile(scene_, confine_);
    if (!loaded) {
      return Error{"--scene: " + loaded.error().message};
    }
    scene = std::move(loaded).value();
  }
  Result<Overrides> given = overrides();
  if (!given) {
    return given.error();
  }
  Result<ResolvedScene> resolved = resolveScene(scene ? &*scene : nullptr, *given, meshes);
  // What is wrong in the file is said of --scene (its messages begin with the file's name).
  if (!resolved && scene && resolved.error().message.rfind(scene->name + ": ", 0) == 0) {
    return Error{"--scene: " + resolved.error().message};
  }
  return resolved;
}

int fail(const std::string& message) {
  std::cerr << "rotviz: " << terminalSafe(message) << "\n";
  return 2;
}

}  // namespace rotviz::cli
