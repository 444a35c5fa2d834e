// The flags `render` and `animate` share (DESIGN.md): the rotation, the image (size, samples,
// background, compression), the camera (view, projection), what is drawn (mesh, labels, the
// vector) and the manifest; and what both do with them: the stack fingerprint of the PNGs, the
// anchors of the manifest, the checks on output folders.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "json_writer.hpp"
#include "rotation_options.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/scene/figure.hpp"
#include "rotviz/scene/scene_file.hpp"

namespace rotviz::cli {

class FigureFlags {
 public:
  // Registers the flags; `defaultSize` is the --size default ("1600x1200" for render).
  void addTo(CLI::App& app, const std::string& defaultSize);

  struct Resolved {
    RotationOptions::Resolved rotation;
    render::RenderOptions render;
    FigureOptions figure;
    image::PngCompression compression = image::PngCompression::Default;
    bool compressionGiven = false;   // by a flag or the scene
    std::string manifest;            // empty: none
    std::optional<SceneFile> scene;  // --scene, validated
    std::string backgroundText;      // as given, for --print-scene
    double lineWidth = 1.0;          // style.line_width
  };
  // Every value checked; the error names the flag.
  // `preloaded` stands for --scene (a panel of a scene, an entry of a batch).
  [[nodiscard]] Result<Resolved> resolve(const SceneFile* preloaded = nullptr) const;

  bool verbose = false;
  bool printScene = false;

 private:
  RotationOptions rotation_;
  std::string size_;
  int samples_ = 4;
  std::string background_ = "white";
  std::string view_;
  bool ortho_ = false;
  std::string mesh_;
  bool noMesh_ = false;
  bool noLabels_ = false;
  std::string vector_;
  std::string manifest_;
  double fontScale_ = 1.0;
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
  CLI::Option* fontScaleOption_ = nullptr;
  CLI::Option* sceneOption_ = nullptr;
  CLI::Option* themeOption_ = nullptr;
};

// The GL context and a renderer on it (the renderer is destroyed first).
struct GlStack {
  std::unique_ptr<render::GlContext> context;
  std::unique_ptr<render::Renderer> renderer;
};
Result<GlStack> createGlStack();

// The still figure: the rotation's (unless the scene says "figure": "none") with the scene's
// objects, those with "transform": "T" carried by T.
Figure sceneFigure(const FigureFlags::Resolved& in);
// Frame t of the animation: the rotation's frame and the objects, "T" ones at the pose P(t).
Figure sceneFrame(const FigureFlags::Resolved& in, double t);

// How a printed scene names its meshes: by absolute path (--print-scene: a file that loads
// again), or by a hash of their vertices and triangles (the inputs fingerprint: the same
// picture gets the same hash wherever its files are).
enum class MeshNames { Path, Content };

// The scene as resolved (defaults filled, rotations decomposed to axis and angle) as JSON that
// loads again to the same picture; `animation` holds the animation's values. A multi-panel
// scene prints each panel resolved (with what it takes from the top level).
Result<std::string> resolvedSceneJson(const FigureFlags::Resolved& in,
                                      const SceneFile::Animation& animation,
                                      MeshNames meshNames = MeshNames::Path);

// The hash of the PNG fingerprint's rotviz-inputs: of the scene printed by resolvedSceneJson
// (meshes by content, animation values at their defaults: a frame adds its own), so that
// every value that decides the picture is in it by construction. Computed once per run.
Result<std::string> inputsHash(const FigureFlags::Resolved& in);

// Panel `index` of in.scene as it is drawn: panelScene's keys, the whole figure's samples and
// background, its theme and font scale unless the panel gives its own. Errors name the panel.
Result<FigureFlags::Resolved> resolvePanel(const FigureFlags::Resolved& in, std::size_t index);

// The folder of an output path must exist, and the path must not be a folder, before any work
// is done. `flag` names the option in the message.
Result<bool> checkOutputFolder(const std::string& flag, const std::string& path);
// Whether two paths name one file: the same device and inode when both exist, else the same
// path once made absolute and normal (symlinks of existing folders followed).
bool sameFile(const std::string& a, const std::string& b);

// An output must not overwrite an input or another output (issue 17.12): the error names both.
Result<bool> checkNotSame(const std::string& outputFlag, const std::string& output,
                          const std::string& otherFlag, const std::string& other);

// The same for an image: also its name must be of a format rotviz writes (image::
// checkImageFileName), so that nothing is rendered for a file that cannot be written.
Result<bool> checkImageOutput(const std::string& flag, const std::string& path);

// The PNG tEXt fingerprint (DESIGN.md, determinism): the rotviz version, the GL stack and
// `inputs` (inputsHash; for a frame, hashed again with `extra`, what only the frame decides),
// so that a diff against a golden can tell a changed scene from a changed Mesa.
std::vector<std::pair<std::string, std::string>> stackFingerprint(const render::GlContext& context,
                                                                  const std::string& inputs,
                                                                  const std::string& extra = "");

// The manifest's anchors object: name → {world, pixel, visible[, text_box]}.
void writeAnchors(JsonWriter& json, const std::map<std::string, render::Anchor>& anchors);

// "rotviz: MESSAGE" on stderr, made terminalSafe; returns exit status 2.
int fail(const std::string& message);

}  // namespace rotviz::cli
