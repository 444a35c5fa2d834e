#include "rotviz/pipeline/animate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "rotviz/image/image.hpp"
#include "rotviz/image/temporaries.hpp"
#include "rotviz/pipeline/frames.hpp"
#include "rotviz/pipeline/latex.hpp"
#include "rotviz/pipeline/outputs.hpp"
#include "rotviz/pipeline/render_scene.hpp"
#include "rotviz/pipeline/video.hpp"
#include "rotviz/render/vector.hpp"

namespace rotviz {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

template <typename F, typename... Args>
void tell(const F& hook, Args&&... args) {
  if (hook) {
    hook(std::forward<Args>(args)...);
  }
}

// What the flags name to write, checked before anything is drawn: the frames' pattern and
// format, the frames this run draws and the ffmpeg that makes the video.
struct CheckedOutputs {
  FramePattern pattern;
  std::optional<render::VectorFormat> vector;  // PDF or SVG frames: vector pages
  FrameSelection selection;
  std::string ffmpeg;
};

Result<CheckedOutputs> checkOutputs(const ResolvedScene& in, const AnimationValues& values,
                                    const AnimationFiles& files) {
  if (files.output.empty()) {
    return withContext("-o",
                       Error{"a frame file pattern is required, e.g. -o 'out/frame_%04d.png'"});
  }
  const int total = values.timeline.totalFrames();
  Result<FramePattern> pattern = FramePattern::parse(files.output, total);
  if (!pattern) {
    return withContext("-o", pattern.error());
  }
  // PDF or SVG frames: vector pages, each the whole frame.
  const std::optional<render::VectorFormat> vector = render::vectorFormatOf(pattern->name(0));
  // The format is said of the pattern as given; the folder is the first frame's.
  ROTVIZ_TRY(checkFigureName("-o", pattern->text(), true));
  ROTVIZ_TRY(checkFigureOutput("-o", pattern->name(0), true));
  if (vector && !files.video.empty()) {
    return withContext("--video", Error{"needs PNG frames, and -o names " + pattern->name(0) +
                                        "; make the video from a run with PNG frames"});
  }
  if (files.latex && vector != render::VectorFormat::Pdf) {
    return Error{
        "--latex: writes each frame's labels as LaTeX beside a PDF page: -o must name "
        ".pdf frames, not " +
        pattern->name(0)};
  }
  if (files.latex) {
    ROTVIZ_TRY(checkTexFileName("-o", pattern->name(0)));
  }
  if (vector && files.resume) {
    return withContext("--resume",
                       Error{"PNG frames only (it reads each frame's fingerprint), and -o names " +
                             pattern->name(0)});
  }
  ROTVIZ_TRY_ASSIGN(FrameSelection selection,
                    selectFrames(total, files.range, files.shard, files.environment));
  ROTVIZ_TRY(checkSequenceOutputs(in, *pattern, total, files.video, files.latex));
  std::string ffmpeg;
  if (!files.video.empty()) {
    if (!selection.whole) {
      return withContext("--video",
                         Error{"needs the whole sequence; assemble the shards' frames afterwards"});
    }
    ROTVIZ_TRY(videoFormat(files.video));
    ROTVIZ_TRY(checkOutputFolder("--video", files.video));
    // Before any frame is drawn: a missing ffmpeg found after the last cost the whole run.
    ffmpeg = findOnPath("ffmpeg");
    if (ffmpeg.empty()) {
      return withContext(
          "--video",
          Error{"ffmpeg is not on PATH, so " + files.video +
                " cannot be made; install it, e.g. `sudo apt-get install ffmpeg` on Debian (or "
                "leave out --video)"});
    }
  }
  if (files.resume && !in.manifest.empty()) {
    return Error{
        "--resume: not with --manifest, which needs every frame drawn; make the manifest with a "
        "run of its own"};
  }
  return CheckedOutputs{std::move(pattern).value(), vector, std::move(selection),
                        std::move(ffmpeg)};
}

// The warnings the figure and its parts' samples give.
void warnAbout(const ResolvedScene& in, const FrameLayout& layout, const AnimationHooks& hooks) {
  for (const std::string& warning : figureWarnings(in)) {
    tell(hooks.warning, "rotviz: warning: " + warning);
  }
  for (const FramePart& part : layout.parts) {
    if (std::string warning = samplesWarning(part.in.render.samples, part.plan->samples(),
                                             part.in.render.width, part.in.render.height);
        !warning.empty()) {
      tell(hooks.warning, warning);
      break;
    }
  }
}

// The frames to `files.output`, then the video.
Result<AnimationReport> writeFrames(ResolvedScene in, const AnimationValues& values,
                                    const AnimationFiles& files, const AnimationHooks& hooks) {
  const auto start = Clock::now();
  if (!in.compressionGiven) {
    in.compression = image::PngCompression::Fast;
  }
  ROTVIZ_TRY_ASSIGN(CheckedOutputs checked, checkOutputs(in, values, files));
  const FramePattern& pattern = checked.pattern;
  const FrameSelection& selection = checked.selection;
  // One run at a time writes these frames (the lock is held to the end of this function); what
  // a killed run left half-written goes first.
  ROTVIZ_TRY_ASSIGN(const PatternLock lock, PatternLock::take(pattern, selection));
  removeStaleTemporaries(pattern, selection);

  ROTVIZ_TRY_ASSIGN(std::string inputs, inputsHash(in));
  ROTVIZ_TRY_ASSIGN(GlStack gl, createGlStack(files.backend));
  tell(hooks.context, describeContext(*gl.context));
  if (!gl.context->fallback().empty()) {
    tell(hooks.warning, "rotviz: warning: " + gl.context->fallback());
  }
  render::GlContext& context = *gl.context;
  render::Renderer& renderer = *gl.renderer;
  Result<FrameLayout> framed = frameLayout(in, renderer);
  if (!framed) {
    return framed.error();
  }
  FrameLayout layout = std::move(framed).value();
  const auto fingerprintOf = [&](int k) { return frameFingerprint(context, inputs, values, k); };
  std::vector<int> frames = selection.frames;
  if (files.resume) {
    std::erase_if(frames, [&](int k) {
      const Result<image::Image> done = image::readPng(pattern.name(k));
      return done && done->width == layout.width(in) && done->height == layout.height(in) &&
             done->text == fingerprintOf(k);
    });
  }
  ROTVIZ_TRY(planParts(layout, in, values, renderer, frames.empty() ? selection.frames : frames));
  AnimationReport report;
  report.output = files.output;
  report.plannedSeconds = secondsSince(start);
  warnAbout(in, layout, hooks);

  const int count = static_cast<int>(frames.size());
  tell(hooks.progress, 0, count);
  const auto shown = [&](int written) { tell(hooks.progress, written, count); };
  const FrameRun run{layout, in, values, frames, pattern, !in.manifest.empty(), shown};
  const DrawnFrames drawn = checked.vector
                                ? drawVectorFrames(run, *checked.vector, &renderer, files.latex)
                                : drawFrames(run, renderer, fingerprintOf);
  if (!drawn.outcome) {
    Error error = withContext("-o", drawn.outcome.error());
    error.what += drawn.written == 0 ? std::string(" (no frame was written)")
                                     : " (the " + std::to_string(drawn.written) +
                                           " frames written before it are complete)";
    return error;
  }
  if (!in.manifest.empty()) {
    const std::string json = sequenceManifest(files.output, in, values, layout, drawn.manifest);
    if (const Result<void> status =
            image::writeFileAtomically(in.manifest, json.data(), json.size());
        !status) {
      return withContext("--manifest", status.error());
    }
  }
  report.written = count;
  report.kept = static_cast<int>(selection.frames.size()) - count;
  report.width = in.render.width;
  report.height = in.render.height;
  report.seconds = secondsSince(start);
  tell(hooks.framesWritten, report);
  if (!files.video.empty()) {
    ROTVIZ_TRY(assembleVideo(checked.ffmpeg, pattern, values.fps, files.video));
  }
  return report;
}

}  // namespace

Result<AnimationReport> writeAnimation(ResolvedScene in, const AnimationValues& values,
                                       const AnimationFiles& files, const AnimationHooks& hooks) {
  if (!files.output.empty() || files.video.empty()) {
    return writeFrames(std::move(in), values, files, hooks);
  }
  // A video alone: its frames in a private folder beside nothing of the user's; without ffmpeg
  // nothing is drawn.
  if (findOnPath("ffmpeg").empty()) {
    return withContext(
        "--video",
        Error{"ffmpeg is not on PATH, so " + files.video +
              " cannot be made; install it, e.g. `sudo apt-get install ffmpeg` on Debian (or "
              "give -o to write the PNG frames alone)"});
  }
  const char* tmp = std::getenv("TMPDIR");
  std::string folder =
      std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/rotviz-frames-XXXXXX";
  if (::mkdtemp(folder.data()) == nullptr) {
    return withContext("--video", Error{"cannot make a temporary folder for the frames in " +
                                        std::filesystem::path(folder).parent_path().string() +
                                        ": " + std::strerror(errno)});
  }
  image::addTemporary(folder);  // removed on SIGTERM and SIGINT too
  AnimationFiles withFrames = files;
  withFrames.output = folder + "/frame_%06d.png";
  Result<AnimationReport> report = writeFrames(std::move(in), values, withFrames, hooks);
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  image::dropTemporary(folder);
  return report;
}

}  // namespace rotviz
