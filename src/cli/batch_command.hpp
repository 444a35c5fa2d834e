// `rotviz batch FILE.jsonl | FOLDER`: many figures from one process, one GL context and one set
// of compiled shaders for all of them. A failing entry is reported with its line (or file) and
// the others still render; the exit status is 2 if any failed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rotviz::cli {

std::function<int()> addBatchCommand(CLI::App& app);

}  // namespace rotviz::cli
