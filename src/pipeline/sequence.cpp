#include "rotviz/pipeline/sequence.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>

#include "rotviz/pipeline/latex.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/options.hpp"

namespace rotviz {
namespace {

// Frames rendered on this thread are encoded and written on worker threads while the next one
// renders. Image buffers go round between the two (fresh pages are slow to touch): at most
// `buffers` frames are in flight. The first write error stops the run.
class FrameWriter {
 public:
  FrameWriter(int workers, int buffers, image::PngCompression compression)
      : compression_(compression) {
    for (int k = 0; k < buffers; ++k) {
      free_.push_back(std::make_unique<render::RenderedImage>());
    }
    for (int k = 0; k < workers; ++k) {
      threads_.emplace_back([this] { work(); });
    }
  }
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  ~FrameWriter() { finish(); }

  // A buffer to render into; waits while all are in flight.
  std::unique_ptr<render::RenderedImage> take() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !free_.empty(); });
    std::unique_ptr<render::RenderedImage> buffer = std::move(free_.back());
    free_.pop_back();
    return buffer;
  }

  void write(int index, std::unique_ptr<render::RenderedImage> frame, std::string path) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(Job{index, std::move(frame), std::move(path)});
    }
    changed_.notify_all();
  }

  // Waits for the frames queued so far to be written, then stops the workers.
  void finish() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    for (std::thread& t : threads_) {
      if (t.joinable()) {
        t.join();
      }
    }
  }

  [[nodiscard]] int written() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return written_;
  }
  // The first frame in order that failed, if one has.
  [[nodiscard]] Result<void> outcome() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) {
      return {};
    }
    return *error_;
  }

 private:
  struct Job {
    int index = 0;
    std::unique_ptr<render::RenderedImage> frame;
    std::string path;
  };

  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) {
          return;
        }
        job = std::move(jobs_.front());
        jobs_.pop_front();
        if (error_ && job.index > errorIndex_) {
          free_.push_back(std::move(job.frame));  // after a failure, nothing more is written
          changed_.notify_all();
          continue;
        }
      }
      const Result<void> status = image::writePng(job.frame->image, job.path, compression_);
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        // The first frame in order that failed (workers finish out of order).
        if (!status && (!error_ || job.index < errorIndex_)) {
          error_ = withContext("frame " + std::to_string(job.index), status.error());
          errorIndex_ = job.index;
        } else if (status) {
          ++written_;
        }
        free_.push_back(std::move(job.frame));
      }
      changed_.notify_all();
    }
  }

  image::PngCompression compression_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::unique_ptr<render::RenderedImage>> free_;
  std::deque<Job> jobs_;
  std::vector<std::thread> threads_;
  bool stopping_ = false;
  int written_ = 0;
  std::optional<Error> error_;
  int errorIndex_ = 0;
};

// A frame's page, written atomically; with `latex` its NAME_tex too, the page's labels and
// titles as LaTeX (the page is the whole frame, not cropped), both or neither.
Result<void> writePage(const std::string& file, const render::VectorPage& page,
                       const std::vector<render::VectorPanel>& panels,
                       const std::vector<render::VectorTitle>& titles, bool latex) {
  if (!latex) {
    return image::writeFileAtomically(file, page.bytes.data(), page.bytes.size());
  }
  const std::string tex = pdfTexPicture(
      std::filesystem::path(file).filename().string(),
      static_cast<int>(std::lround(page.cropPx[2])), static_cast<int>(std::lround(page.cropPx[3])),
      page.widthPt, pageTexLabels(panels, page.figures, titles, Eigen::Vector2d::Zero()));
  return image::writeFilesAtomically(
      {image::bytesOf(file, page.bytes), image::bytesOf(file + "_tex", tex)});
}

}  // namespace

Result<AnimationValues> resolveAnimation(const SceneFile::Animation& file,
                                         const AnimationOverrides& overrides) {
  const Settings::Animation a = overlay(file, overrides);
  AnimationValues values;
  Timeline& timeline = values.timeline;
  const auto whole = [](const NumericOption& option) { return static_cast<int>(option.fallback); };
  timeline.motionFrames = a.frames.value_or(whole(option::kFrames));
  timeline.holdStart = a.holdStart.value_or(whole(option::kHoldStart));
  timeline.holdEnd = a.holdEnd.value_or(whole(option::kHoldEnd));
  timeline.loop = a.loop.value_or(false);
  timeline.easing = a.easing.value_or(Easing::Linear);
  values.fps = a.fps.value_or(option::kFps.fallback);
  values.orbitDeg = a.orbitDeg.value_or(option::kOrbit.fallback);
  for (const auto& [option, value] : {std::pair{option::kFrames, timeline.motionFrames},
                                      std::pair{option::kHoldStart, timeline.holdStart},
                                      std::pair{option::kHoldEnd, timeline.holdEnd}}) {
    if (Result<double> ok = checkRange(option, value); !ok) {
      return withContext(std::string(option.flag), ok.error());
    }
  }
  if (Result<void> ok = timeline.validate(); !ok) {
    return withContext("--frames", ok.error());
  }
  for (const auto& [option, value] :
       {std::pair{option::kFps, values.fps}, std::pair{option::kOrbit, values.orbitDeg}}) {
    if (Result<double> ok = checkRange(option, value); !ok) {
      return withContext(std::string(option.flag), ok.error());
    }
  }
  return values;
}

SceneFile::Animation animationOf(const AnimationValues& values) {
  SceneFile::Animation printed;
  printed.frames = values.timeline.motionFrames;
  printed.fps = values.fps;
  printed.holdStart = values.timeline.holdStart;
  printed.holdEnd = values.timeline.holdEnd;
  printed.easing = values.timeline.easing;
  printed.loop = values.timeline.loop;
  printed.orbitDeg = values.orbitDeg;
  return printed;
}

Result<void> checkSequenceOutputs(const ResolvedScene& in, const FramePattern& pattern, int total,
                                  const std::string& video, bool latex) {
  const auto normal = [](const std::string& path) {
    return std::filesystem::absolute(path).lexically_normal();
  };
  // No frame (nor its .pdf_tex) over the scene or a file it reads.
  FileSet inputs;
  if (in.scene) {
    inputs.add(in.scene->name, "the file of --scene");
    for (const std::string& file : filesNamed(*in.scene)) {
      inputs.add(file, "a file the scene reads");
    }
  }
  if (in.figure.mesh) {
    inputs.add(in.figure.mesh->source, "the file of --mesh");
  }
  for (int k = 0; k < total; ++k) {
    for (const std::string& frame :
         {pattern.name(k), latex ? pattern.name(k) + "_tex" : std::string()}) {
      if (const std::string* input = frame.empty() ? nullptr : inputs.find(frame)) {
        return withContext("-o", Error{"frame " + std::to_string(k) + ", " + frame + ", is " +
                                       *input + ": it would be overwritten; give another name"});
      }
    }
  }
  for (const auto& [flag, output] :
       {std::pair<std::string, std::string>{"--manifest", in.manifest}, {"--video", video}}) {
    if (output.empty()) {
      continue;
    }
    const std::filesystem::path target = normal(output);
    for (int k = 0; k < total; ++k) {
      if (normal(pattern.name(k)) == target || sameFile(output, pattern.name(k))) {
        return withContext(flag, Error{output + " is frame " + std::to_string(k) +
                                       " of -o: it would be overwritten; give another name"});
      }
      if (latex && normal(pattern.name(k) + "_tex") == target) {
        return withContext(flag,
                           Error{output + " is the LaTeX labels of frame " + std::to_string(k) +
                                 " (--latex): it would be overwritten; give another name"});
      }
    }
    for (const auto& [inFlag, input] :
         {std::pair<std::string, std::string>{"--scene", in.scene ? in.scene->name : ""},
          {"--mesh", in.figure.mesh ? in.figure.mesh->source : ""}}) {
      if (Result<void> ok = checkNotSame(flag, output, inFlag, input); !ok) {
        return ok;
      }
    }
  }
  return checkNotSame("--video", video, "--manifest", in.manifest);
}

render::Camera cameraAt(const render::Camera& start, const AnimationValues& values, int k) {
  render::Camera camera = start;
  const double orbit = values.orbitDeg * values.timeline.progress(k);
  camera.azimuthDeg += orbit;
  if (camera.eye) {
    // An explicit camera orbits about the vertical through its target.
    const Eigen::Vector3d offset = *camera.eye - camera.target;
    camera.eye =
        camera.target +
        Eigen::AngleAxisd(orbit * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()) * offset;
  }
  return camera;
}

int FrameLayout::width(const ResolvedScene& in) const {
  return backdrop.rgba.empty() ? in.render.width : backdrop.width;
}

int FrameLayout::height(const ResolvedScene& in) const {
  return backdrop.rgba.empty() ? in.render.height : backdrop.height;
}

// The parts of the frames and the backdrop they go into (see FrameLayout).
Result<FrameLayout> frameLayout(const ResolvedScene& in, render::Renderer& renderer) {
  FrameLayout layout;
  const int width = in.render.width;
  const int height = in.render.height;
  if (in.scene && !in.scene->panels.empty()) {
    Result<PanelFigure> prepared = preparePanels(in, renderer);
    if (!prepared) {
      return prepared.error();
    }
    PanelFigure figure = std::move(prepared).value();
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
      layout.parts.push_back(
          FramePart{std::move(figure.panels[i]), figure.grid.figureBox(static_cast<int>(i)), {}});
    }
    layout.backdrop = std::move(figure.backdrop);
    layout.grid = figure.grid;
    return layout;
  }
  FramePart whole{in, {0, 0, width, height}, {}};
  ROTVIZ_TRY_ASSIGN(const int band, stillTitleBand(in));
  if (band > 0) {
    Result<image::Image> text =
        renderer.renderText(in.scene->title, width, band, 0.6 * band,
                            paletteFor(in.figure.theme).arc, in.render.background);
    if (!text) {
      return ofScenePart(in, "title", text.error());
    }
    // The band over the figure's box; the box is drawn over in every frame.
    layout.backdrop = image::Image(width, height);
    paste(layout.backdrop, *text, 0, 0);
    layout.titleHeight = band;
    whole.box = {0, band, width, height - band};
    whole.in.render.height = height - band;
  }
  layout.parts.push_back(std::move(whole));
  return layout;
}

Result<void> planParts(FrameLayout& layout, const ResolvedScene& in, const AnimationValues& values,
                       render::Renderer& renderer, const std::vector<int>& frames) {
  const int total = values.timeline.totalFrames();
  for (std::size_t i = 0; i < layout.parts.size(); ++i) {
    FramePart& part = layout.parts[i];
    Result<render::SequencePlan> plan = renderer.plan(
        total, [&](int k) { return sceneFrame(part.in, values.timeline.parameter(k)); },
        [&](int k) { return cameraAt(part.in.render.camera, values, k); }, part.in.render, frames);
    if (!plan) {
      return layout.grid ? ofScenePart(in, "panels[" + std::to_string(i) + "]", plan.error())
                         : plan.error();
    }
    part.plan = std::move(plan).value();
  }
  return {};
}

std::vector<std::pair<std::string, std::string>> frameFingerprint(const render::GlContext& context,
                                                                  const std::string& inputs,
                                                                  const AnimationValues& values,
                                                                  int k) {
  char extra[160];
  std::snprintf(extra, sizeof extra, "frame %d of %d, t %.17g, orbit %.17g", k,
                values.timeline.totalFrames(), values.timeline.parameter(k), values.orbitDeg);
  return stackFingerprint(context, inputs, extra);
}

std::string sequenceManifest(const std::string& pattern, const ResolvedScene& in,
                             const AnimationValues& values, const FrameLayout& layout,
                             const std::vector<ManifestFrame>& frames) {
  const Timeline& timeline = values.timeline;
  JsonWriter json;
  json.beginObject();
  json.key("pattern").string(pattern);
  json.key("width").integer(in.render.width);
  json.key("height").integer(in.render.height);
  json.key("fps").number(values.fps);
  json.key("frame_count").integer(timeline.totalFrames());
  json.key("motion_frames").integer(timeline.motionFrames);
  json.key("hold_start").integer(timeline.holdStart);
  json.key("hold_end").integer(timeline.holdEnd);
  json.key("easing").string(timeline.easing == Easing::Smooth ? "smooth" : "linear");
  json.key("loop").boolean(timeline.loop);
  json.key("orbit_deg").number(values.orbitDeg);
  if (layout.grid) {
    writeGridTitle(json, in, *layout.grid);
    json.key("panels").beginArray();
    for (std::size_t i = 0; i < layout.parts.size(); ++i) {
      json.beginObject();
      json.key("index").integer(static_cast<long long>(i));
      json.key("title").string(in.scene->panels[i].title);
      json.key("box").vector(layout.parts[i].box.cast<double>());
      json.endObject();
    }
    json.endArray();
  } else {
    if (layout.titleHeight > 0) {
      // view and projection map onto the figure's box; anchors are in the whole frame's pixels.
      json.key("title").string(in.scene->title);
      json.key("title_box").vector(Eigen::Vector4d(0, 0, in.render.width, layout.titleHeight));
      json.key("figure_box").vector(layout.parts.front().box.cast<double>());
    }
    // The first frame's camera (every frame's, unless the camera orbits).
    json.key("view").matrixRows(frames.front().parts.front().view);
    json.key("projection").matrixRows(frames.front().parts.front().projection);
  }
  json.key("frames").beginArray();
  for (const ManifestFrame& f : frames) {
    json.beginObject();
    json.key("index").integer(f.index);
    json.key("t").number(f.t);
    json.key("file").string(f.file);
    const auto writePart = [&json](const ManifestPart& part) {
      json.key("view").matrixRows(part.view);
      json.key("projection").matrixRows(part.projection);
      json.key("anchors");
      writeAnchors(json, part.anchors);
    };
    if (layout.grid) {
      json.key("panels").beginArray();
      for (std::size_t i = 0; i < f.parts.size(); ++i) {
        json.beginObject();
        json.key("index").integer(static_cast<long long>(i));
        writePart(f.parts[i]);
        json.endObject();
      }
      json.endArray();
    } else {
      writePart(f.parts.front());
    }
    json.endObject();
  }
  json.endArray();
  json.endObject();
  return json.str() + "\n";
}

Result<std::vector<ManifestPart>> drawFrame(const FrameLayout& layout, const ResolvedScene& in,
                                            const AnimationValues& values, int k,
                                            render::Renderer& renderer,
                                            render::RenderedImage& frame,
                                            render::RenderedImage& scratch) {
  const double t = values.timeline.parameter(k);
  if (!layout.backdrop.rgba.empty()) {
    frame.image.width = layout.backdrop.width;
    frame.image.height = layout.backdrop.height;
    frame.image.rgba = layout.backdrop.rgba;  // reuses the buffer's memory once it is sized
  }
  std::vector<ManifestPart> parts;
  parts.reserve(layout.parts.size());
  for (std::size_t i = 0; i < layout.parts.size(); ++i) {
    const FramePart& part = layout.parts[i];
    render::RenderedImage& target = layout.backdrop.rgba.empty() ? frame : scratch;
    if (Result<void> ok = renderer.renderFrame(*part.plan, k, sceneFrame(part.in, t), target);
        !ok) {
      return withContext("frame " + std::to_string(k) +
                             (layout.grid ? ", panel " + std::to_string(i) : std::string()),
                         ok.error());
    }
    if (&target == &scratch) {
      paste(frame.image, scratch.image, part.box[0], part.box[1]);
    }
    parts.push_back(ManifestPart{target.view, target.projection,
                                 movedAnchors(target.anchors, part.box[0], part.box[1])});
  }
  frame.image.dpi = in.render.dpi;
  return parts;
}

DrawnFrames drawFrames(const FrameRun& run, render::Renderer& renderer,
                       const FrameFingerprint& fingerprint) {
  const auto& [layout, in, values, frames, pattern, withManifest, progress] = run;
  const int count = static_cast<int>(frames.size());
  const int workers = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1,
                                 std::max(1, std::min(8, count)));
  FrameWriter writer(workers, workers + 2, in.compression);
  DrawnFrames out;
  render::RenderedImage drawn;  // a part's picture, before it is pasted into the frame
  for (const int k : frames) {
    if (!writer.outcome()) {
      break;
    }
    std::unique_ptr<render::RenderedImage> frame = writer.take();
    ManifestFrame entry{k, values.timeline.parameter(k), pattern.name(k), {}};
    Result<std::vector<ManifestPart>> parts =
        drawFrame(layout, in, values, k, renderer, *frame, drawn);
    if (!parts) {
      out.outcome = parts.error();
      break;
    }
    if (withManifest) {
      entry.parts = std::move(parts).value();
    }
    frame->image.text = fingerprint(k);
    if (withManifest) {
      out.manifest.push_back(std::move(entry));
    }
    writer.write(k, std::move(frame), pattern.name(k));
    progress(writer.written());
  }
  writer.finish();
  out.written = writer.written();
  progress(out.written);
  if (out.outcome) {
    out.outcome = writer.outcome();
  }
  return out;
}

namespace {

// The titles the PNG frames' backdrop holds, as text (with --latex, typeset by the document as
// the labels are).
std::vector<render::VectorTitle> vectorTitles(const FrameLayout& layout, const ResolvedScene& in,
                                              bool latex) {
  std::vector<render::VectorTitle> titles;
  if (layout.grid) {
    std::vector<ResolvedScene> panels;
    for (const FramePart& part : layout.parts) {
      panels.push_back(part.in);
    }
    for (const GridTitle& t : gridTitles(in, *layout.grid, panels)) {
      titles.push_back(t.title);
    }
  } else if (layout.titleHeight > 0) {
    titles.push_back({in.scene->title, Eigen::Vector4i(0, 0, layout.width(in), layout.titleHeight),
                      0.6 * layout.titleHeight, paletteFor(in.figure.theme).arc});
  }
  for (render::VectorTitle& title : titles) {
    title.drawn = !latex;
  }
  return titles;
}

// A part with a body too detailed for polygons has a raster layer in each frame, drawn by the
// GL renderer on the calling thread (its context is current there) with the plan's framing, on
// transparent and without labels: the plan of each such part, none for the others.
Result<std::vector<std::optional<render::SequencePlan>>> rasterPlansOf(
    const FrameLayout& layout, const AnimationValues& values, bool haveRenderer) {
  std::vector<std::optional<render::SequencePlan>> plans(layout.parts.size());
  for (std::size_t p = 0; p < layout.parts.size(); ++p) {
    const FramePart& part = layout.parts[p];
    if (render::needsRasterLayer(sceneFrame(part.in, values.timeline.parameter(0)))) {
      if (!haveRenderer) {
        return Error{"PDF and SVG frames of a body of more than " +
                     std::to_string(render::kMaxVectorMeshTriangles) +
                     " triangles need a GL renderer for its raster layer"};
      }
      plans[p] = *part.plan;
      plans[p]->options.background = Color{0.0f, 0.0f, 0.0f, 0.0f};
    }
  }
  return plans;
}

}  // namespace

DrawnFrames drawVectorFrames(const FrameRun& run, render::VectorFormat format,
                             render::Renderer* renderer, bool latex) {
  // Names, not a structured binding as in drawFrames: clang before 16 cannot capture one in the
  // workers' lambdas below.
  const FrameLayout& layout = run.layout;
  const ResolvedScene& in = run.in;
  const AnimationValues& values = run.values;
  const std::vector<int>& frames = run.frames;
  const FramePattern& pattern = run.pattern;
  const bool withManifest = run.withManifest;
  const std::function<void(int)>& progress = run.progress;
  DrawnFrames out;
  const int width = layout.width(in);
  const int height = layout.height(in);
  const std::vector<render::VectorTitle> titles = vectorTitles(layout, in, latex);
  const std::string name =
      in.scene ? std::filesystem::path(in.scene->name).stem().string() : std::string("rotviz");
  Result<std::vector<std::optional<render::SequencePlan>>> planned =
      rasterPlansOf(layout, values, renderer != nullptr);
  if (!planned) {
    out.outcome = planned.error();
    return out;
  }
  const std::vector<std::optional<render::SequencePlan>>& rasterPlans = *planned;
  const bool rastered = std::any_of(rasterPlans.begin(), rasterPlans.end(),
                                    [](const auto& plan) { return plan.has_value(); });
  // Each frame's page: the sequence's size, background and creation date, its own title.
  const auto pageOptions = [&](int k) {
    render::VectorPageOptions page =
        render::VectorPageOptions::of(width, height, in.render, format);
    page.title = (in.scene && !in.scene->title.empty() ? in.scene->title : name) + ", frame " +
                 std::to_string(k);
    page.creationTime = in.creationTime;
    return page;
  };
  // Frames are drawn on worker threads, each taking the next frame not yet taken.
  const int count = static_cast<int>(frames.size());
  std::vector<std::optional<ManifestFrame>> entries(frames.size());
  std::atomic<int> next{0};
  std::mutex mutex;  // guards the rest
  int failedAt = count;
  const auto work = [&] {
    for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (i > failedAt) {
          return;
        }
      }
      const int k = frames[static_cast<std::size_t>(i)];
      const double t = values.timeline.parameter(k);
      std::vector<render::VectorPanel> panels;
      std::optional<Error> error;
      for (std::size_t p = 0; p < layout.parts.size() && !error; ++p) {
        const FramePart& part = layout.parts[p];
        render::RenderOptions options = part.in.render;
        options.camera = cameraAt(part.in.render.camera, values, k);
        panels.push_back({sceneFrame(part.in, t), options, part.box.head<2>().cast<double>(),
                          !latex, part.plan->framing(k)});
        if (rasterPlans[p]) {
          render::RenderedImage picture;
          if (Result<void> ok = renderer->renderFrame(
                  *rasterPlans[p], k, render::rasterLayerFigure(panels.back().figure), picture);
              !ok) {
            error = withContext("frame " + std::to_string(k), ok.error());
          }
          panels.back().raster = std::make_shared<const image::Image>(std::move(picture.image));
        }
      }
      Result<render::VectorPage> page =
          error ? Result<render::VectorPage>(*error)
                : render::renderVectorPage(pageOptions(k), panels, titles);
      const std::string file = pattern.name(k);
      if (error) {
        // the raster layer's error
      } else if (!page) {
        error = withContext("frame " + std::to_string(k), page.error());
      } else if (const Result<void> status = writePage(file, *page, panels, titles, latex);
                 !status) {
        error = status.error();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      if (error) {
        if (i < failedAt) {
          failedAt = i;
          out.outcome = *error;
        }
        return;
      }
      ++out.written;
      if (withManifest) {
        ManifestFrame entry{k, t, file, {}};
        for (std::size_t p = 0; p < panels.size(); ++p) {
          const render::VectorFigure& f = page->figures[p];
          entry.parts.push_back(ManifestPart{
              f.view, f.projection,
              movedAnchors(f.anchors, layout.parts[p].box[0], layout.parts[p].box[1])});
        }
        entries[static_cast<std::size_t>(i)] = std::move(entry);
      }
      progress(out.written);
    }
  };
  const int workers = rastered ? 1
                               : std::clamp(static_cast<int>(std::thread::hardware_concurrency()),
                                            1, std::max(1, std::min(8, count)));
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) {
    threads.emplace_back(work);
  }
  work();
  for (std::thread& thread : threads) {
    thread.join();
  }
  for (std::optional<ManifestFrame>& entry : entries) {
    if (entry) {
      out.manifest.push_back(std::move(*entry));
    }
  }
  return out;
}

}  // namespace rotviz
