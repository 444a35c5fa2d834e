// Running the rotviz executable from tests as a user would: a shell command line, stdout and
// stderr captured, the exit status decoded.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rotviz::test {

struct ProcessResult {
  int exitCode;
  std::string out;
  std::string err;
};

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

inline std::string shellQuoted(const std::string& arg) {
  std::string out = "'";
  for (const char c : arg) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

// Runs `executable args…` in `folder`, with no standard input.
inline ProcessResult runIn(const std::filesystem::path& folder, const std::string& executable,
                           const std::vector<std::string>& args) {
  static int counter = 0;
  const std::filesystem::path base =
      std::filesystem::temp_directory_path() /
      ("rotviz_process_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
  std::string command = "cd " + shellQuoted(folder.string()) + " && " + shellQuoted(executable);
  for (const std::string& arg : args) {
    command += " " + shellQuoted(arg);
  }
  command += " >" + shellQuoted(base.string() + ".out") + " 2>" +
             shellQuoted(base.string() + ".err") + " </dev/null";
  const int status = std::system(command.c_str());
  ProcessResult result{WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                       readFile(base.string() + ".out"), readFile(base.string() + ".err")};
  std::filesystem::remove(base.string() + ".out");
  std::filesystem::remove(base.string() + ".err");
  return result;
}

}  // namespace rotviz::test
