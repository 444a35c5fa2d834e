// An animation as it is drawn: its values (a scene's, with overrides), how its frames are put
// together (one figure, a titled figure under its band, or a grid of panels), each part planned
// over the sequence, and the frames drawn, fingerprinted and written as PNGs on worker threads,
// with the manifest of what was drawn. `rotviz animate` draws through it.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/image/image.hpp"
#include "rotviz/pipeline/frames.hpp"
#include "rotviz/pipeline/panels.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/render/context.hpp"
#include "rotviz/render/renderer.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/options.hpp"

namespace rotviz {

// The animation's values, each an override's, else the scene file's, else the default.
struct AnimationValues {
  Timeline timeline;
  double fps = option::kFps.fallback;
  double orbitDeg = option::kOrbit.fallback;
};
// What the caller sets over a scene's animation (the flags --frames, --fps, …).
using AnimationOverrides = Settings::Animation;
// Errors name the option's flag (--frames, --fps).
Result<AnimationValues> resolveAnimation(const SceneFile::Animation& file,
                                         const AnimationOverrides& overrides);
// The values as a scene file's animation, for printScene.
SceneFile::Animation animationOf(const AnimationValues& values);

// Outputs never overwrite inputs or frames: the manifest (in.manifest) and `video` are neither
// a frame of the sequence (of `total`) or, with `latex`, a frame's NAME_tex, nor the scene or the
// mesh, nor each other; no frame (nor its NAME_tex) is the scene or a file the scene reads.
// Errors name both files.
Result<void> checkSequenceOutputs(const ResolvedScene& in, const FramePattern& pattern, int total,
                                  const std::string& video, bool latex = false);

// The camera of frame `k`: turned by the orbit so far about the vertical (an explicit camera
// about the vertical through its target).
render::Camera cameraAt(const render::Camera& camera, const AnimationValues& values, int k);

// One figure of a frame: the whole frame, or a panel of a multi-panel scene.
struct FramePart {
  ResolvedScene in;     // sized to `box`
  Eigen::Vector4i box;  // where it goes in the frame: x, y, w, h
  std::optional<render::SequencePlan> plan;
};

// How the frames are put together: one part filling the frame (drawn straight into it), or
// parts pasted into a backdrop that holds the background and the titles (a titled scene: the
// title's band over the figure, as a still draws it; a multi-panel scene: its grid).
struct FrameLayout {
  std::vector<FramePart> parts;
  image::Image backdrop;          // empty: one part fills the frame
  int titleHeight = 0;            // a titled single figure's band
  std::optional<PanelGrid> grid;  // a multi-panel scene's (none for one figure)

  [[nodiscard]] int width(const ResolvedScene& in) const;  // of a whole frame
  [[nodiscard]] int height(const ResolvedScene& in) const;
};
Result<FrameLayout> frameLayout(const ResolvedScene& in, render::Renderer& renderer);

// Plans every part over the sequence of `total` frames, framed to fit `frames` (the ones this
// run draws).
Result<void> planParts(FrameLayout& layout, const ResolvedScene& in, const AnimationValues& values,
                       render::Renderer& renderer, const std::vector<int>& frames);

// What a frame's PNG says of how it was made: the stack, the inputs, the frame.
std::vector<std::pair<std::string, std::string>> frameFingerprint(const render::GlContext& context,
                                                                  const std::string& inputs,
                                                                  const AnimationValues& values,
                                                                  int k);

// A frame's cameras and anchors, for the manifest (anchors in the whole frame's pixels).
struct ManifestPart {
  Eigen::Matrix4d view;
  Eigen::Matrix4d projection;
  std::map<std::string, render::Anchor> anchors;
};
struct ManifestFrame {
  int index;
  double t;
  std::string file;
  std::vector<ManifestPart> parts;
};
std::string sequenceManifest(const std::string& pattern, const ResolvedScene& in,
                             const AnimationValues& values, const FrameLayout& layout,
                             const std::vector<ManifestFrame>& frames);

// Frame `k` of the planned layout drawn into `frame` (a multi-part frame's parts drawn into
// `scratch` and pasted into the backdrop), with its pixels per inch; each part's cameras and
// anchors, for the manifest. The frames that drawFrames writes, for a caller that keeps them.
Result<std::vector<ManifestPart>> drawFrame(const FrameLayout& layout, const ResolvedScene& in,
                                            const AnimationValues& values, int k,
                                            render::Renderer& renderer,
                                            render::RenderedImage& frame,
                                            render::RenderedImage& scratch);

// Draws `frames` of the planned layout and writes each as pattern.name(k), encoded on
// `workers` threads while the next renders; `progress` is told how many are written. On the
// first failure the frames before it are complete and nothing after it is written.
struct DrawnFrames {
  int written = 0;
  Result<void> outcome;                 // an error: the first frame in order that failed
  std::vector<ManifestFrame> manifest;  // when asked for
};
// What a run of frames draws, and where: the planned layout, the scene and its timeline, the
// frames in order and their files' pattern; the manifest's entries when asked for, and
// `progress` told how many are written.
struct FrameRun {
  const FrameLayout& layout;
  const ResolvedScene& in;
  const AnimationValues& values;
  const std::vector<int>& frames;
  const FramePattern& pattern;
  bool withManifest = false;
  std::function<void(int)> progress = [](int) {};
};
// A PNG frame's text chunks: the inputs' fingerprint that --resume reads back.
using FrameFingerprint = std::function<std::vector<std::pair<std::string, std::string>>(int)>;
DrawnFrames drawFrames(const FrameRun& run, render::Renderer& renderer,
                       const FrameFingerprint& fingerprint);

// The same frames as PDF or SVG pages (`format`), each the whole frame (not cropped, so that
// every page has one size), framed by the parts' plans exactly as the PNG frames are, with the
// titles as text; written as pattern.name(k), each atomically, on worker threads (on this one,
// with `renderer` drawing a raster layer into each, when a body is too detailed for polygons:
// render::kMaxVectorMeshTriangles). With `latex` (PDF pages) each page leaves its labels and
// titles out, and NAME_tex beside it (f_0001.pdf_tex) puts them back as LaTeX, as render's
// --latex does; the two are written together, both or neither. A failure stops the run: the
// frames written are complete (`written` of them), and the error is the earliest frame's that
// failed.
DrawnFrames drawVectorFrames(const FrameRun& run, render::VectorFormat format,
                             render::Renderer* renderer = nullptr, bool latex = false);

}  // namespace rotviz
