// The CLI tests' fixture: each test runs rotviz in a fresh folder of its own (away from the
// source tree), removed afterwards. The executable is paths.hpp's rotvizExe().
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "paths.hpp"
#include "process.hpp"

namespace rotviz::test {

// Runs rotviz in `folder`.
inline ProcessResult rotvizIn(const std::filesystem::path& folder,
                              const std::vector<std::string>& args) {
  return runIn(folder, rotviz::test::rotvizExe(), args);
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = std::filesystem::path(::testing::TempDir()) /
              ("rotviz_" + std::string(test->test_suite_name()) + "_" + std::to_string(getpid()) +
               "_" + test->name());
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // The names of the files in the folder (or in `sub` below it), sorted.
  [[nodiscard]] std::vector<std::string> files(const std::filesystem::path& sub = {}) const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder_ / sub)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::filesystem::path folder_;
};

}  // namespace rotviz::test
