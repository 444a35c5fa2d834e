// The flags `render` and `animate` share (README.md): the rotation, the image (size, samples,
// background, compression), the camera (view, projection), what is drawn (mesh, labels, the
// vector) and the manifest, turned into the pipeline's Overrides of a scene.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotation_options.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/options.hpp"

namespace rotviz::cli {

class FigureFlags {
 public:
  // Registers the flags; `defaultSize` is the --size default ("1600x1200" for render).
  void addTo(CLI::App& app, const std::string& defaultSize);

  // The scene of --scene (or none) with the flags over it, its meshes read through `meshes`.
  // Every value checked; the error names the flag, or --scene and the file's key.
  [[nodiscard]] Result<ResolvedScene> resolve(MeshStore& meshes) const;
  // The flags given, as overrides of a scene; the error names the flag.
  [[nodiscard]] Result<Overrides> overrides() const;
  // The flag of a vector page's crop given (--crop, --no-crop or --margin), or empty.
  [[nodiscard]] std::string cropFlag() const;
  // The files the flags name to read (--scene, --mesh), for --watch.
  [[nodiscard]] std::vector<std::string> inputFiles() const;

  bool verbose = false;
  bool printScene = false;
  std::string backend;  // --backend, empty when not given

 private:
  // The option of a flag of the pipeline's table (overrideFlags), or null.
  [[nodiscard]] CLI::Option* option(std::string_view name) const;

  RotationOptions rotation_;
  std::string size_;
  CLI::Option* sizeOption_ = nullptr;
  bool crop_ = true;
  CLI::Option* cropOption_ = nullptr;
  // The table's flags: each one's value as given (a switch has none), and its option.
  std::map<std::string, std::string> texts_;
  std::vector<std::pair<std::string, CLI::Option*>> options_;
  std::string scene_;
  std::string confine_;  // --confine: where the scene's files must lie
  bool rawTex_ = false;  // --raw-tex: the scene's TeX unchecked (not with --confine)
  CLI::Option* sceneOption_ = nullptr;
};

// --backend, on every command that draws.
void addBackendFlag(CLI::App& app, std::string& backend);

}  // namespace rotviz::cli
