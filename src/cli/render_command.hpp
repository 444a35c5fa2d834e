// `rotviz render`: draws one figure of a rotation into a PNG (and, on request, a manifest).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "figure_flags.hpp"

namespace rotviz::cli {

std::function<int()> addRenderCommand(CLI::App& app);

}  // namespace rotviz::cli
