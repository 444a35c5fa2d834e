#include "plan.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <tuple>

#include "draw_list.hpp"
#include "framing.hpp"
#include "label_layout.hpp"
#include "rotviz/base/limits.hpp"
#include "rotviz/scene/values.hpp"
#include "text.hpp"

namespace rotviz::render {
namespace {

// The limits on what one figure may draw, checked before anything is built for it.
Result<void> checkFigureLimits(const Figure& figure) {
  if (figure.labels.size() > kMaxFigureLabels) {
    return Error{"the figure has " + std::to_string(figure.labels.size()) +
                 " labels, more than the limit of " + std::to_string(kMaxFigureLabels)};
  }
  std::size_t triangles = 0;
  for (const MeshInstance& m : figure.meshes) {
    triangles += m.mesh ? m.mesh->triangleCount() : 0;
  }
  if (triangles > kMaxFigureTriangles) {
    return Error{"the figure draws " + std::to_string(triangles) + " mesh triangles (" +
                 std::to_string(figure.meshes.size()) +
                 " mesh instances), more than the limit of " + std::to_string(kMaxFigureTriangles)};
  }
  return {};
}

Error labelTooLong(const std::string& name, const std::string& text) {
  return Error{"the label " + name + " is " + std::to_string(characterCount(text)) +
               " characters long, more than the limit of " + std::to_string(kMaxLabelLength)};
}

// The options and frames of a sequence checked against the context's limits: the frames to
// draw (all, when `drawn` is empty) in order, each once.
Result<std::vector<int>> checkedFrames(const ContextLimits& context, int frameCount,
                                       const RenderOptions& options, std::vector<int> drawn) {
  const int maxSize = context.maxImageSize;
  if (options.width < 1 || options.height < 1 || options.width > maxSize ||
      options.height > maxSize) {
    return Error{"image size " + std::to_string(options.width) + "x" +
                 std::to_string(options.height) + " is outside 1.." + std::to_string(maxSize) +
                 " per side (the " + context.backend + " context's limit)"};
  }
  if (static_cast<long long>(options.width) * options.height > kMaxImagePixels) {
    return Error{"image size " + std::to_string(options.width) + "x" +
                 std::to_string(options.height) + " exceeds the limit of " +
                 std::to_string(kMaxImagePixels) + " pixels"};
  }
  if (options.samples < 1 || options.samples > kMaxSamples) {
    return Error{"samples must be between 1 and " + std::to_string(kMaxSamples) + ", got " +
                 std::to_string(options.samples)};
  }
  if (frameCount < 1) {
    return Error{"a sequence needs at least one frame"};
  }
  if (drawn.empty()) {
    drawn.resize(static_cast<std::size_t>(frameCount));
    std::iota(drawn.begin(), drawn.end(), 0);
  }
  std::sort(drawn.begin(), drawn.end());
  drawn.erase(std::unique(drawn.begin(), drawn.end()), drawn.end());
  if (drawn.front() < 0 || drawn.back() >= frameCount) {
    return Error{"frame " + std::to_string(drawn.front() < 0 ? drawn.front() : drawn.back()) +
                 " is outside the sequence of " + std::to_string(frameCount) + " frames"};
  }
  return drawn;
}

// The supersampling on top of the context's MSAA for more samples, as far as the size allows.
int supersampleFor(const ContextLimits& context, const RenderOptions& options, int msaa) {
  const int width = options.width;
  const int height = options.height;
  int supersample = 1;
  while (supersample * supersample * msaa < options.samples &&
         (supersample + 1) * std::max(width, height) <= context.maxImageSize &&
         static_cast<long long>(width) * height * (supersample + 1) * (supersample + 1) <=
             kMaxImagePixels) {
    ++supersample;
  }
  return supersample;
}

}  // namespace

Result<SequencePlan> planSequence(const ContextLimits& context, int frameCount,
                                  const std::function<Figure(int)>& figureAt,
                                  const std::function<Camera(int)>& cameraAt,
                                  const RenderOptions& options, std::vector<int> drawn) {
  ROTVIZ_TRY_ASSIGN(std::vector<int> checked,
                    checkedFrames(context, frameCount, options, std::move(drawn)));
  drawn = std::move(checked);
  SequencePlan plan;
  plan.options = options;
  // MSAA up to what the context has; supersampling on top for more samples.
  plan.msaa = std::min(options.samples, context.maxSamples);
  plan.supersample = supersampleFor(context, options, plan.msaa);

  // The framing sees the points and labels of the sample frames (every frame of a sequence of
  // up to kFramingSamples), each once; the atlas has the texts of every frame.
  const std::vector<int> samples = framingSamples(frameCount);
  PointSet points;
  std::vector<Eigen::Vector3d> framePoints;
  std::set<std::string> texts;
  struct LabelKey {
    std::string text;
    std::array<double, 6> where;
    bool operator<(const LabelKey& o) const {
      return std::tie(text, where) < std::tie(o.text, o.where);
    }
  };
  std::set<LabelKey> labels;
  std::size_t nextSample = 0;
  for (int k = 0; k < frameCount; ++k) {
    const Figure figure = figureAt(k);
    const bool sampled = nextSample < samples.size() && samples[nextSample] == k;
    nextSample += sampled ? 1 : 0;
    ROTVIZ_TRY(checkFigureLimits(figure));
    for (const Label& l : figure.labels) {
      if (characterCount(l.text) > kMaxLabelLength) {
        return labelTooLong(l.name, l.text);
      }
      texts.insert(l.text);
      if (sampled) {
        labels.insert(LabelKey{l.text,
                               {l.anchor.x(), l.anchor.y(), l.anchor.z(), l.awayFrom.x(),
                                l.awayFrom.y(), l.awayFrom.z()}});
      }
    }
    if (sampled) {
      framePoints.clear();
      collectPoints(figure, framePoints);
      points.add(framePoints);
    }
  }
  // One atlas for the labels of all frames.
  Result<TextAtlas> atlas =
      TextAtlas::build(std::vector<std::string>(texts.begin(), texts.end()),
                       static_cast<float>(labelPixels(options) * plan.supersample));
  if (!atlas) {
    return atlas.error();
  }
  plan.atlas = std::make_shared<const TextAtlas>(std::move(atlas).value());
  std::map<std::string, LaidOutLabel> layouts;
  for (const LabelKey& key : labels) {
    if (!layouts.contains(key.text)) {
      layouts.emplace(key.text, layoutInPixels(*plan.atlas, key.text, plan.supersample));
    }
  }
  std::vector<LabelExtent> extents;
  extents.reserve(labels.size());
  for (const LabelKey& key : labels) {
    extents.push_back(LabelExtent{Eigen::Vector3d(key.where[0], key.where[1], key.where[2]),
                                  Eigen::Vector3d(key.where[3], key.where[4], key.where[5]),
                                  &layouts.at(key.text)});
  }
  const Scene3d scene = sceneBounds(points.take(), std::move(extents));

  // One camera fit for a fixed camera; for a moving one (an orbit) a fit per sample frame, all
  // at the largest distance, so that the figure keeps its size.
  const double fontPx = labelPixels(options);
  const Camera first = cameraAt(0);
  bool fixed = true;
  for (int k = 1; k < frameCount && fixed; ++k) {
    fixed = sameCamera(cameraAt(k), first);
  }
  if (fixed) {
    plan.framings.push_back(
        first.eye ? explicitFraming(scene, options, first)
                  : framingFor(fitCamera(scene, options, first, fontPx), scene, options, first));
    return plan;
  }
  plan.frames = drawn;
  plan.framings.reserve(drawn.size());
  if (first.eye) {
    for (const int k : drawn) {
      plan.framings.push_back(explicitFraming(scene, options, cameraAt(k)));
    }
    return plan;
  }
  std::vector<CameraFit> fits;
  fits.reserve(samples.size());
  double distance = 0.0;
  double halfHeight = 0.0;
  for (const int k : samples) {
    fits.push_back(fitCamera(scene, options, cameraAt(k), fontPx));
    distance = std::max(distance, fits.back().distance);
    halfHeight = std::max(halfHeight, fits.back().halfHeight);
  }
  for (const int k : drawn) {
    // A sample frame's own fit; between two sample frames the target moves on a straight line.
    const std::size_t after = static_cast<std::size_t>(
        std::lower_bound(samples.begin(), samples.end(), k) - samples.begin());
    CameraFit fit = fits[after];
    if (samples[after] != k) {
      const CameraFit& before = fits[after - 1];
      const double w = static_cast<double>(k - samples[after - 1]) /
                       static_cast<double>(samples[after] - samples[after - 1]);
      fit.target = (1.0 - w) * before.target + w * fit.target;
    }
    fit.distance = distance;
    fit.halfHeight = halfHeight;
    plan.framings.push_back(framingFor(fit, scene, options, cameraAt(k)));
  }
  return plan;
}

double fittedTitlePx(const std::string& text, int width, double fontPx) {
  return titleFontPx(text, width, fontPx);
}

namespace {

// `use` of the figure's draw list as a still of options' size lays it out, GL-free (no context's
// limits but the largest side any backend draws), while its plan lives (the list points into
// it); `fallback` when the figure cannot be planned.
template <typename T, typename Use>
T withMeasuredDrawList(const Figure& figure, const RenderOptions& options, T fallback, Use&& use) {
  const ContextLimits limits{kMaxImageSide, kMaxSamples, "measure"};
  Result<SequencePlan> plan = planSequence(
      limits, 1, [&](int) { return figure; }, [&](int) { return options.camera; }, options, {});
  if (!plan) {
    return fallback;
  }
  return use(buildDrawList(figure, *plan, 0));
}

// What contentBox says, of a draw list of the figure.
Eigen::AlignedBox2d boxOf(const DrawList& list, const Figure& figure,
                          const RenderOptions& options) {
  const Eigen::Matrix4d clipFromWorld = list.framing->projection * list.framing->view;
  Eigen::AlignedBox2d box;
  const auto add = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector4d clip = clipFromWorld * p.homogeneous();
    if (clip.w() > 0.0) {
      box.extend(toPixel(clip.head<3>() / clip.w(), options.width, options.height));
    }
  };
  std::vector<Eigen::Vector3d> points;
  for (const MeshInstance& m : figure.meshes) {
    // The body's own vertices, not its box's corners (every one up to 200,000, then a spread).
    const std::size_t count = m.mesh ? m.mesh->positions.size() : 0;
    const std::size_t step = std::max<std::size_t>(1, count / 200'000);
    for (std::size_t k = 0; k < count; k += step) {
      add(m.transform * m.mesh->positions[k].cast<double>());
    }
  }
  Figure bare = figure;
  bare.meshes.clear();
  collectPoints(bare, points);
  for (const Eigen::Vector3d& p : points) {
    add(p);
  }
  for (const PlacedLabel& label : list.labels) {
    box.extend(label.box.head<2>()).extend(label.box.head<2>() + label.box.tail<2>());
  }
  return box;
}

}  // namespace

Eigen::AlignedBox2d contentBox(const Figure& figure, const RenderOptions& options) {
  return withMeasuredDrawList(figure, options, Eigen::AlignedBox2d(),
                              [&](const DrawList& list) { return boxOf(list, figure, options); });
}

double labelShare(const Figure& figure, const RenderOptions& options) {
  if (options.width <= 0 || options.height <= 0) {
    return 0.0;
  }
  return withMeasuredDrawList(figure, options, 0.0, [&](const DrawList& list) {
    double area = 0.0;
    for (const PlacedLabel& label : list.labels) {
      if (label.label->drawn && label.box.allFinite()) {
        area += label.box[2] * label.box[3];
      }
    }
    return area / (static_cast<double>(options.width) * options.height);
  });
}

}  // namespace rotviz::render
