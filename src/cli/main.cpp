// rotviz: pictures of 3D rotations. Subcommands parse their flags, call the libraries, and map
// errors to exit codes: 0 success, 1 "different" (diff only), 2 bad input or failure, with
// one line on stderr naming the input and what is wrong.
#include <pthread.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "animate_command.hpp"
#include "batch_command.hpp"
#include "diff_command.hpp"
#include "environment.hpp"
#include "render_command.hpp"
#include "rotviz/core/version.hpp"
#include "rotviz/image/temporaries.hpp"
#include "rotviz/pipeline/terminal.hpp"
#include "rotviz/scene/rotation_spec.hpp"
#include "rotviz/scene/values.hpp"
#include "solve_command.hpp"

namespace {

// Rendering touches tens of megabytes of fresh memory (llvmpipe's multisampled buffers), and on
// these machines each 4 KiB page costs about 9.5 µs on first touch: half the run time of a
// default figure. glibc backs large allocations with transparent huge pages when its
// `glibc.malloc.hugetlb=1` tunable is set, which must happen before the process starts, so the
// renderer's subcommands re-execute themselves once with it (measured: 0.54 s → 0.25 s at
// 1920x1080), and so does diff, whose two decoded images and their inflated data are 33 MB of
// fresh memory at 1920x1080 (0.157 s → 0.079 s). ROTVIZ_NO_HUGEPAGES=1 turns this off; under
// valgrind it is skipped.
void reexecWithHugePages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (std::getenv("ROTVIZ_NO_HUGEPAGES") != nullptr ||
      (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr)) {
    return;
  }
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && std::strstr(preload, "vgpreload") != nullptr) {
    return;
  }
  std::string value = "glibc.malloc.hugetlb=1";
  if (tunables != nullptr && *tunables != '\0') {
    value = std::string(tunables) + ":" + value;
  }
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) {
    return;
  }
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES");  // exec failed: carry on without huge pages
}

// SIGTERM (what `timeout` and schedulers send), SIGINT (Ctrl-C) and SIGHUP are taken by one
// thread, which removes the temporaries of the files being written and then dies of the same
// signal (so the exit status says what happened). Blocked in every other thread, and in the
// processes they start until those unblock them (the mesh importer, ffmpeg).
void removeTemporariesOnSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  for (const int s : {SIGTERM, SIGINT, SIGHUP}) {
    sigaddset(&signals, s);
  }
  if (pthread_sigmask(SIG_BLOCK, &signals, nullptr) != 0) {
    return;
  }
  std::thread([signals] {
    int caught = 0;
    while (sigwait(&signals, &caught) != 0) {
    }
    rotviz::image::markStopping();
    rotviz::image::removeTemporaries();
    std::signal(caught, SIG_DFL);
    sigset_t only;
    sigemptyset(&only);
    sigaddset(&only, caught);
    pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
    std::raise(caught);
  }).detach();
}

bool isOptionName(const std::string& word) {
  // "-1,0,0" or "-30deg" is a value, not an option.
  return word.size() > 1 && word[0] == '-' &&
         std::isdigit(static_cast<unsigned char>(word[1])) == 0 && word[1] != '.';
}

// One line for what a command did not expect (CLI11's own message lists the leftovers in
// reverse with no hint): an unknown option with the nearest known one, a --rotation spec that
// the shell split at ';', or a stray value.
std::string unexpectedArguments(const CLI::App& command, const std::vector<std::string>& extras,
                                const std::vector<std::string>& args) {
  const std::string where = command.get_name() + ": ";
  for (const std::string& extra : extras) {
    if (!isOptionName(extra)) {
      continue;
    }
    const std::string name = extra.substr(0, extra.find('='));
    std::vector<std::string> known = {"--help"};
    for (const CLI::Option* option : command.get_options()) {
      for (const std::string& n : option->get_lnames()) {
        known.push_back("--" + n);
      }
      for (const std::string& n : option->get_snames()) {
        known.push_back("-" + n);
      }
    }
    const std::string near = rotviz::closestMatch(name, known);
    return where + "unknown option " + name +
           (near.empty() ? " (rotviz " + command.get_name() + " --help lists the options)"
                         : " (did you mean " + near + "?)");
  }
  const std::string& stray = extras.front();
  const auto at = std::find(args.begin(), args.end(), stray);
  const std::string key = stray.substr(0, stray.find('='));
  const auto& specKeys = rotviz::rotationSpecKeys();
  if (stray.find('=') != std::string::npos &&
      std::find(specKeys.begin(), specKeys.end(), key) != specKeys.end() && at != args.begin() &&
      at != args.end() && at - args.begin() >= 2 && *(at - 2) == "--rotation") {
    return where + "--rotation: \"" + stray +
           "\" is left over: the shell split the spec at ';'; quote the whole spec, as in "
           "--rotation '" +
           *(at - 1) + ";" + stray + "'";
  }
  return where + "unexpected argument \"" + stray +
         "\" (each option takes one value: quote a value with spaces or ';')";
}

// What a command printed on stdout (solve, --print-scene, diff's report) must have reached it:
// a full disk or a closed stdout is an error (exit 2), not a silent success.
int finishOutput(int code) {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
    std::cerr << "rotviz: cannot write to standard output: " << std::strerror(errno) << "\n";
    return 2;
  }
  return code;
}

int run(int argc, char** argv) {
  CLI::App app{"rotviz: pictures of 3D rotations (see README.md)", "rotviz"};
  app.require_subcommand(1);
  app.set_version_flag("--version", rotviz::kVersionName);
  std::vector<std::function<int()>> commands;
  commands.push_back(rotviz::cli::addSolveCommand(app));
  commands.push_back(rotviz::cli::addRenderCommand(app));
  commands.push_back(rotviz::cli::addAnimateCommand(app));
  commands.push_back(rotviz::cli::addBatchCommand(app));
  commands.push_back(rotviz::cli::addDiffCommand(app));
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    sub->allow_extras();  // reported below, with a suggestion
  }
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
    }
    if (!known) {
      std::cerr
          << "rotviz: unknown command \"" << rotviz::terminalSafe(argv[1])
          << "\" (expected solve, render, animate, batch or diff; rotviz --help lists them)\n";
      return 2;
    }
  }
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
    std::cerr << "rotviz: " << rotviz::terminalSafe(error.what()) << "\n";
    return 2;
  }
  for (const CLI::App* sub : app.get_subcommands()) {
    if (const std::vector<std::string> extras = sub->remaining(); !extras.empty()) {
      std::cerr << "rotviz: "
                << rotviz::terminalSafe(unexpectedArguments(
                       *sub, extras, std::vector<std::string>(argv, argv + argc)))
                << "\n";
      return 2;
    }
  }
  for (const auto& command : commands) {
    const int code = command();
    if (code >= 0) {
      return finishOutput(code);
    }
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::strcmp(argv[1], "render") == 0 || std::strcmp(argv[1], "animate") == 0 ||
                   std::strcmp(argv[1], "batch") == 0 || std::strcmp(argv[1], "diff") == 0)) {
    reexecWithHugePages(argv);
  }
  removeTemporariesOnSignals();
  // Before any command: nothing has opened a GL library yet, so this cannot be refused.
  (void)rotviz::render::configureGl(rotviz::cli::glSettingsFromEnvironment());
  // Libraries report bad input as results; an exception here is a failure (out of memory, a
  // stream error), still reported as one line and exit 2.
  try {
    const int code = run(argc, argv);
    // Stopped while it ran: the signal thread is removing what was being written and then dies
    // of the signal; wait for it rather than end with a status that says all was done.
    while (rotviz::image::stopping()) {
      pause();
    }
    return code;
  } catch (const std::exception& error) {
    std::cerr << "rotviz: " << rotviz::terminalSafe(error.what()) << "\n";
  } catch (...) {
    std::cerr << "rotviz: unknown failure\n";
  }
  return 2;
}
