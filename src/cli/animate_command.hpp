// `rotviz animate`: the figure's motion from the identity to T as a PNG sequence (README.md),
// shardable across processes and machines, optionally assembled into a video by ffmpeg.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rotviz::cli {

std::function<int()> addAnimateCommand(CLI::App& app);

}  // namespace rotviz::cli
