// PNG writing and reading: every compression mode decodes to the same pixels, writes are
// atomic, and bad files are refused with a message naming them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "rotviz/image/image.hpp"

namespace rotviz::image {
namespace {

namespace fs = std::filesystem;

Image testImage(int width, int height) {
  Image image(width, height);
  std::mt19937 random(7);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      // Smooth gradients (what figures have) with some noise (what defeats filters).
      p[0] = static_cast<std::uint8_t>(x * 255 / width);
      p[1] = static_cast<std::uint8_t>(y * 255 / height);
      p[2] = static_cast<std::uint8_t>(random() % 256);
      p[3] = static_cast<std::uint8_t>((x + y) % 256);
    }
  }
  return image;
}

class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("rotviz_png_" + std::to_string(::getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(PngTest, EveryCompressionDecodesToTheSamePixels) {
  const Image image = testImage(301, 97);  // odd sizes: no alignment luck
  for (const PngCompression mode :
       {PngCompression::Fast, PngCompression::Default, PngCompression::Small}) {
    const std::string path = (folder_ / "t.png").string();
    ASSERT_TRUE(writePng(image, path, mode).ok());
    Image back;
    ASSERT_TRUE(readPng(path, &back).ok());
    EXPECT_EQ(back.width, 301);
    EXPECT_EQ(back.height, 97);
    EXPECT_EQ(back.rgba, image.rgba);
  }
}

TEST_F(PngTest, WritesAtomicallyAndLeavesNoTemporary) {
  const std::string path = (folder_ / "a.png").string();
  ASSERT_TRUE(writePng(testImage(20, 10), path).ok());
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    names.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(names, std::vector<std::string>{"a.png"});
  const Status missing = writePng(testImage(4, 4), (folder_ / "no/such/dir/b.png").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error.find("no/such/dir/b.png"), std::string::npos) << missing.error;
}

TEST_F(PngTest, RefusesBadFiles) {
  const std::string good = (folder_ / "good.png").string();
  ASSERT_TRUE(writePng(testImage(64, 64), good).ok());
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = (folder_ / "truncated.png").string();
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::string text = (folder_ / "text.png").string();
  std::ofstream(text) << "not a png at all";
  Image out;
  for (const std::string& path : {truncated, text, (folder_ / "missing.png").string()}) {
    const Status status = readPng(path, &out);
    ASSERT_FALSE(status.ok()) << path;
    EXPECT_NE(status.error.find(path), std::string::npos) << status.error;
  }
  // The header's size is checked before decoding.
  const Status big = readPng(good, &out, 64 * 63);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error.find("64x64"), std::string::npos) << big.error;
}

}  // namespace
}  // namespace rotviz::image
