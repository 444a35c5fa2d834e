// `rotviz solve`: prints the decomposition of a rotation, for a person or as JSON.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rotviz::cli {

// Adds the subcommand; the returned function runs it after parsing and gives the exit code.
std::function<int()> addSolveCommand(CLI::App& app);

}  // namespace rotviz::cli
