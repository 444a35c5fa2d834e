#include "animate_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "figure_flags.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/image/temporaries.hpp"
#include "rotviz/pipeline/frames.hpp"
#include "rotviz/pipeline/sequence.hpp"
#include "rotviz/pipeline/terminal.hpp"
#include "rotviz/pipeline/video.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/scene/animation.hpp"
#include "rotviz/scene/options.hpp"

namespace rotviz::cli {
namespace {

struct AnimateFlags {
  FigureFlags figure;
  std::string output;
  // Read only when given; the defaults are the options table's.
  int frames = static_cast<int>(option::kFrames.fallback);
  double fps = option::kFps.fallback;
  int holdStart = static_cast<int>(option::kHoldStart.fallback);
  int holdEnd = static_cast<int>(option::kHoldEnd.fallback);
  std::string easing = "linear";
  bool loop = false;
  double orbitDeg = option::kOrbit.fallback;
  std::string range;
  std::string shard;
  std::string video;
  bool quiet = false;
  bool resume = false;
  CLI::Option* framesOption = nullptr;
  CLI::Option* fpsOption = nullptr;
  CLI::Option* holdStartOption = nullptr;
  CLI::Option* holdEndOption = nullptr;
  CLI::Option* easingOption = nullptr;
  CLI::Option* loopOption = nullptr;
  CLI::Option* orbitOption = nullptr;
};

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The progress line on a terminal: frames done/total, frames per second, time left.
class Progress {
 public:
  Progress(bool enabled, int total) : enabled_(enabled), total_(total), start_(Clock::now()) {}

  void update(int done) {
    if (!enabled_) {
      return;
    }
    const auto now = Clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) {
      return;
    }
    last_ = now;
    const double elapsed = secondsSince(start_);
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double left = rate > 0.0 ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\rrotviz: frame %d/%d  %.1f frames/s  %.1f s left   ", done, total_, rate,
                 left);
    std::fflush(stderr);
    shown_ = true;
  }
  void end() {
    if (shown_) {
      std::fputc('\n', stderr);
    }
  }

 private:
  bool enabled_;
  int total_;
  Clock::time_point start_;
  Clock::time_point last_{};
  bool shown_ = false;
};

const char* getEnvironment(const char* name) {
  return std::getenv(name);
}

int runAnimate(const AnimateFlags& flags) {
  const auto start = Clock::now();
  MeshStore meshes;
  Result<ResolvedScene> resolved = flags.figure.resolve(meshes);
  if (!resolved) {
    return fail(resolved.error().message);
  }
  ResolvedScene in = std::move(resolved).value();
  if (!in.compressionGiven) {
    in.compression = image::PngCompression::Fast;  // encoding competes with rendering
  }
  const auto given = [](const CLI::Option* option) { return option->count() > 0; };
  AnimationOverrides overrides;
  const auto set = [&](auto& target, const CLI::Option* option, const auto& value) {
    if (given(option)) {
      target = value;
    }
  };
  set(overrides.frames, flags.framesOption, flags.frames);
  set(overrides.holdStart, flags.holdStartOption, flags.holdStart);
  set(overrides.holdEnd, flags.holdEndOption, flags.holdEnd);
  set(overrides.loop, flags.loopOption, flags.loop);
  set(overrides.fps, flags.fpsOption, flags.fps);
  set(overrides.orbitDeg, flags.orbitOption, flags.orbitDeg);
  if (given(flags.easingOption)) {
    Result<Easing> easing = parseEasing(flags.easing);
    if (!easing) {
      return fail("--easing: " + easing.error().message);
    }
    overrides.easing = *easing;
  }
  Result<AnimationValues> animation =
      resolveAnimation(in.scene ? in.scene->animation : SceneFile::Animation{}, overrides);
  if (!animation) {
    return fail(animation.error().message);
  }
  const AnimationValues& values = *animation;
  if (flags.figure.printScene) {
    Result<std::string> text = printScene(in, animationOf(values));
    if (!text) {
      return fail(text.error().message);
    }
    std::cout << *text;
    return 0;
  }
  if (flags.output.empty()) {
    return fail("-o: a frame file pattern is required, e.g. -o 'out/frame_%04d.png'");
  }
  const int total = values.timeline.totalFrames();
  Result<FramePattern> pattern = FramePattern::parse(flags.output, total);
  if (!pattern) {
    return fail("-o: " + pattern.error().message);
  }
  // PDF or SVG frames: vector pages, each the whole frame.
  const std::optional<render::VectorFormat> vector = render::vectorFormatOf(pattern->name(0));
  if (Result<bool> ok = checkFigureOutput("-o", pattern->name(0)); !ok) {
    return fail(ok.error().message);
  }
  if (vector && !flags.video.empty()) {
    return fail("--video: needs PNG frames, and -o names " + pattern->name(0) +
                "; make the video from a run with PNG frames");
  }
  if (vector && flags.resume) {
    return fail("--resume: PNG frames only (it reads each frame's fingerprint), and -o names " +
                pattern->name(0));
  }
  Result<FrameSelection> selection = selectFrames(total, flags.range, flags.shard, getEnvironment);
  if (!selection) {
    return fail(selection.error().message);
  }
  if (Result<bool> ok = checkSequenceOutputs(in, *pattern, total, flags.video); !ok) {
    return fail(ok.error().message);
  }
  std::string ffmpeg;
  if (!flags.video.empty()) {
    if (!selection->whole) {
      return fail("--video: needs the whole sequence; assemble the shards' frames afterwards");
    }
    if (Result<VideoFormat> format = videoFormat(flags.video); !format) {
      return fail(format.error().message);
    }
    if (Result<bool> ok = checkOutputFolder("--video", flags.video); !ok) {
      return fail(ok.error().message);
    }
    ffmpeg = findOnPath("ffmpeg");
  }

  if (flags.resume && !in.manifest.empty()) {
    return fail(
        "--resume: not with --manifest, which needs every frame drawn; make the "
        "manifest with a run of its own");
  }
  // One run at a time writes these frames; what a killed run left half-written goes first.
  Result<PatternLock> lock = PatternLock::take(*pattern, *selection);
  if (!lock) {
    return fail(lock.error().message);
  }
  removeStaleTemporaries(*pattern, *selection);

  Result<std::string> inputs = inputsHash(in);
  if (!inputs) {
    return fail(inputs.error().message);
  }
  Result<render::Backend> backend = chooseBackend(flags.figure.backend);
  if (!backend) {
    return fail(backend.error().message);
  }
  Result<GlStack> gl = createGlStack(*backend);
  if (!gl) {
    return fail(gl.error().message);
  }
  if (flags.figure.verbose) {
    std::fprintf(stderr, "rotviz: %s\n", terminalSafe(describeContext(*gl->context)).c_str());
  }
  render::GlContext& context = *gl->context;
  render::Renderer& renderer = *gl->renderer;
  Result<FrameLayout> framed = frameLayout(in, renderer);
  if (!framed) {
    return fail(framed.error().message);
  }
  FrameLayout layout = std::move(framed).value();
  const auto fingerprintOf = [&](int k) { return frameFingerprint(context, *inputs, values, k); };
  std::vector<int> frames = selection->frames;
  if (flags.resume) {
    std::erase_if(frames, [&](int k) {
      image::Image done;
      return image::readPng(pattern->name(k), &done).ok() && done.width == layout.width(in) &&
             done.height == layout.height(in) && done.text == fingerprintOf(k);
    });
  }
  if (Result<bool> ok =
          planParts(layout, in, values, renderer, frames.empty() ? selection->frames : frames);
      !ok) {
    return fail(ok.error().message);
  }
  const double planned = secondsSince(start);
  for (const std::string& warning : sceneWarnings(in)) {
    std::cerr << "rotviz: warning: " << terminalSafe(warning) << "\n";
  }
  for (const FramePart& part : layout.parts) {
    if (const std::string warning = samplesWarning(part.in.render.samples, part.plan->samples(),
                                                   part.in.render.width, part.in.render.height);
        !warning.empty()) {
      std::cerr << warning << "\n";
      break;
    }
  }

  const int count = static_cast<int>(frames.size());
  Progress progress(!flags.quiet && ::isatty(STDERR_FILENO) != 0, count);
  const auto shown = [&progress](int written) { progress.update(written); };
  const DrawnFrames drawn = vector ? drawVectorFrames(layout, in, values, frames, *pattern, *vector,
                                                      !in.manifest.empty(), shown, &renderer)
                                   : drawFrames(layout, in, values, renderer, frames, *pattern,
                                                fingerprintOf, !in.manifest.empty(), shown);
  progress.end();
  if (!drawn.error.empty()) {
    return fail("-o: " + drawn.error +
                (drawn.written == 0 ? std::string(" (no frame was written)")
                                    : " (the " + std::to_string(drawn.written) +
                                          " frames written before it are complete)"));
  }
  if (!in.manifest.empty()) {
    const std::string json = sequenceManifest(flags.output, in, values, layout, drawn.manifest);
    if (const image::Status status =
            image::writeFileAtomically(in.manifest, json.data(), json.size());
        !status) {
      return fail("--manifest: " + status.error);
    }
  }
  const double seconds = secondsSince(start);
  if (!flags.quiet) {
    const int kept = static_cast<int>(selection->frames.size()) - count;
    std::fprintf(stderr, "rotviz: wrote %d frame%s (%dx%d) to %s in %.2f s (%.1f frames/s)%s\n",
                 count, count == 1 ? "" : "s", in.render.width, in.render.height,
                 terminalSafe(flags.output).c_str(), seconds,
                 count / std::max(seconds - planned, 1e-9),
                 kept > 0 ? (", " + std::to_string(kept) + " already written").c_str() : "");
  }
  if (flags.figure.verbose) {
    std::fprintf(stderr, "rotviz: context, shaders and plan %.1f ms, frames %.1f ms\n",
                 planned * 1e3, (seconds - planned) * 1e3);
  }
  if (!flags.video.empty()) {
    if (ffmpeg.empty()) {
      return fail("--video: ffmpeg is not on PATH, so " + flags.video +
                  " was not made (the PNG frames were written); install it, e.g. "
                  "`sudo apt-get install ffmpeg` on Debian, and run again");
    }
    if (Result<bool> ok = assembleVideo(ffmpeg, *pattern, values.fps, flags.video); !ok) {
      return fail(ok.error().message);
    }
    if (!flags.quiet) {
      std::fprintf(stderr, "rotviz: wrote %s\n", terminalSafe(flags.video).c_str());
    }
  }
  return 0;
}

// --video without -o: the frames go to a private folder beside nothing of the user's (under
// TMPDIR), removed once the video is made or the run fails; without ffmpeg nothing is rendered.
int runAnimateOrVideo(const AnimateFlags& flags) {
  if (!flags.output.empty() || flags.video.empty() || flags.figure.printScene) {
    return runAnimate(flags);
  }
  if (findOnPath("ffmpeg").empty()) {
    return fail("--video: ffmpeg is not on PATH, so " + flags.video +
                " cannot be made; install it, e.g. `sudo apt-get install ffmpeg` on Debian (or "
                "give -o to write the PNG frames alone)");
  }
  const char* tmp = std::getenv("TMPDIR");
  std::string folder =
      std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/rotviz-frames-XXXXXX";
  if (::mkdtemp(folder.data()) == nullptr) {
    return fail("--video: cannot make a temporary folder for the frames in " +
                std::filesystem::path(folder).parent_path().string() + ": " + std::strerror(errno));
  }
  image::addTemporary(folder);  // removed on SIGTERM and SIGINT too
  AnimateFlags withFrames = flags;
  withFrames.output = folder + "/frame_%06d.png";
  const int status = runAnimate(withFrames);
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  image::dropTemporary(folder);
  return status;
}

}  // namespace

std::function<int()> addAnimateCommand(CLI::App& app) {
  auto flags = std::make_shared<AnimateFlags>();
  CLI::App* animate = app.add_subcommand(
      "animate",
      "Write the motion from the identity to the rotation as a PNG sequence (and a video), or "
      "as PDF or SVG pages");
  animate
      ->add_option("-o,--output", flags->output,
                   "frame file pattern: %04d (printf) or #### (Blender) for the frame number; "
                   ".png, or .pdf/.svg for vector pages (without it, --video alone makes the "
                   "video from frames in a temporary folder)")
      ->type_name("PATTERN");
  const auto numeric = [&](const NumericOption& option, auto& value, const char* type) {
    return animate->add_option(std::string(option.flag), value, flagHelp(option))->type_name(type);
  };
  flags->framesOption = numeric(option::kFrames, flags->frames, "N");
  flags->fpsOption = numeric(option::kFps, flags->fps, "FPS");
  flags->holdStartOption = numeric(option::kHoldStart, flags->holdStart, "K");
  flags->holdEndOption = numeric(option::kHoldEnd, flags->holdEnd, "K");
  flags->easingOption =
      animate->add_option("--easing", flags->easing, "linear (default) or smooth")->type_name("E");
  flags->loopOption = animate->add_flag(
      "--loop", flags->loop, "leave out the last pose, which repeats the first in a full turn");
  flags->orbitOption = numeric(option::kOrbit, flags->orbitDeg, "DEG");
  animate->add_option("--range", flags->range, "render only frames A..B-1")->type_name("A:B");
  animate
      ->add_option("--shard", flags->shard,
                   "render only every N-th frame from I; auto: from SLURM_ARRAY_TASK_ID and "
                   "SLURM_ARRAY_TASK_COUNT")
      ->type_name("I/N|auto");
  animate->add_option("--video", flags->video, "also assemble the frames with ffmpeg")
      ->type_name("FILE.mp4|.webm|.gif");
  animate->add_flag("--quiet", flags->quiet, "no progress and no summary on stderr");
  animate->add_flag("--resume", flags->resume,
                    "skip the frames already written by a run of the same inputs (each must "
                    "decode and carry this run's fingerprint): a stopped run goes on");
  flags->figure.addTo(*animate, "1280x720");
  return [flags, animate]() -> int {
    if (!animate->parsed()) {
      return -1;
    }
    return runAnimateOrVideo(*flags);
  };
}

}  // namespace rotviz::cli
