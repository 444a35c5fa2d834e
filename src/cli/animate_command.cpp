#include "animate_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "environment.hpp"
#include "figure_flags.hpp"
#include "rotviz/pipeline/animate.hpp"
#include "rotviz/pipeline/sequence.hpp"
#include "rotviz/pipeline/terminal.hpp"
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
  bool latex = false;
  CLI::Option* framesOption = nullptr;
  CLI::Option* fpsOption = nullptr;
  CLI::Option* holdStartOption = nullptr;
  CLI::Option* holdEndOption = nullptr;
  CLI::Option* easingOption = nullptr;
  CLI::Option* loopOption = nullptr;
  CLI::Option* orbitOption = nullptr;
};

using Clock = std::chrono::steady_clock;

// The progress line on a terminal: frames done/total, frames per second, time left, from the
// first update (0 frames done) on.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled) {}

  void update(int done, int total) {
    const auto now = Clock::now();
    if (!enabled_ || done == 0) {
      start_ = now;
      return;
    }
    if (done < total && now - last_ < std::chrono::milliseconds(100)) {
      return;
    }
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double left = rate > 0.0 ? (total - done) / rate : 0.0;
    std::fprintf(stderr, "\rrotviz: frame %d/%d  %.1f frames/s  %.1f s left   ", done, total, rate,
                 left);
    std::fflush(stderr);
    shown_ = true;
  }
  void end() {
    if (shown_) {
      std::fputc('\n', stderr);
    }
    shown_ = false;
  }

 private:
  bool enabled_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_{};
  bool shown_ = false;
};

int runAnimate(const AnimateFlags& flags) {
  MeshStore meshes(meshLimitsFromEnvironment());
  Result<ResolvedScene> resolved = flags.figure.resolve(meshes);
  if (!resolved) {
    return fail(resolved.error());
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
      return fail(withContext("--easing", easing.error()));
    }
    overrides.easing = *easing;
  }
  Result<AnimationValues> animation =
      resolveAnimation(in.scene ? in.scene->animation : SceneFile::Animation{}, overrides);
  if (!animation) {
    return fail(animation.error());
  }
  const AnimationValues& values = *animation;
  if (flags.figure.printScene) {
    Result<std::string> text = printScene(in, animationOf(values));
    if (!text) {
      return fail(text.error());
    }
    std::cout << *text;
    return 0;
  }
  Result<render::Backend> backend = chooseBackend(flags.figure.backend);
  if (!backend) {
    return fail(backend.error());
  }
  AnimationFiles files{flags.output, flags.range, flags.shard, flags.video, flags.resume, *backend};
  files.latex = flags.latex;
  Progress progress(!flags.quiet && ::isatty(STDERR_FILENO) != 0);
  AnimationHooks hooks;
  hooks.context = [&](const std::string& context) {
    if (flags.figure.verbose) {
      std::fprintf(stderr, "rotviz: %s\n", terminalSafe(context).c_str());
    }
  };
  hooks.warning = [](const std::string& line) { std::cerr << terminalSafe(line) << "\n"; };
  hooks.progress = [&](int written, int count) { progress.update(written, count); };
  hooks.framesWritten = [&](const AnimationReport& report) {
    progress.end();
    if (!flags.quiet) {
      const double drawing = std::max(report.seconds - report.plannedSeconds, 1e-9);
      std::fprintf(
          stderr, "rotviz: wrote %d frame%s (%dx%d) to %s in %.2f s (%.1f frames/s)%s\n",
          report.written, report.written == 1 ? "" : "s", report.width, report.height,
          terminalSafe(report.output).c_str(), report.seconds, report.written / drawing,
          report.kept > 0 ? (", " + std::to_string(report.kept) + " already written").c_str() : "");
    }
    if (flags.figure.verbose) {
      std::fprintf(stderr, "rotviz: context, shaders and plan %.1f ms, frames %.1f ms\n",
                   report.plannedSeconds * 1e3, (report.seconds - report.plannedSeconds) * 1e3);
    }
  };
  Result<AnimationReport> report = writeAnimation(std::move(in), values, files, hooks);
  progress.end();
  if (!report) {
    return fail(report.error());
  }
  if (!flags.video.empty() && !flags.quiet) {
    std::fprintf(stderr, "rotviz: wrote %s\n", terminalSafe(flags.video).c_str());
  }
  return 0;
}

// animate's options, on its subcommand and into its flags.
void addAnimateFlags(CLI::App& animate, AnimateFlags& flags) {
  animate
      .add_option("-o,--output", flags.output,
                  "frame file pattern: %04d (printf) or #### (Blender) for the frame number; "
                  ".png, or .pdf/.svg for vector pages (without it, --video alone makes the "
                  "video from frames in a temporary folder)")
      ->type_name("PATTERN");
  const auto numeric = [&](const NumericOption& option, auto& value, const char* type) {
    return animate.add_option(std::string(option.flag), value, flagHelp(option))->type_name(type);
  };
  flags.framesOption = numeric(option::kFrames, flags.frames, "N");
  flags.fpsOption = numeric(option::kFps, flags.fps, "FPS");
  flags.holdStartOption = numeric(option::kHoldStart, flags.holdStart, "K");
  flags.holdEndOption = numeric(option::kHoldEnd, flags.holdEnd, "K");
  flags.easingOption =
      animate.add_option("--easing", flags.easing, "linear (default) or smooth")->type_name("E");
  flags.loopOption = animate.add_flag(
      "--loop", flags.loop, "leave out the last pose, which repeats the first in a full turn");
  flags.orbitOption = numeric(option::kOrbit, flags.orbitDeg, "DEG");
  addOptions(
      animate,
      {{"--range", &flags.range, "render only frames A..B-1", "A:B"},
       {"--shard", &flags.shard,
        "render only every N-th frame from I; auto: I and N from a Slurm job array "
        "(SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT); auto/N: I from it or from a "
        "Kubernetes Indexed Job (JOB_COMPLETION_INDEX)",
        "I/N|auto|auto/N"},
       {"--video", &flags.video, "also assemble the frames with ffmpeg", "FILE.mp4|.webm|.gif"},
       {"--quiet", &flags.quiet, "no progress and no summary on stderr"},
       {"--resume", &flags.resume,
        "skip the frames already written by a run of the same inputs (each must "
        "decode and carry this run's fingerprint): a stopped run goes on"},
       {"--latex", &flags.latex,
        "with .pdf frames: leave each page's labels out and write NAME.pdf_tex beside "
        "it, which puts them back as LaTeX (\\input{f_0001.pdf_tex})"}});
  flags.figure.addTo(animate, "1280x720");
}

}  // namespace

std::function<int()> addAnimateCommand(CLI::App& app) {
  return addCommand<AnimateFlags>(
      app, "animate",
      "Write the motion from the identity to the rotation as a PNG sequence (and a video), or "
      "as PDF or SVG pages",
      addAnimateFlags, runAnimate);
}

}  // namespace rotviz::cli
