// rotviz: pictures of 3D rotations. Subcommands parse their flags, call the libraries, and map
// errors to exit codes: 0 success, 1 "different" (diff only), 2 bad input or failure, with
// one line on stderr naming the input and what is wrong.
#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <iostream>
#include <vector>

#include "solve_command.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"rotviz: pictures of 3D rotations (see README.md)", "rotviz"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rotviz 0.1.0");
  std::vector<std::function<int()>> commands;
  commands.push_back(rotviz::cli::addSolveCommand(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& version) {
    std::cout << version.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& error) {
    std::cerr << "rotviz: " << error.what() << "\n";
    return 2;
  }
  for (const auto& command : commands) {
    const int code = command();
    if (code >= 0) {
      return code;
    }
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // Libraries report bad input as results; an exception here is a failure (out of memory, a
  // stream error), still reported as one line and exit 2.
  try {
    return run(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "rotviz: " << error.what() << "\n";
  } catch (...) {
    std::cerr << "rotviz: unknown failure\n";
  }
  return 2;
}
