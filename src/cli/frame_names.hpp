// Frame file names and the frames a run renders: printf-style `%0Nd` / `%d` and Blender-style
// `####` patterns, `--range A:B`, `--shard I/N` and `--shard auto` (Slurm job arrays).
#pragma once

#include <string>
#include <vector>

#include "rotviz/core/result.hpp"

namespace rotviz::cli {

// A file name pattern with at most one frame-number placeholder.
class FramePattern {
 public:
  // `frameCount` > 1 needs a placeholder: without one every frame would overwrite the last.
  static Result<FramePattern> parse(const std::string& pattern, int frameCount);

  [[nodiscard]] std::string name(int index) const;
  // The pattern as ffmpeg's image2 reader takes it (`%0Nd`, other `%` doubled).
  [[nodiscard]] std::string ffmpegPattern() const;
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::string prefix_;
  std::string suffix_;
  int width_ = 0;
  bool numbered_ = false;
};

// Which frames of a sequence of `total` this run renders, in order.
struct FrameSelection {
  std::vector<int> frames;
  bool whole = true;  // every frame of the sequence
};

// `range` "A:B" (empty: all), `shard` "I/N", "auto" or empty; `environment` looks a variable up
// (getenv in the program, a map in tests).
Result<FrameSelection> selectFrames(int total, const std::string& range, const std::string& shard,
                                    const char* (*environment)(const char*));

}  // namespace rotviz::cli
