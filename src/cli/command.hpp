// What each add*Command returns to main: the command's run, or -1 where the command line named
// another command; and how a command says that it failed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz::cli {

// "rotviz: MESSAGE" on stderr, made terminalSafe; returns exit status 2.
int fail(const std::string& message);
// The error's one line (Error::message, formatted here at the edge), as above; returns 2.
int fail(const Error& error);

// One option of a command: its names ("-o,--output"), where its value goes, its help, and the
// name of its value in --help (empty: CLI11's, such as TEXT); a bool is a flag, which takes no
// value.
struct OptionRow {
  std::string names;
  std::variant<std::string*, bool*, int*, long long*, double*, std::vector<std::string>*> value;
  std::string help;
  std::string typeName{};
};

// Adds the rows to `command` in their order; returns their CLI::Options in the same order (for
// a row that needs more: required, counted).
std::vector<CLI::Option*> addOptions(CLI::App& command, const std::vector<OptionRow>& rows);

// `run(flags)` when `command` is the one parsed, else -1.
template <typename Flags, typename Run>
std::function<int()> commandAction(const CLI::App* command, std::shared_ptr<Flags> flags, Run run) {
  return [command, flags = std::move(flags), run]() -> int {
    return command->parsed() ? run(*flags) : -1;
  };
}

// The command `name` of `app`: `addFlags` puts its options on its subcommand, into a Flags made
// for it; its action is `run(flags)` (commandAction).
template <typename Flags, typename Run>
std::function<int()> addCommand(CLI::App& app, const std::string& name,
                                const std::string& description, void (*addFlags)(CLI::App&, Flags&),
                                Run run) {
  auto flags = std::make_shared<Flags>();
  CLI::App* command = app.add_subcommand(name, description);
  addFlags(*command, *flags);
  return commandAction(command, std::move(flags), std::move(run));
}

}  // namespace rotviz::cli
