// PNG writing and reading: every compression mode decodes to the same pixels, writes are
// atomic, and bad files are refused with a message naming them.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <vector>

#include "../support/paths.hpp"
#include "png_decode.hpp"  // private to rotviz::image: the fast path against stb_image
#include "rotviz/image/image.hpp"
#include "rotviz/image/temporaries.hpp"
#include "stb_backend.hpp"  // private to rotviz::image: the filters are checked one by one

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
    auto read60 = readPng(path);
    ASSERT_TRUE(read60.ok());
    back = std::move(read60).value();
    EXPECT_EQ(back.width, 301);
    EXPECT_EQ(back.height, 97);
    EXPECT_EQ(back.rgba, image.rgba);
  }
}

// Each PNG filter, applied by the deflate callback rather than by stb, decodes to the pixels.
TEST(PngFilters, EachFilterDecodesToTheSamePixels) {
  const Image image = testImage(67, 41);
  for (int filter = 0; filter <= 4; ++filter) {
    int length = 0;
    unsigned char* png =
        stb::writePngToMemory(image.rgba.data(), image.width, image.height, 6, filter, &length);
    ASSERT_NE(png, nullptr) << "filter " << filter;
    int width = 0;
    int height = 0;
    unsigned char* pixels = stb::loadRgba(png, length, &width, &height);
    ASSERT_NE(pixels, nullptr) << "filter " << filter;
    ASSERT_EQ(width, 67);
    ASSERT_EQ(height, 41);
    EXPECT_TRUE(std::equal(image.rgba.begin(), image.rgba.end(), pixels)) << "filter " << filter;
    stb::release(pixels);
    stb::release(png);
  }
}

// Encodes on several threads at once (animations encode frames in parallel) give each thread
// its own image back: no shared state between them.
TEST(PngFilters, ConcurrentEncodesDoNotInterfere) {
  std::vector<Image> images;
  for (int k = 0; k < 4; ++k) {
    images.push_back(testImage(120 + 17 * k, 60 + 5 * k));
  }
  std::vector<int> failures(images.size(), 0);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < images.size(); ++k) {
    threads.emplace_back([&, k] {
      for (int round = 0; round < 20; ++round) {
        const auto mode = static_cast<PngCompression>(round % 3);
        const std::vector<std::uint8_t> png = encodePng(images[k], mode);
        int width = 0;
        int height = 0;
        unsigned char* pixels =
            stb::loadRgba(png.data(), static_cast<int>(png.size()), &width, &height);
        if (pixels == nullptr || width != images[k].width || height != images[k].height ||
            !std::equal(images[k].rgba.begin(), images[k].rgba.end(), pixels)) {
          ++failures[k];
        }
        stb::release(pixels);
      }
    });
  }
  for (std::thread& t : threads) {
    t.join();
  }
  for (std::size_t k = 0; k < images.size(); ++k) {
    EXPECT_EQ(failures[k], 0) << "thread " << k;
  }
}

// fuzz/png_fuzz found stb_image copying a first, empty IDAT chunk to a null buffer (undefined
// behaviour): empty IDAT chunks are left out before decoding, and the pixels come out right.
TEST(PngFuzzRegressions, EmptyIdatChunkDecodes) {
  const Image image = testImage(9, 7);
  std::vector<std::uint8_t> png = encodePng(image, PngCompression::Default);
  // Before the first IDAT: length 0, "IDAT", the CRC of "IDAT".
  const std::uint8_t emptyIdat[12] = {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x35, 0xAF, 0x06, 0x1E};
  std::size_t at = 8;
  while (std::string(png.begin() + static_cast<std::ptrdiff_t>(at) + 4,
                     png.begin() + static_cast<std::ptrdiff_t>(at) + 8) != "IDAT") {
    at += 12 + ((png[at] << 24) | (png[at + 1] << 16) | (png[at + 2] << 8) | png[at + 3]);
  }
  png.insert(png.begin() + static_cast<std::ptrdiff_t>(at), emptyIdat, emptyIdat + 12);
  Image back;
  const Result<Image> status = decodePng(png, "empty-idat.png");
  if (status.ok()) {
    back = *status;
  }
  ASSERT_TRUE(status.ok()) << status.error().message();
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST_F(PngTest, WritesAtomicallyAndLeavesNoTemporary) {
  const std::string path = (folder_ / "a.png").string();
  ASSERT_TRUE(writePng(testImage(20, 10), path).ok());
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    names.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(names, std::vector<std::string>{"a.png"});
  // A missing folder is made; one that a file stands in for is an error naming the file.
  ASSERT_TRUE(writePng(testImage(4, 4), (folder_ / "new/dir/b.png").string()).ok());
  EXPECT_TRUE(fs::exists(folder_ / "new/dir/b.png"));
  const Result<void> blocked = writePng(testImage(4, 4), (folder_ / "a.png/b.png").string());
  ASSERT_FALSE(blocked.ok());
  EXPECT_NE(blocked.error().message().find("a.png/b.png"), std::string::npos)
      << blocked.error().message();
}

// A legal 254-byte name failed, its temporary's name passing 255 bytes.
TEST_F(PngTest, WritesUnderTheLongestNames) {
  const std::string name = std::string(250, 'n') + ".png";
  ASSERT_EQ(name.size(), 254u);
  const Result<void> written = writePng(testImage(4, 4), (folder_ / name).string());
  ASSERT_TRUE(written.ok()) << written.error().message();
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    names.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(names, std::vector<std::string>{name});
}

// After SIGKILL a still's temporary stayed beside its file, and the next run left it there
// (animate cleaned up its frames, render did not). Before a still is written, what a killed
// writer left of each of its files goes: its own temporaries (the long name cut short as
// createTemporary cuts it) once older than the age given; a fresh one (a live writer's), one of
// another file, and a folder of that name stay. Each folder is read once a process.
TEST_F(PngTest, LeftTemporariesOfTheFilesAboutToBeWrittenAreRemoved) {
  const fs::path folder = folder_ / "left";
  fs::create_directories(folder);
  const std::string longName = std::string(250, 'n') + ".png";
  const auto make = [&](const std::string& name, bool old) {
    std::ofstream(folder / name) << "partial";
    if (old) {
      fs::last_write_time(folder / name, fs::file_time_type::clock::now() - std::chrono::hours(1));
    }
  };
  make("fig.pdf.tmp-a1b2c3", true);
  make(longName.substr(0, 244) + ".tmp-Zz09Aa", true);
  make("fig.pdf.tmp-d4e5f6", false);
  make("fig.pdf_tex.tmp-g7h8i9", true);
  make("other.pdf.tmp-j0k1l2", true);
  fs::create_directory(folder / "fig.pdf.tmp-folder");
  fs::last_write_time(folder / "fig.pdf.tmp-folder",
                      fs::file_time_type::clock::now() - std::chrono::hours(1));
  EXPECT_EQ(removeLeftTemporaries({(folder / "fig.pdf").string(), (folder / "fig.pdf_tex").string(),
                                   (folder / longName).string()},
                                  std::chrono::minutes(10)),
            3);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(folder)) {
    left.push_back(entry.path().filename().string());
  }
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"fig.pdf.tmp-d4e5f6", "fig.pdf.tmp-folder",
                                            "other.pdf.tmp-j0k1l2"}));
  make("fig.pdf.tmp-m3n4o5", true);
  EXPECT_EQ(removeLeftTemporaries({(folder / "fig.pdf").string()}, std::chrono::minutes(10)), 0)
      << "the folder is read once";
}

// A manifest that could not be written left the PNG in place. Files written
// together are all renamed into place or none: here the second outgrows RLIMIT_FSIZE (as a full
// disk would stop it), and the first keeps its old content, with no temporary left.
TEST_F(PngTest, FilesWrittenTogetherLandAllOrNone) {
  const std::string png = (folder_ / "fig.png").string();
  const std::string json = (folder_ / "fig.json").string();
  ASSERT_TRUE(writePng(testImage(4, 4), png).ok());
  std::ifstream before(png, std::ios::binary);
  const std::string old((std::istreambuf_iterator<char>(before)), {});
  const std::vector<std::uint8_t> big(64 * 1024, 'x');
  const FileBytes manifest{json, big.data(), big.size()};
  rlimit saved{};
  ::getrlimit(RLIMIT_FSIZE, &saved);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  const rlimit small{16 * 1024, saved.rlim_max};
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const Result<void> both =
      writePngAndFile(testImage(8, 8), png, PngCompression::Default, &manifest);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message().find("fig.json: write failed"), std::string::npos)
      << both.error().message();
  std::ifstream after(png, std::ios::binary);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(after)), {}), old);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    names.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(names, std::vector<std::string>{"fig.png"});
  ASSERT_TRUE(writePngAndFile(testImage(8, 8), png, PngCompression::Default, &manifest).ok());
  EXPECT_EQ(fs::file_size(json), big.size());
}

// Out of memory while decoding names the file and its size (it said only std::bad_alloc): the
// process's address space held to a little more than it uses, then a 4096x4096 PNG decoded.
// (Not a Png* test: image.png_under_valgrind runs those, and valgrind needs more room.)
TEST(DecodingMemory, OutOfMemoryNamesTheImage) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than any limit allows";
#else
  const std::vector<std::uint8_t> png = encodePng(Image(4096, 4096), PngCompression::Fast);
  long long usedKb = 0;
  {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("VmSize:", 0) == 0) {
        usedKb = std::stoll(line.substr(7));
      }
    }
  }
  ASSERT_GT(usedKb, 0);
  rlimit saved{};
  ::getrlimit(RLIMIT_AS, &saved);
  const rlimit tight{static_cast<rlim_t>(usedKb + 48 * 1024) * 1024, saved.rlim_max};
  ASSERT_EQ(::setrlimit(RLIMIT_AS, &tight), 0);
  const Result<Image> status = decodePng(png, "big.png");
  ::setrlimit(RLIMIT_AS, &saved);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message(),
            "big.png: not enough memory to decode its 4096x4096 pixels (about 128 MiB)");
#endif
}

// A set whose last file cannot be renamed into place (a folder holds its name) leaves the set
// that was there before, byte for byte: the files renamed before it are put back, not removed
// (a .pdf_tex that could not be written deleted the previous good PDF).
TEST_F(PngTest, AFailedSetLeavesThePreviousSet) {
  const std::string first = (folder_ / "fig.pdf").string();
  const std::string second = (folder_ / "fig.pdf_tex").string();
  const std::string old = "the previous figure";
  std::ofstream(first, std::ios::binary) << old;
  fs::create_directories(second);
  const std::string a = "new figure";
  const std::string b = "new labels";
  const Result<void> failed = writeFilesAtomically(
      {FileBytes{first, reinterpret_cast<const std::uint8_t*>(a.data()), a.size()},
       FileBytes{second, reinterpret_cast<const std::uint8_t*>(b.data()), b.size()}});
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message().find("fig.pdf_tex: cannot rename"), std::string::npos)
      << failed.error().message();
  EXPECT_EQ(failed.error().file, second);  // which of the set failed, for the caller to name it
  std::ifstream after(first, std::ios::binary);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(after)), {}), old);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"fig.pdf", "fig.pdf_tex"}));
  // Without a previous file the one renamed before goes: neither is left.
  fs::remove(first);
  ASSERT_FALSE(writeFilesAtomically(
                   {FileBytes{first, reinterpret_cast<const std::uint8_t*>(a.data()), a.size()},
                    FileBytes{second, reinterpret_cast<const std::uint8_t*>(b.data()), b.size()}})
                   .ok());
  EXPECT_FALSE(fs::exists(first));
}

// Regression: PNG bytes were written under any name ("fig.pdf"). Only .png names
// (any case) are written; others are refused with the extension named, and nothing is left.
TEST_F(PngTest, WritesOnlyUnderPngNames) {
  for (const char* name : {"a.png", "B.PNG", "c.d.Png"}) {
    EXPECT_TRUE(checkImageFileName(name).ok()) << name;
  }
  for (const char* name : {"fig.pdf", "fig.svg", "fig.jpg", "figure", ".png", "dir.png/x"}) {
    const Result<void> status = writePng(testImage(4, 4), (folder_ / name).string());
    ASSERT_FALSE(status.ok()) << name;
    EXPECT_NE(status.error().message().find("it writes .png"), std::string::npos)
        << status.error().message();
  }
  EXPECT_NE(checkImageFileName("fig.pdf").error().message().find(".pdf"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(folder_));
}

// A dpi is written as a pHYs chunk in pixels per metre (300 dpi: 11811), before the pixels and
// checked by its CRC (stb_image and libpng read the file), and read back.
TEST_F(PngTest, DpiIsWrittenAsPhys) {
  Image image = testImage(8, 8);
  image.dpi = 300.0;
  const std::string path = (folder_ / "dpi.png").string();
  ASSERT_TRUE(writePng(image, path).ok());
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = bytes.find("pHYs");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(at, bytes.find("IDAT"));
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(bytes[k]); };
  const std::uint32_t perMetre = (std::uint32_t(byte(at + 4)) << 24) |
                                 (std::uint32_t(byte(at + 5)) << 16) |
                                 (std::uint32_t(byte(at + 6)) << 8) | byte(at + 7);
  EXPECT_EQ(perMetre, 11811u);
  EXPECT_EQ(byte(at + 12), 1);  // metres
  Image back;
  auto read338 = readPng(path);
  ASSERT_TRUE(read338.ok());
  back = std::move(read338).value();
  EXPECT_NEAR(back.dpi, 300.0, 0.01);
  EXPECT_EQ(back.rgba, image.rgba);
  // None without a dpi.
  ASSERT_TRUE(writePng(testImage(8, 8), path).ok());
  std::ifstream again(path, std::ios::binary);
  const std::string plain((std::istreambuf_iterator<char>(again)), {});
  EXPECT_EQ(plain.find("pHYs"), std::string::npos);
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
  for (const std::string& path : {truncated, text, (folder_ / "missing.png").string()}) {
    const Result<Image> status = readPng(path);
    ASSERT_FALSE(status.ok()) << path;
    EXPECT_EQ(status.error().file, path);
    EXPECT_NE(status.error().message().find(path), std::string::npos) << status.error().message();
  }
  // The header's size is checked before decoding.
  const Result<Image> big = readPng(good, 64 * 63);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message().find("64x64"), std::string::npos) << big.error().message();
}

struct ExpectedPng {
  const char* file;
  std::vector<std::array<int, 4>> pixels;  // row by row, RGBA8
};

// Every colour type and depth a user's golden may have, read as RGBA8.
TEST(PngInput, AllColourTypes) {
  const std::vector<ExpectedPng> cases = {
      {"grey8.png",
       {{0, 0, 0, 255},
        {100, 100, 100, 255},
        {255, 255, 255, 255},
        {50, 50, 50, 255},
        {150, 150, 150, 255},
        {200, 200, 200, 255}}},
      {"grey16.png",
       {{0, 0, 0, 255},
        {100, 100, 100, 255},
        {255, 255, 255, 255},
        {50, 50, 50, 255},
        {150, 150, 150, 255},
        {200, 200, 200, 255}}},
      {"greyalpha8.png",
       {{0, 0, 0, 255},
        {100, 100, 100, 128},
        {255, 255, 255, 0},
        {50, 50, 50, 10},
        {150, 150, 150, 20},
        {200, 200, 200, 30}}},
      {"rgb16.png",
       {{255, 0, 0, 255},
        {0, 255, 0, 255},
        {0, 0, 255, 255},
        {10, 20, 30, 255},
        {40, 50, 60, 255},
        {70, 80, 90, 255}}},
      {"rgba16.png",
       {{255, 0, 0, 255},
        {0, 255, 0, 128},
        {0, 0, 255, 0},
        {1, 2, 3, 4},
        {5, 6, 7, 8},
        {9, 10, 11, 12}}},
      {"palette8.png",
       {{255, 0, 0, 255},
        {0, 255, 0, 255},
        {0, 0, 255, 0x40},
        {0, 0, 255, 0x40},
        {0, 255, 0, 255},
        {255, 0, 0, 255}}},
      {"palette2.png",
       {{255, 0, 0, 255},
        {0, 255, 0, 255},
        {0, 0, 255, 0x40},
        {0, 0, 255, 0x40},
        {0, 255, 0, 255},
        {255, 0, 0, 255}}},
  };
  for (const ExpectedPng& c : cases) {
    Image image;
    const Result<Image> status =
        readPng(std::string(rotviz::test::testDataDir()) + "/png/" + c.file);
    if (status.ok()) {
      image = *status;
    }
    ASSERT_TRUE(status.ok()) << status.error().message();
    ASSERT_EQ(image.width, 3) << c.file;
    ASSERT_EQ(image.height, 2) << c.file;
    for (int i = 0; i < 6; ++i) {
      const std::uint8_t* p = image.pixel(i % 3, i / 3);
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(p[k], c.pixels[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)])
            << c.file << " pixel " << i << " channel " << k;
      }
    }
  }
}

}  // namespace
}  // namespace rotviz::image

namespace rotviz::image {
namespace {

// Reads `bytes` through stb_image alone, the reference for the fast path.
std::vector<std::uint8_t> stbPixels(const std::vector<std::uint8_t>& bytes, int* w, int* h) {
  unsigned char* pixels = stb::loadRgba(bytes.data(), static_cast<int>(bytes.size()), w, h);
  EXPECT_NE(pixels, nullptr) << stb::failureReason();
  if (pixels == nullptr) {
    return {};
  }
  std::vector<std::uint8_t> out(pixels, pixels + static_cast<std::size_t>(*w) * *h * 4);
  stb::release(pixels);
  return out;
}

std::vector<std::uint8_t> fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The fast path (libdeflate + rotviz's unfiltering, png_decode.cpp) reads every filter of every
// colour type it takes exactly as stb_image does; the PNGs it leaves alone (palette, 16-bit)
// still read through stb_image.
TEST(PngFastPath, SameAsStbImage) {
  const std::string dir = std::string(rotviz::test::testDataDir()) + "/";
  int fast = 0;
  for (const char* name :
       {"png/filtered-grey.png", "png/filtered-grey-alpha.png", "png/filtered-rgb.png",
        "png/filtered-rgba.png", "pixelmatch/1a.png", "pixelmatch/4a.png", "pixelmatch/7a.png",
        "pixelmatch/2a.png", "png/palette8.png", "png/rgb16.png"}) {
    const std::vector<std::uint8_t> bytes = fileBytes(dir + name);
    ASSERT_FALSE(bytes.empty()) << name;
    int w = 0;
    int h = 0;
    const std::vector<std::uint8_t> reference = stbPixels(bytes, &w, &h);
    Image image;
    const Result<FastDecode> how = decodeCommonPng(bytes, kDefaultMaxPixels, &image);
    ASSERT_TRUE(how.ok()) << name << ": " << how.error().message();
    fast += *how == FastDecode::Decoded ? 1 : 0;
    if (*how == FastDecode::Decoded) {
      EXPECT_EQ(image.width, w) << name;
      EXPECT_EQ(image.height, h) << name;
      EXPECT_TRUE(image.rgba == reference) << name << ": the fast path reads other pixels";
    }
    const Result<Image> read = decodePng(bytes, name);
    ASSERT_TRUE(read.ok()) << name;
    EXPECT_TRUE(read->rgba == reference) << name;
  }
  EXPECT_EQ(fast, 6);  // all but the palette (2a, 7a, palette8) and 16-bit files
  // rotviz's own encoder with each of its filters.
  std::mt19937 random(7);
  Image noise(53, 17);
  for (std::uint8_t& byte : noise.rgba) {
    byte = static_cast<std::uint8_t>(random());
  }
  for (int filter = 0; filter <= 4; ++filter) {
    int length = 0;
    unsigned char* png =
        stb::writePngToMemory(noise.rgba.data(), noise.width, noise.height, 6, filter, &length);
    ASSERT_NE(png, nullptr);
    const std::vector<std::uint8_t> bytes(png, png + length);
    stb::release(png);
    Image image;
    const Result<FastDecode> how = decodeCommonPng(bytes, kDefaultMaxPixels, &image);
    ASSERT_TRUE(how.ok()) << how.error().message();
    ASSERT_EQ(*how, FastDecode::Decoded);
    EXPECT_TRUE(image.rgba == noise.rgba) << "filter " << filter;
  }
}

// Regression: a header beyond the pixel limit is refused before any pixel memory is taken,
// on the fast path as before.
TEST(PngFastPath, RefusesTooManyPixels) {
  const std::vector<std::uint8_t> bytes =
      fileBytes(std::string(rotviz::test::testDataDir()) + "/png/filtered-rgba.png");
  Image image;
  const Result<FastDecode> how = decodeCommonPng(bytes, 100, &image);
  ASSERT_FALSE(how.ok());
  EXPECT_NE(how.error().message().find("37x23"), std::string::npos) << how.error().message();
}

}  // namespace
}  // namespace rotviz::image

namespace rotviz::image {
namespace {

std::string pngCase(const char* name) {
  return std::string(rotviz::test::testDataDir()) + "/png/" + name;
}

// Regression: a palette index past the palette made stb_image read memory it never
// wrote (valgrind: 1,849 errors), and those bytes reached --diff-out and the metrics. Such an
// index is now defined as libpng reads it, opaque black, plain and interlaced alike.
TEST(PngSecurity, PaletteIndexPastTheEndIsOpaqueBlack) {
  const std::array<std::uint8_t, 4> red = {255, 0, 0, 128};
  const std::array<std::uint8_t, 4> black = {0, 0, 0, 255};
  const auto pixelIs = [](const Image& image, int x, int y, const std::array<std::uint8_t, 4>& c) {
    const std::uint8_t* p = image.pixel(x, y);
    return p[0] == c[0] && p[1] == c[1] && p[2] == c[2] && p[3] == c[3];
  };
  Image plain;
  auto read547 = readPng(pngCase("palette-index-past-end.png"));
  ASSERT_TRUE(read547.ok());
  plain = std::move(read547).value();
  ASSERT_EQ(plain.width, 2);
  EXPECT_TRUE(pixelIs(plain, 0, 0, red));
  EXPECT_TRUE(pixelIs(plain, 1, 0, black));
  Image interlaced;
  auto read552 = readPng(pngCase("palette-index-past-end-interlaced.png"));
  ASSERT_TRUE(read552.ok());
  interlaced = std::move(read552).value();
  ASSERT_EQ(interlaced.width, 3);
  const char* expected[3] = {"rbb", "rbr", "rbb"};
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      EXPECT_TRUE(pixelIs(interlaced, x, y, expected[y][x] == 'r' ? red : black)) << x << "," << y;
    }
  }
}

// Regression: data that inflates far past what the header needs (an 8x8 image whose
// stream holds 16 MiB) was inflated in full. It is refused once it passes the header's size,
// for the fast path's kinds and stb_image's alike.
TEST(PngSecurity, DecompressionBombIsRefused) {
  for (const char* name : {"bomb-rgba.png", "bomb-palette.png"}) {
    const Result<Image> status = readPng(pngCase(name));
    ASSERT_FALSE(status.ok()) << name;
    EXPECT_NE(status.error().message().find("inflates to more than"), std::string::npos)
        << status.error().message();
    EXPECT_NE(status.error().message().find(name), std::string::npos) << status.error().message();
  }
}

}  // namespace
}  // namespace rotviz::image

namespace rotviz::image {
namespace {

// Every PNG of the fuzz corpus and of the input cases decodes or is refused with a message, and
// two reads give the same pixels. Run under valgrind (the ctest image.png_under_valgrind), this
// replays the corpus with a check for uninitialised memory, which the fuzzer's ASan does not
// make.
TEST(PngSecurity, CorpusDecodesTheSameTwice) {
  int files = 0;
  for (const std::string& folder :
       {std::string(rotviz::test::sourceDir()) + "/tests/fuzz/corpus/png",
        std::string(rotviz::test::testDataDir()) + "/png"}) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".png" && folder.find("corpus") == std::string::npos) {
        continue;
      }
      Image first;
      Image second;
      const Result<Image> a = readPng(entry.path().string());
      if (a.ok()) {
        first = *a;
      }
      const Result<Image> b = readPng(entry.path().string());
      if (b.ok()) {
        second = *b;
      }
      EXPECT_EQ(a.ok(), b.ok()) << entry.path();
      if (a.ok()) {
        EXPECT_TRUE(first.rgba == second.rgba) << entry.path();
      } else {
        EXPECT_NE(a.error().message().find(entry.path().string()), std::string::npos)
            << a.error().message();
      }
      ++files;
    }
  }
  EXPECT_GE(files, 25);
}

}  // namespace
}  // namespace rotviz::image
