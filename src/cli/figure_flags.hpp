// The flags `render` and `animate` share (DESIGN.md): the rotation, the image (size, samples,
// background, compression), the camera (view, projection), what is drawn (mesh, labels, the
// vector) and the manifest, turned into the pipeline's Overrides of a scene.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rotation_options.hpp"
#include "rotviz/pipeline/json_writer.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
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
  RotationOptions rotation_;
  std::string size_;
  std::string width_;   // --width, a length
  std::string height_;  // --height
  double dpi_ = option::kDpi.fallback;
  std::string fontSize_;  // --font-size, a length
  CLI::Option* widthOption_ = nullptr;
  CLI::Option* heightOption_ = nullptr;
  CLI::Option* dpiOption_ = nullptr;
  CLI::Option* fontSizeOption_ = nullptr;
  bool crop_ = true;
  std::string cropMargin_;  // --margin, a length
  CLI::Option* cropOption_ = nullptr;
  CLI::Option* cropMarginOption_ = nullptr;
  int samples_ = static_cast<int>(option::kSamples.fallback);
  std::string background_ = "white";
  std::string view_;
  bool ortho_ = false;
  std::string mesh_;
  bool noMesh_ = false;
  bool noLabels_ = false;
  std::string steps_;
  std::string meshFit_;
  std::string meshUp_;
  double meshScale_ = option::kMeshScale.fallback;
  CLI::Option* meshFitOption_ = nullptr;
  CLI::Option* meshUpOption_ = nullptr;
  CLI::Option* meshScaleOption_ = nullptr;
  std::string vector_;
  std::string manifest_;
  double fontScale_ = option::kFontScale.fallback;
  std::string compression_ = "default";
  std::string scene_;
  std::string confine_;  // --confine: where the scene's files must lie
  std::string theme_;
  CLI::Option* meshOption_ = nullptr;
  CLI::Option* vectorOption_ = nullptr;
  CLI::Option* viewOption_ = nullptr;
  CLI::Option* manifestOption_ = nullptr;
  CLI::Option* compressionOption_ = nullptr;
  CLI::Option* sizeOption_ = nullptr;
  CLI::Option* samplesOption_ = nullptr;
  CLI::Option* backgroundOption_ = nullptr;
  CLI::Option* orthoOption_ = nullptr;
  CLI::Option* noMeshOption_ = nullptr;
  CLI::Option* noLabelsOption_ = nullptr;
  CLI::Option* stepsOption_ = nullptr;
  CLI::Option* fontScaleOption_ = nullptr;
  CLI::Option* sceneOption_ = nullptr;
  CLI::Option* themeOption_ = nullptr;
};

// --backend, on every command that draws.
void addBackendFlag(CLI::App& app, std::string& backend);

// "rotviz: MESSAGE" on stderr, made terminalSafe; returns exit status 2.
int fail(const std::string& message);

}  // namespace rotviz::cli
