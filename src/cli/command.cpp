#include "command.hpp"

#include <iostream>

#include "rotviz/pipeline/terminal.hpp"

namespace rotviz::cli {

int fail(const std::string& message) {
  std::cerr << "rotviz: " << terminalSafe(message) << "\n";
  return 2;
}

int fail(const Error& error) {
  return fail(error.message());
}

}  // namespace rotviz::cli
