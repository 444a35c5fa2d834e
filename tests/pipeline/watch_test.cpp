// FileWatch, what `rotviz render --watch` waits on: a change to a watched file is seen whether
// it is written in place or saved by renaming a new file over it, and whether or not it existed
// when the watch began; a change to another file in the same folder is not; a scene's inputs are
// its file and the meshes it names.
#include "rotviz/pipeline/watch.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/paths.hpp"

namespace rotviz {
namespace {

namespace fs = std::filesystem;

class Watch : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("rotviz-watch-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(folder_ / name) << text;
  }
  fs::path folder_;
};

TEST_F(Watch, SeesWritesAndRenamesOfItsFilesOnly) {
  write("scene.json", "{}");
  Result<FileWatch> created = FileWatch::create();
  ASSERT_TRUE(created.ok()) << created.error().message();
  FileWatch watch = std::move(created).value();
  const std::string scene = (folder_ / "scene.json").string();
  const std::string mesh = (folder_ / "body.obj").string();  // not there yet
  ASSERT_TRUE(watch.watch({scene, mesh}).ok());
  EXPECT_EQ(watch.wait(150, 20), std::nullopt);  // nothing happened

  write("other.txt", "x");  // beside them, not watched
  EXPECT_EQ(watch.wait(150, 20), std::nullopt);

  write("scene.json", R"({"title": "a"})");  // in place
  EXPECT_EQ(watch.wait(2000, 20), scene);
  EXPECT_EQ(watch.wait(150, 20), std::nullopt);  // the change was taken once

  write("body.tmp", "v 0 0 0");  // saved as an editor saves: a new file renamed over
  fs::rename(folder_ / "body.tmp", folder_ / "body.obj");
  EXPECT_EQ(watch.wait(2000, 20), mesh);

  // Watching anew drops the old files.
  ASSERT_TRUE(watch.watch({mesh}).ok());
  write("scene.json", "{}");
  EXPECT_EQ(watch.wait(150, 20), std::nullopt);
}

TEST_F(Watch, AFolderThatIsNotThereIsAnError) {
  Result<FileWatch> watch = FileWatch::create();
  ASSERT_TRUE(watch.ok());
  const std::string missing = (folder_ / "missing" / "scene.json").string();
  FileWatch w = std::move(watch).value();
  const Result<void> ok = w.watch({missing});
  ASSERT_FALSE(ok.ok());
  EXPECT_NE(ok.error().message().find(missing), std::string::npos) << ok.error().message();
}

TEST_F(Watch, ASceneInputsAreItsFileAndItsMeshes) {
  fs::copy_file(fs::path(rotviz::test::testDataDir()) / "meshes" / "box.obj", folder_ / "box.obj");
  write("scene.json", R"({"mesh": "box.obj",
    "objects": [{"type": "mesh", "file": "box.obj"}]})");
  Result<SceneFile> file = loadSceneFile((folder_ / "scene.json").string());
  ASSERT_TRUE(file.ok()) << file.error().message();
  MeshStore meshes;
  Result<ResolvedScene> scene = resolveScene(&*file, Overrides{}, meshes);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  const std::vector<std::string> inputs = sceneInputs(*scene);
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(fs::path(inputs[0]), folder_ / "scene.json");
  EXPECT_EQ(fs::path(inputs[1]).lexically_normal(), folder_ / "box.obj");
}

}  // namespace
}  // namespace rotviz
