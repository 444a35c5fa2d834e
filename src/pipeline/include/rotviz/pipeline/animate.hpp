// An animation written to its files, as `rotviz animate` writes it: the frames a run draws
// (--range, --shard, --resume), each a PNG or a PDF or SVG page, on worker threads, the
// manifest of the sequence, and the video assembled by ffmpeg. The checks are made before
// anything is drawn, and their errors name the flag of what is wrong (-o, --video, --resume,
// --manifest, --range, --shard, --latex).
#pragma once

#include <cstdlib>
#include <functional>
#include <string>

#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/pipeline/sequence.hpp"
#include "rotviz/render/context.hpp"

namespace rotviz {

// The process's environment, as selectFrames looks a variable up.
inline const char* processEnvironment(const char* name) {
  return std::getenv(name);
}

struct AnimationFiles {
  // The frames' file pattern (frames.hpp); empty with `video`: the frames are written to a
  // temporary folder under TMPDIR, removed once the video is made or the run fails.
  std::string output;
  std::string range;    // "A:B": only those frames (empty: all)
  std::string shard;    // "I/N" or "auto" (Slurm's job array variables): every N-th frame from I
  std::string video;    // also a video of the frames (.mp4, .webm, .gif), made by ffmpeg
  bool resume = false;  // skip the PNG frames a run of the same inputs has written
  render::Backend backend = render::Backend::Auto;
  const char* (*environment)(const char*) = processEnvironment;  // for --shard auto
  bool latex = false;  // PDF frames: each one's labels as LaTeX, in NAME_tex beside it
};

struct AnimationReport {
  std::string output;  // the pattern the frames went to
  int written = 0;     // frames drawn by this run
  int kept = 0;        // frames a run before had written (resume)
  int width = 0;       // of a frame
  int height = 0;
  double plannedSeconds = 0.0;  // the context, shaders and plans
  double seconds = 0.0;         // until the frames and the manifest were written
};

// What the caller is told as the run goes (each may be empty).
struct AnimationHooks {
  std::function<void(const std::string&)> context;  // the GL context, described
  // Each warning as a line for stderr ("rotviz: warning: …"), once the frames are planned.
  std::function<void(const std::string&)> warning;
  std::function<void(int written, int count)> progress;
  // Once the frames are written, before the video is made.
  std::function<void(const AnimationReport&)> framesWritten;
};

// Draws and writes the animation of `in` with `values`. PNG frames are encoded fast unless the
// scene or a flag chose the compression (encoding competes with rendering).
Result<AnimationReport> writeAnimation(ResolvedScene in, const AnimationValues& values,
                                       const AnimationFiles& files,
                                       const AnimationHooks& hooks = {});

}  // namespace rotviz
