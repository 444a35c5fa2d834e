// What each add*Command returns to main: the command's run, or -1 where the command line named
// another command; and how a command says that it failed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "rotviz/base/result.hpp"

namespace rotviz::cli {

// "rotviz: MESSAGE" on stderr, made terminalSafe; returns exit status 2.
int fail(const std::string& message);
// The error's one line (Error::message, formatted here at the edge), as above; returns 2.
int fail(const Error& error);

// `run(flags)` when `command` is the one parsed, else -1.
template <typename Flags, typename Run>
std::function<int()> commandAction(const CLI::App* command, std::shared_ptr<Flags> flags, Run run) {
  return [command, flags = std::move(flags), run]() -> int {
    return command->parsed() ? run(*flags) : -1;
  };
}

}  // namespace rotviz::cli
