// The library's entry point: a resolved scene (or a scene file with overrides) drawn into an
// image with its PNG fingerprint and its manifest. The CLI's render and batch, and any program
// that links rotviz::pipeline, draw through it.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/latex.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/render/web.hpp"
#include "rotviz/scene/json_writer.hpp"

namespace rotviz {

// The GL context and a renderer on it (the renderer is destroyed first).
struct GlStack {
  std::unique_ptr<render::GlContext> context;
  std::unique_ptr<render::Renderer> renderer;
};
Result<GlStack> createGlStack(render::Backend backend = render::Backend::Auto);

// The backend `--backend` names, or the settings' (render::defaultBackend: the CLI's
// ROTVIZ_BACKEND) when the flag is empty (Auto when both are); the error names whichever was
// wrong.
Result<render::Backend> chooseBackend(const std::string& flag);
// One line for --verbose: the backend and its device, GL_RENDERER, GL_VERSION and limits.
std::string describeContext(const render::GlContext& context);

// The still of a scene (its panels, if it has them), with its PNG fingerprint, and the
// manifest's JSON naming `file` (the name the image will be written under).
// With `texLabels` (--overlay), the labels are left out of the image (their places stay as they
// are) and come back as TeX in `texLabels`, for tikzPicture (pipeline/latex.hpp).
// The height at which a scene drawn in.render.width pixels wide fills its width and its height
// alike (a figure: the fit's margin round it on every side; a grid of panels or a titled figure:
// as much empty across as down): what a PNG still drawn at a physical width without a height
// (ResolvedScene::heightFollows) is drawn at. GL-free.
int followedHeight(const ResolvedScene& in);

// A warning for each figure (the scene's, or each panel's) whose labels cover more of it than
// kCrowdedLabelShare at the size it is drawn at: too narrow a --width for labels of their size
// in points, which then land on the bodies and on one another. GL-free.
inline constexpr double kCrowdedLabelShare = 0.16;
std::vector<std::string> crowdedLabelWarnings(const ResolvedScene& in);

// What render, animate and batch warn of for a scene, each line without "rotviz: warning: ":
// sceneWarnings, and at a physical width (--width, image.width) crowdedLabelWarnings.
std::vector<std::string> figureWarnings(const ResolvedScene& in);

struct RenderedScene {
  image::Image image;
  std::string manifest;
  int samples = 1;  // samples per pixel as drawn (the fewest of the panels)
  std::vector<TexLabel> texLabels{};
};
Result<RenderedScene> renderScene(const ResolvedScene& in, render::Renderer& renderer,
                                  const render::GlContext& context, const std::string& file,
                                  bool texLabels = false);

// The still of a scene as a PDF or SVG file (render::renderVectorPage), with the manifest that the
// PNG of the same scene has (pixels of an image of its --size); panels and titles as the PNG
// lays them out.
// With `latex`, the labels are left out of the file (their places stay as they are) and `tex`
// is the .pdf_tex picture that puts them back as TeX (pipeline/latex.hpp).
// The page is cropped to what it draws unless in.crop is false (ResolvedScene::crop); `crop` is
// the page in the pixels of the uncropped figure (x, y, w, h), and the manifest and `tex` are in
// the page's own pixels.
struct RenderedVector {
  std::string bytes;
  std::string manifest;
  std::string tex;
  std::size_t polygons = 0;
  Eigen::Vector4i crop = Eigen::Vector4i::Zero();
  Eigen::Vector4i content = Eigen::Vector4i::Zero();  // what it draws, in the same pixels
};
// A body of more than render::kMaxVectorMeshTriangles triangles is drawn in a raster layer by
// `renderer` (its context current); when it is null, a context is made for the call, and after
// it none is current.
Result<RenderedVector> renderSceneVector(const ResolvedScene& in, const std::string& file,
                                         render::VectorFormat format, bool latex = false,
                                         render::Renderer* renderer = nullptr);

// The still of a scene as a web page (render::writeHtmlPage: the figure, its labels and the
// motion of `rotviz animate` on a slider) or a glTF binary (render::writeGlb), GL-free; a scene
// of panels is refused (the error names -o and `file`).
Result<std::string> renderSceneWeb(const ResolvedScene& in, render::WebFormat format,
                                   const std::string& file);

// The same from a scene file, read (trusted as `trust` says) and resolved with `overrides`, its
// meshes read through `meshes`.
Result<RenderedScene> renderSceneFile(const std::string& path, const Overrides& overrides,
                                      GlStack& gl, MeshStore& meshes, const std::string& file,
                                      const SceneTrust& trust = {});

// A warning when fewer samples per pixel were drawn than asked (the context's MSAA and the
// pixel limit on supersampling cap them); empty when as asked.
std::string samplesWarning(int asked, int drawn, int width, int height);

// The PNG tEXt fingerprint (docs/architecture.md): the rotviz version, the GL stack and
// `inputs` (inputsHash; for a frame, hashed again with `extra`, what only the frame decides),
// so that a diff against a golden can tell a changed scene from a changed Mesa.
std::vector<std::pair<std::string, std::string>> stackFingerprint(const render::GlContext& context,
                                                                  const std::string& inputs,
                                                                  const std::string& extra = "");

// The manifest's anchors object: name → {world, pixel, visible[, text_box]}.
void writeAnchors(JsonWriter& json, const std::map<std::string, render::Anchor>& anchors);

}  // namespace rotviz
