// `rotviz diff A B`: compares two PNG files, or two folders file by file. Exit 0 equal within
// tolerance, 1 different (a size mismatch included), 2 error.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rotviz::cli {

std::function<int()> addDiffCommand(CLI::App& app);

}  // namespace rotviz::cli
