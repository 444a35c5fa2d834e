// What each add*Command returns to main: the command's run, or -1 where the command line named
// another command.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <utility>

namespace rotviz::cli {

// `run(flags)` when `command` is the one parsed, else -1.
template <typename Flags, typename Run>
std::function<int()> commandAction(const CLI::App* command, std::shared_ptr<Flags> flags, Run run) {
  return [command, flags = std::move(flags), run]() -> int {
    return command->parsed() ? run(*flags) : -1;
  };
}

}  // namespace rotviz::cli
