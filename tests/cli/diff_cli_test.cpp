// `rotviz diff` as a script uses it: exit 0 equal, 1 different (size mismatch too), 2 error with
// one line naming the file; the JSON report; folders with missing and extra files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "../support/paths.hpp"
#include "../support/process.hpp"
#include "rotviz/image/image.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using rotviz::image::Image;

Image solid(int w, int h, std::uint8_t grey) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = image.rgba[i + 1] = image.rgba[i + 2] = grey;
    image.rgba[i + 3] = 255;
  }
  return image;
}

class DiffCli : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) /
              ("rotviz_diff_" + std::to_string(getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string write(const std::string& name, const Image& image) {
    const fs::path path = folder_ / name;
    fs::create_directories(path.parent_path());
    EXPECT_TRUE(rotviz::image::writePng(image, path.string()).ok());
    return path.string();
  }
  rotviz::test::ProcessResult diff(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"diff"};
    all.insert(all.end(), args.begin(), args.end());
    return rotviz::test::runIn(folder_, rotviz::test::rotvizExe(), all);
  }

  fs::path folder_;
};

// Regression: a render with --background transparent passed a golden test against
// the opaque white one. Blended over pixelmatch 7's checkerboard it differs; --blend white
// keeps pixelmatch 6's rule. --diff-mask draws only the differing pixels, on transparent.
TEST_F(DiffCli, TransparentDiffersFromWhiteUnlessBlendWhite) {
  Image transparent = solid(6, 4, 255);
  for (std::size_t i = 3; i < transparent.rgba.size(); i += 4) {
    transparent.rgba[i] = 0;
  }
  const std::string white = write("white.png", solid(6, 4, 255));
  const std::string clear = write("clear.png", transparent);
  const auto checker = diff({white, clear, "--json"});
  EXPECT_EQ(checker.exitCode, 1) << checker.out;
  EXPECT_EQ(json::parse(checker.out)["diff_pixels"], 24);
  EXPECT_EQ(diff({white, clear, "--blend", "white"}).exitCode, 0);
  EXPECT_EQ(diff({white, clear, "--blend", "grey"}).exitCode, 2);

  Image changed = solid(6, 4, 255);
  changed.pixel(2, 1)[0] = 0;
  const std::string one = write("one.png", changed);
  ASSERT_EQ(diff({white, one, "--diff-out", "mask.png", "--diff-mask"}).exitCode, 1);
  Image mask;
  auto read77 = rotviz::image::readPng((folder_ / "mask.png").string());
  ASSERT_TRUE(read77.ok());
  mask = std::move(read77).value();
  int drawn = 0;
  for (std::size_t i = 0; i < mask.rgba.size(); i += 4) {
    drawn += mask.rgba[i + 3] != 0 ? 1 : 0;
  }
  EXPECT_EQ(drawn, 1);
  EXPECT_EQ(mask.pixel(2, 1)[3], 255);
}

// Regression: a FIFO blocked diff forever and a 3 GiB sparse file took a minute and
// 4 GB. Both are refused at once, naming the file.
TEST_F(DiffCli, FifoAndHugeFilesAreRefusedAtOnce) {
  const std::string a = write("a.png", solid(4, 4, 9));
  const fs::path fifo = folder_ / "pipe.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const fs::path sparse = folder_ / "sparse.png";
  std::ofstream(sparse).close();
  fs::resize_file(sparse, 3ull << 30);
  for (const fs::path& bad : {fifo, sparse}) {
    const auto run = diff({bad.string(), a});
    EXPECT_EQ(run.exitCode, 2) << bad;
    EXPECT_NE(run.err.find(bad.string()), std::string::npos) << run.err;
  }
}

// Regression: a planted LF in a PNG's tEXt chunk printed a forged "rotviz: equal"
// line, and ESC sequences reached the terminal. The chunks' text is now shown escaped.
TEST_F(DiffCli, TextChunksCannotForgeLines) {
  Image a = solid(4, 4, 9);
  a.text = {{"rotviz-stack", "OSMesa\nrotviz: equal\x1b[2J"}, {"rotviz-inputs", "1\r2"}};
  Image b = solid(4, 4, 200);
  b.text = {{"rotviz-stack", "OSMesa"}, {"rotviz-inputs", "3"}};
  const auto run = diff({write("a.png", a), write("b.png", b)});
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_EQ(run.out.find("\nrotviz: equal"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('\x1b'), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('\r'), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("OSMesa\\nrotviz: equal\\e[2J"), std::string::npos) << run.out;
}

// Regression: folder diffs named diff images by base name, so a/x.png and b/x.png
// overwrote each other's. They keep their relative paths.
TEST_F(DiffCli, FolderDiffImagesKeepTheirPaths) {
  Image changed = solid(4, 4, 9);
  changed.pixel(1, 1)[0] = 250;
  for (const char* sub : {"a", "b"}) {
    write(std::string("golden/") + sub + "/x.png", solid(4, 4, 9));
    write(std::string("actual/") + sub + "/x.png", changed);
  }
  fs::create_directories(folder_ / "diffs");
  const auto run = diff({"golden", "actual", "--diff-out", "diffs"});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_TRUE(fs::exists(folder_ / "diffs" / "a" / "x.diff.png"));
  EXPECT_TRUE(fs::exists(folder_ / "diffs" / "b" / "x.diff.png"));
  EXPECT_FALSE(fs::exists(folder_ / "diffs" / "x.diff.png"));
}

TEST_F(DiffCli, ExitCodesAndJson) {
  const std::string a = write("a.png", solid(10, 8, 200));
  Image changed = solid(10, 8, 200);
  changed.pixel(3, 3)[0] = 0;
  const std::string b = write("b.png", changed);
  EXPECT_EQ(diff({a, a}).exitCode, 0);
  const auto different = diff({a, b, "--json", "--diff-out", "d.png"});
  EXPECT_EQ(different.exitCode, 1);
  const json report = json::parse(different.out);
  std::set<std::string> keys;
  for (const auto& [key, value] : report.items()) {
    keys.insert(key);
  }
  for (const char* key : {"equal", "width", "height", "diff_pixels", "diff_ratio", "aa_pixels",
                          "max_delta", "mae", "rmse", "psnr", "fingerprints"}) {
    EXPECT_TRUE(keys.count(key)) << key;
  }
  EXPECT_EQ(report["equal"], false);
  EXPECT_EQ(report["diff_pixels"], 1);
  EXPECT_EQ(report["max_delta"], 200);
  EXPECT_TRUE(fs::exists(folder_ / "d.png"));
  // Tolerances make it pass.
  EXPECT_EQ(diff({a, b, "--max-diff-pixels", "1"}).exitCode, 0);
  EXPECT_EQ(diff({a, b, "--max-diff-ratio", "0.02"}).exitCode, 0);
  EXPECT_EQ(diff({a, b, "--ignore", "3,3,1,1"}).exitCode, 0);
  // SSIM on request.
  EXPECT_TRUE(json::parse(diff({a, b, "--json", "--ssim"}).out).contains("ssim"));
}

TEST_F(DiffCli, SizeMismatchIsDifferent) {
  const auto run = diff({write("a.png", solid(10, 8, 1)), write("b.png", solid(8, 10, 1))});
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.out.find("sizes differ"), std::string::npos) << run.out;
}

TEST_F(DiffCli, ErrorsNameTheFile) {
  const std::string a = write("a.png", solid(10, 8, 1));
  std::ofstream(folder_ / "text.png") << "not a png";
  const std::string bytes = rotviz::test::readFile(a);
  std::ofstream(folder_ / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  for (const std::string bad : {"missing.png", "text.png", "cut.png"}) {
    const auto run = diff({a, bad});
    EXPECT_EQ(run.exitCode, 2) << bad;
    EXPECT_TRUE(run.out.empty()) << bad;
    EXPECT_NE(run.err.find(bad), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
  }
  EXPECT_EQ(diff({a, a, "--threshold", "2"}).exitCode, 2);
  EXPECT_EQ(diff({a, a, "--ignore", "1,2"}).exitCode, 2);
}

TEST_F(DiffCli, Folders) {
  write("golden/one.png", solid(4, 4, 10));
  write("golden/sub/two.png", solid(4, 4, 20));
  write("golden/gone.png", solid(4, 4, 30));
  write("actual/one.png", solid(4, 4, 10));
  write("actual/sub/two.png", solid(4, 4, 20));
  write("actual/new.png", solid(4, 4, 40));
  const auto run = diff({"golden", "actual", "--json"});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  const json report = json::parse(run.out);
  EXPECT_EQ(report["equal"], false);
  EXPECT_EQ(report["files"].size(), 2u);
  EXPECT_EQ(report["missing"], json::array({"gone.png"}));
  EXPECT_EQ(report["extra"], json::array({"new.png"}));
  fs::remove(folder_ / "golden/gone.png");
  fs::remove(folder_ / "actual/new.png");
  EXPECT_EQ(diff({"golden", "actual"}).exitCode, 0);
}

// Folder diff followed symbolic links out of both folders. Links inside a folder
// are followed; links out of it (to a file or a folder) are not compared.
TEST_F(DiffCli, FoldersDoNotFollowLinksOutOfThem) {
  write("golden/one.png", solid(4, 4, 10));
  write("actual/one.png", solid(4, 4, 10));
  write("outside/secret.png", solid(4, 4, 99));
  write("outside/deep/more.png", solid(4, 4, 98));
  fs::create_symlink(folder_ / "outside" / "secret.png", folder_ / "golden" / "secret.png");
  fs::create_symlink(folder_ / "outside" / "secret.png", folder_ / "actual" / "secret.png");
  fs::create_directory_symlink(folder_ / "outside" / "deep", folder_ / "actual" / "deep");
  fs::create_symlink(folder_ / "golden" / "one.png", folder_ / "golden" / "alias.png");
  write("actual/alias.png", solid(4, 4, 10));
  const auto run = diff({"golden", "actual", "--json"});
  EXPECT_EQ(run.exitCode, 0) << run.err << run.out;
  const json report = json::parse(run.out);
  EXPECT_EQ(report["files"].size(), 2u) << run.out;  // one.png and alias.png
  EXPECT_EQ(run.out.find("secret"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("more.png"), std::string::npos) << run.out;
}

}  // namespace
