// The bad-input corpus (tests/bad-inputs/): every case exits 2 with one line naming the input,
// prints nothing on stdout, leaves no file behind and finishes within a few seconds.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../support/paths.hpp"
#include "../support/process.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::set<std::string> listing(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    names.insert(fs::relative(entry.path(), folder).string());
  }
  return names;
}

TEST(BadInputs, EveryCaseFailsCleanly) {
  const fs::path corpus = rotviz::test::badInputsDir();
  const json cases = json::parse(rotviz::test::readFile(corpus / "cases.json"));
  ASSERT_GE(cases.size(), 60u);
  const fs::path folder =
      fs::path(::testing::TempDir()) / ("rotviz_bad_inputs_" + std::to_string(getpid()));
  // Whether OSMesa loads here, as the auto backend tries it (kept loaded: unloaded, what its
  // libraries allocated could no longer be named by the leak checker's suppressions).
  const bool haveOsMesa = dlopen("libOSMesa.so.8", RTLD_LAZY | RTLD_LOCAL) != nullptr;
  for (const json& c : cases) {
    const std::string name = c["name"];
    fs::remove_all(folder);
    fs::create_directories(folder);
    fs::copy(corpus / "files", folder, fs::copy_options::recursive);
    const std::set<std::string> before = listing(folder);
    std::vector<std::string> args = {"-u", "SLURM_ARRAY_TASK_ID", "-u", "SLURM_ARRAY_TASK_COUNT"};
    if (c.contains("env")) {
      for (const auto& [key, value] : c["env"].items()) {
        args.push_back(key + "=" + value.get<std::string>());
      }
    }
    // "mesa_unloads_its_driver": the case makes Mesa's EGL fail to initialise, and Mesa 22.3
    // then unloads the driver it tried, whose allocations LeakSanitizer can no longer name (so
    // no suppression matches them): under the sanitizers that case runs without leak checking.
    // So does a case that sets GALLIUM_DRIVER where there is no OSMesa: auto then draws through
    // EGL (Debian 14 has no OSMesa).
    const bool eglFails = c.value("mesa_unloads_its_driver", false) ||
                          (!haveOsMesa && c.contains("env") && c["env"].contains("GALLIUM_DRIVER"));
    if (const char* asan = std::getenv("ASAN_OPTIONS"); asan != nullptr && eglFails) {
      args.push_back(std::string("ASAN_OPTIONS=") + asan + ":detect_leaks=0");
    }
    args.emplace_back(rotviz::test::rotvizExe());
    for (const json& a : c["args"]) {
      args.push_back(a.get<std::string>());
    }
    const auto start = std::chrono::steady_clock::now();
    const rotviz::test::ProcessResult run = rotviz::test::runIn(folder, "env", args);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(run.exitCode, 2) << name << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << name << ": stdout " << run.out;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << name << ": " << run.err;
    // No input reaches the terminal raw: no control character but the final LF.
    EXPECT_EQ(std::count_if(run.err.begin(), run.err.end() - (run.err.empty() ? 0 : 1),
                            [](char ch) {
                              const auto u = static_cast<unsigned char>(ch);
                              return u < 0x20 || u == 0x7F;
                            }),
              0)
        << name << ": a raw control character in " << run.err;
    EXPECT_NE(run.err.find(c["mention"].get<std::string>()), std::string::npos)
        << name << ": the message does not name " << c["mention"] << ": " << run.err;
    for (const json& absent : c.value("absent", json::array())) {
      EXPECT_EQ(run.err.find(absent.get<std::string>()), std::string::npos)
          << name << ": the message quotes " << absent << ": " << run.err;
    }
    EXPECT_EQ(listing(folder), before) << name << ": a file was left behind";
    EXPECT_LT(seconds, 5.0) << name;
  }
  fs::remove_all(folder);
}

}  // namespace
