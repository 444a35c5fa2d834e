// A video from a written PNG sequence, through ffmpeg (run as a child process, its messages
// read back: any message at -loglevel error is an error), into a temporary file beside the
// video that is renamed when complete.
#pragma once

#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/pipeline/frames.hpp"

namespace rotviz {

// An executable on PATH, or empty.
std::string findOnPath(const std::string& program);

// The muxer and codec arguments of a video file by its extension (.mp4, .webm, .gif).
struct VideoFormat {
  std::string muxer;
  std::vector<std::string> codec;
};
Result<VideoFormat> videoFormat(const std::string& file);

// Runs `ffmpeg` on the frames of `pattern` at `fps` into `file`. Errors begin "--video: FILE".
Result<void> assembleVideo(const std::string& ffmpeg, const FramePattern& pattern, double fps,
                           const std::string& file);

}  // namespace rotviz
