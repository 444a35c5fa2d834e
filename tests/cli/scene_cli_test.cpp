// Scene files through the command line: --print-scene loads again to the same image (byte for
// byte), flags given beside --scene win, animate takes the scene's animation values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/process.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using rotviz::test::ProcessResult;
using rotviz::test::readFile;

ProcessResult rotvizIn(const fs::path& folder, const std::vector<std::string>& args) {
  return rotviz::test::runIn(folder, ROTVIZ_EXE, args);
}

class SceneCli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) /
              ("rotviz_scene_" + std::to_string(getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    std::ofstream(folder_ / "fig.json") << R"({
      "rotation": [{"axis": [1, 2, 3], "angle": 140, "improper": true}, "axis=0,0,1;angle=40"],
      "image": {"size": [240, 180], "background": "#f4f0e8"},
      "camera": {"view": [-100, 20]},
      "style": {"theme": "print", "font_scale": 1.2},
      "animation": {"frames": 4, "hold_end": 1, "easing": "smooth"}
    })";
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(SceneCli, PrintedSceneRendersTheSameBytes) {
  ASSERT_EQ(rotvizIn(folder_, {"render", "--scene", "fig.json", "-o", "a.png"}).exitCode, 0);
  const ProcessResult printed =
      rotvizIn(folder_, {"render", "--scene", "fig.json", "--print-scene"});
  ASSERT_EQ(printed.exitCode, 0) << printed.err;
  const json resolved = json::parse(printed.out);
  EXPECT_EQ(resolved["image"]["size"], "240x180");
  EXPECT_EQ(resolved["style"]["theme"], "print");
  EXPECT_EQ(resolved["rotation"].size(), 2u);
  EXPECT_EQ(resolved["rotation"][0]["sigma"], -1);
  std::ofstream(folder_ / "printed.json") << printed.out;
  ASSERT_EQ(rotvizIn(folder_, {"render", "--scene", "printed.json", "-o", "b.png"}).exitCode, 0);
  EXPECT_EQ(readFile(folder_ / "a.png"), readFile(folder_ / "b.png"));
  // Printing the printed scene gives it back.
  EXPECT_EQ(rotvizIn(folder_, {"render", "--scene", "printed.json", "--print-scene"}).out,
            printed.out);
}

TEST_F(SceneCli, FlagsBesideTheSceneWin) {
  const ProcessResult printed =
      rotvizIn(folder_, {"render", "--scene", "fig.json", "--size", "320x200", "--theme", "dark",
                         "--axis", "0,0,1", "--angle", "90", "--print-scene"});
  ASSERT_EQ(printed.exitCode, 0) << printed.err;
  const json resolved = json::parse(printed.out);
  EXPECT_EQ(resolved["image"]["size"], "320x200");
  EXPECT_EQ(resolved["style"]["theme"], "dark");
  ASSERT_EQ(resolved["rotation"].size(), 1u);
  EXPECT_EQ(resolved["rotation"][0]["sigma"], 1);
  EXPECT_EQ(resolved["camera"]["view"][0], -100);  // from the scene: not given as a flag
}

TEST_F(SceneCli, AnimateTakesTheScenesAnimation) {
  const ProcessResult run = rotvizIn(folder_, {"animate", "--scene", "fig.json", "-o", "f%d.png",
                                               "--quiet", "--manifest", "m.json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const json m = json::parse(readFile(folder_ / "m.json"));
  EXPECT_EQ(m["frame_count"], 5);  // 4 frames and a hold of 1
  EXPECT_EQ(m["easing"], "smooth");
  EXPECT_EQ(m["width"], 240);
  const ProcessResult shorter =
      rotvizIn(folder_, {"animate", "--scene", "fig.json", "--frames", "2", "--print-scene"});
  EXPECT_EQ(json::parse(shorter.out)["animation"]["frames"], 2);
}

}  // namespace
