// rotviz's comparison against pixelmatch 7.2.0's own test suite (mapbox/pixelmatch,
// test/test.js; fixtures in tests/data/pixelmatch/, ISC licence): every case's mismatch count,
// its diff image byte for byte, and the anti-aliased pixels that image shows, count for count.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>

#include "../support/paths.hpp"
#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"

namespace rotviz::image {
namespace {

Image fixture(const std::string& name) {
  Result<Image> image =
      readPng(std::string(rotviz::test::testDataDir()) + "/pixelmatch/" + name + ".png");
  EXPECT_TRUE(image.ok()) << image.error().message();
  return image.ok() ? std::move(image).value() : Image{};
}

long long pixelsOf(const Image& image, Rgb colour) {
  long long count = 0;
  for (std::size_t k = 0; k + 3 < image.rgba.size(); k += 4) {
    const std::uint8_t* p = &image.rgba[k];
    count += p[0] == colour.r && p[1] == colour.g && p[2] == colour.b && p[3] == 255 ? 1 : 0;
  }
  return count;
}

struct Case {
  const char* a;
  const char* b;
  const char* diff;
  DiffOptions options;
  long long mismatch;  // test.js's expected count
};

DiffOptions with(double threshold) {
  DiffOptions o;
  o.threshold = threshold;
  return o;
}

std::vector<Case> cases() {
  DiffOptions mask = with(0.05);
  mask.diffMask = true;
  DiffOptions emptyMask = with(0.0);
  emptyMask.diffMask = true;
  DiffOptions second = with(0.05);
  second.alpha = 0.5;
  second.aaColor = Rgb{0, 192, 0};
  second.diffColor = Rgb{255, 0, 255};
  DiffOptions alt;
  alt.diffColorAlt = Rgb{0, 255, 0};
  return {
      {"1a", "1b", "1diff", with(0.05), 143},
      {"1a", "1b", "1diffdefaultthreshold", DiffOptions{}, 106},
      {"1a", "1b", "1diffmask", mask, 143},
      {"1a", "1a", "1emptydiffmask", emptyMask, 0},
      {"2a", "2b", "2diff", second, 12437},
      {"3a", "3b", "3diff", with(0.05), 212},
      {"4a", "4b", "4diff", with(0.05), 36049},
      {"5a", "5b", "5diff", with(0.05), 6},
      {"6a", "6b", "6diff", with(0.05), 51},
      {"6a", "6a", "6empty", with(0.0), 0},
      {"7a", "7b", "7diff", alt, 2448},
      {"8a", "5b", "8diff", with(0.05), 32896},
  };
}

TEST(Pixelmatch, FixturesCountForCount) {
  for (Case c : cases()) {
    const std::string name = std::string(c.a) + " vs " + c.b + " -> " + c.diff;
    const Image a = fixture(c.a);
    const Image b = fixture(c.b);
    const Image expected = fixture(c.diff);
    c.options.makeDiffImage = true;
    const DiffReport report = compareImages(a, b, c.options);
    ASSERT_FALSE(report.sizeMismatch) << name;
    EXPECT_EQ(report.diffPixels, c.mismatch) << name;
    EXPECT_TRUE(report.diffImage.rgba == expected.rgba) << name << ": the diff image differs";
    // pixelmatch does not return its anti-aliased count; its diff image shows it (except
    // with diffMask, which leaves anti-aliased pixels out).
    if (!c.options.diffMask) {
      EXPECT_EQ(report.aaPixels, pixelsOf(expected, c.options.aaColor)) << name;
    }
    // Without a diff image the count is the same (test.js's mismatch2).
    c.options.makeDiffImage = false;
    EXPECT_EQ(compareImages(a, b, c.options).diffPixels, c.mismatch) << name;
  }
}

// test.js: "checkerboard: false blends semi-transparent pixels against white": 50 %
// transparent black and opaque grey look the same on white, not on the checkerboard.
TEST(Pixelmatch, CheckerboardCountsAnAlphaChange) {
  Image a(1, 1);
  a.rgba = {0, 0, 0, 128};
  Image b(1, 1);
  b.rgba = {127, 127, 127, 255};
  DiffOptions white;
  white.blend = Blend::White;
  EXPECT_EQ(compareImages(a, b, white).diffPixels, 0);
  EXPECT_EQ(compareImages(a, b, DiffOptions{}).diffPixels, 1);
}

// Regression: a transparent image passed as equal to an opaque white one (alpha
// was blended over white, pixelmatch 6's rule). On the checkerboard it differs everywhere.
TEST(Pixelmatch, TransparentIsNotWhite) {
  Image transparent(8, 8);
  for (std::size_t k = 0; k < transparent.rgba.size(); k += 4) {
    transparent.rgba[k] = transparent.rgba[k + 1] = transparent.rgba[k + 2] = 255;
  }
  Image white = transparent;
  for (std::size_t k = 3; k < white.rgba.size(); k += 4) {
    white.rgba[k] = 255;
  }
  EXPECT_EQ(compareImages(transparent, white, DiffOptions{}).diffPixels, 64);
  DiffOptions old;
  old.blend = Blend::White;
  EXPECT_EQ(compareImages(transparent, white, old).diffPixels, 0);
}

// test.js: images of other sizes are not compared (pixelmatch throws; rotviz reports it).
TEST(Pixelmatch, SizeMismatchIsReported) {
  EXPECT_TRUE(compareImages(Image(2, 1), Image(1, 2), DiffOptions{}).sizeMismatch);
}

}  // namespace
}  // namespace rotviz::image
