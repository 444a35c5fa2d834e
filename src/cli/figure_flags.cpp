#include "figure_flags.hpp"

#include <filesystem>
#include <iostream>
#include <string_view>

#include "environment.hpp"
#include "rotviz/pipeline/override_flags.hpp"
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
  app.add_flag("--raw-tex", rawTex_,
               "hand the scene's TeX (a label's \"tex\") to --latex and --overlay unchecked, not "
               "held to the math subset of docs/scene-format.md: for your own scenes only")
      ->needs(sceneOption_)
      ->excludes("--confine");
  app.add_flag("--print-scene", printScene,
               "print the scene as resolved (defaults filled, rotations decomposed) as JSON, "
               "and render nothing");
  sizeOption_ = app.add_option("--size", size_,
                               "image size (default " + defaultSize + "; each side at most " +
                                   std::to_string(kMaxImageSide) + ", at most " +
                                   std::to_string(render::kMaxImagePixels) + " pixels = 64 Mpixel)")
                    ->type_name("WxH");
  // The flags that set a scene's values, from the pipeline's table (texts_ holds each value
  // given; std::map keeps its elements where they are).
  for (const OverrideFlag& flag : overrideFlags()) {
    if (std::string_view(flag.name) == "--margin") {
      cropOption_ =
          app.add_flag("--crop,!--no-crop", crop_,
                       "a PDF or SVG page cropped to what it draws, with --margin round it, and a "
                       "PNG at --width as high as its figure (default; --no-crop: the whole "
                       "--size, or the width's share of it)");
    }
    CLI::Option* added =
        flag.value == nullptr
            ? app.add_flag(flag.name, flag.help)
            : app.add_option(flag.name, texts_[flag.name], flag.help)->type_name(flag.value);
    options_.emplace_back(flag.name, added);
  }
  option("--width")->excludes(sizeOption_);
  option("--height")->needs(option("--width"));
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
  if (CLI::Option* margin = option("--margin"); margin != nullptr && margin->count() > 0) {
    return "--margin";
  }
  if (cropOption_ != nullptr && cropOption_->count() > 0) {
    return crop_ ? "--crop" : "--no-crop";
  }
  return {};
}

std::vector<std::string> FigureFlags::inputFiles() const {
  std::vector<std::string> files;
  if (!scene_.empty()) {
    files.push_back(scene_);
  }
  if (const auto mesh = texts_.find("--mesh"); mesh != texts_.end() && !mesh->second.empty()) {
    files.push_back(mesh->second);
  }
  return files;
}

CLI::Option* FigureFlags::option(std::string_view name) const {
  for (const auto& [flag, option] : options_) {
    if (flag == name) {
      return option;
    }
  }
  return nullptr;
}

Result<Overrides> FigureFlags::overrides() const {
  Overrides out;
  Result<std::pair<int, int>> size = parseImageSize(size_);  // the default when not given
  if (!size) {
    return withContext("--size", size.error());
  }
  if (sizeOption_->count() > 0) {
    std::tie(out.image.width, out.image.height) = *size;
  } else {
    out.defaultSize = *size;
  }
  if (cropOption_->count() > 0) {
    out.image.crop = crop_;
  }
  for (const auto& [flag, option] : options_) {
    if (option->count() > 0) {
      const auto text = texts_.find(flag);
      ROTVIZ_TRY(applyOverrideFlag(out, flag, text != texts_.end() ? text->second : "true"));
    }
  }
  Result<RotationOverrides> rotation = rotation_.overrides();
  if (!rotation) {
    return rotation.error();
  }
  out.rotation = std::move(rotation).value();
  return out;
}

Result<ResolvedScene> FigureFlags::resolve(MeshStore& meshes) const {
  std::optional<SceneFile> scene;
  if (sceneOption_->count() > 0) {
    if (!confine_.empty() && !std::filesystem::is_directory(confine_)) {
      return withContext("--confine", Error{confine_ + ": not a folder"});
    }
    Result<SceneFile> loaded = loadSceneFile(scene_, SceneTrust{confine_, rawTex_});
    if (!loaded) {
      return withContext("--scene", loaded.error());
    }
    scene = std::move(loaded).value();
  }
  ROTVIZ_TRY_ASSIGN(Overrides given, overrides());
  ROTVIZ_TRY_ASSIGN(std::optional<long long> creationTime, creationTimeFromEnvironment());
  Result<ResolvedScene> resolved = resolveScene(scene ? &*scene : nullptr, given, meshes);
  // What is wrong in the file is said of --scene (its messages begin with the file's name).
  if (!resolved && scene && resolved.error().outermost() == scene->name) {
    return withContext("--scene", resolved.error());
  }
  if (!resolved) {
    return resolved;
  }
  ResolvedScene out = std::move(resolved).value();
  out.creationTime = creationTime;
  return out;
}

}  // namespace rotviz::cli
