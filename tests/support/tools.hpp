// The command-line tools a test checks a written file with (pdftotext, pdftocairo, pdflatex,
// rsvg-convert, …), run through the shell, and the files and folder they work on.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace rotviz::test {

// A folder of this test program's own under the temporary folder: NAME-PID.
inline std::filesystem::path testFolder(const std::string& name) {
  std::filesystem::path folder =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  return folder;
}

// Runs a shell command line, returning its standard output and error; a non-zero exit fails
// the test.
inline std::string toolOutput(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command;
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    out.append(buffer, n);
  }
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << command << ":\n" << out;
  return out;
}

inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace rotviz::test
