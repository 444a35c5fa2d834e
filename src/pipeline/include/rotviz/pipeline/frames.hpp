// Frame file names and the frames a run renders: printf-style `%0Nd` / `%d` and Blender-style
// `####` patterns, `--range A:B`, `--shard I/N` and `--shard auto` (Slurm job arrays).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz {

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
  int begin = 0;      // --range A:B (the whole sequence without it)
  int end = 0;
  int shardIndex = 0;  // --shard I/N
  int shardCount = 1;
};

// Held while a run writes a pattern's frames: two runs that would write the same frames
// (the same pattern, overlapping ranges, not two shards I/N of one count) cannot both hold
// it. An OFD lock on a hidden file beside the frames (".NAME.rotviz-lock"), released when the
// process ends however it ends, and the file removed by the last run that holds it.
class PatternLock {
 public:
  static Result<PatternLock> take(const FramePattern& pattern, const FrameSelection& selection);
  PatternLock(PatternLock&& other) noexcept;
  PatternLock& operator=(PatternLock&&) = delete;
  PatternLock(const PatternLock&) = delete;
  PatternLock& operator=(const PatternLock&) = delete;
  ~PatternLock();

 private:
  PatternLock(int fd, std::string path);
  int fd_ = -1;
  std::string path_;
  std::uint64_t cleanup_ = 0;  // the same release when a signal stops the run
};

// Removes the temporaries ("NAME.tmp-XXXXXX") that a run killed with SIGKILL left for the
// frames of `selection`; the number removed. Call while holding the PatternLock.
int removeStaleTemporaries(const FramePattern& pattern, const FrameSelection& selection);

// One of N shards of a run's work: the frames (or a batch list's lines) k with k % count ==
// index.
struct Shard {
  long long index = 0;
  long long count = 1;
};

// `shard` as --shard gives it: "I/N"; "auto", I and N from a Slurm job array's task
// (SLURM_ARRAY_TASK_ID counted from SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT); "auto/N", I
// from the Slurm task or a Kubernetes Indexed Job's (JOB_COMPLETION_INDEX), which says no N;
// empty: the one shard 0/1. `environment` looks a variable up (getenv in the program, a map in
// tests).
Result<Shard> parseShard(const std::string& shard, const char* (*environment)(const char*));

// `range` "A:B" (empty: all), `shard` as parseShard takes it; `environment` looks a variable up
// (getenv in the program, a map in tests).
Result<FrameSelection> selectFrames(int total, const std::string& range, const std::string& shard,
                                    const char* (*environment)(const char*));

}  // namespace rotviz
