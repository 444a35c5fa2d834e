// The comparison: pixelmatch's per-pixel test on hand-made images whose answers follow from its
// formulas (YIQ distance, alpha over white, anti-aliasing), and the whole-image metrics.
#include "rotviz/image/diff.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rotviz::image {
namespace {

Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = a;
    }
  }
  return image;
}

void set(Image& image, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::uint8_t* p = image.pixel(x, y);
  p[0] = r;
  p[1] = g;
  p[2] = b;
  p[3] = 255;
}

TEST(Diff, IdenticalImages) {
  const Image a = filled(20, 10, 10, 20, 30);
  const DiffReport r = compareImages(a, a, {});
  EXPECT_EQ(r.diffPixels, 0);
  EXPECT_EQ(r.aaPixels, 0);
  EXPECT_EQ(r.maxDelta, 0);
  EXPECT_FALSE(r.psnr.has_value());  // infinite
  EXPECT_EQ(r.comparedPixels, 200);
}

TEST(Diff, OneStrongPixel) {
  const Image a = filled(20, 10, 255, 255, 255);
  Image b = a;
  set(b, 5, 5, 0, 0, 0);
  DiffOptions options;
  options.makeDiffImage = true;
  const DiffReport r = compareImages(a, b, options);
  EXPECT_EQ(r.diffPixels, 1);
  EXPECT_DOUBLE_EQ(r.diffRatio, 1.0 / 200.0);
  EXPECT_EQ(r.maxDelta, 255);
  EXPECT_NEAR(r.mae, 3.0 * 255.0 / (4.0 * 200.0), 1e-12);
  EXPECT_NEAR(r.rmse, std::sqrt(3.0 * 255.0 * 255.0 / 800.0), 1e-9);
  EXPECT_NEAR(*r.psnr, 20.0 * std::log10(255.0 / r.rmse), 1e-9);
  const std::uint8_t* red = r.diffImage.pixel(5, 5);
  EXPECT_EQ(red[0], 255);
  EXPECT_EQ(red[1], 0);
  EXPECT_EQ(red[2], 0);
}

// For a grey change of Δ the YIQ distance is 0.5053·Δ² (I and Q vanish, Y's weights sum to 1),
// and threshold 0.1 allows 35215·0.01 = 352.15: Δ = 26 passes, Δ = 27 does not.
TEST(Diff, ThresholdOnThePixelmatchScale) {
  const Image a = filled(8, 8, 100, 100, 100);
  for (const auto& [delta, differs] : {std::pair{26, false}, std::pair{27, true}}) {
    const auto v = static_cast<std::uint8_t>(100 + delta);
    const DiffReport r = compareImages(a, filled(8, 8, v, v, v), {});
    EXPECT_EQ(r.diffPixels + r.aaPixels > 0, differs) << delta;
  }
  DiffOptions exact;
  exact.threshold = 0.0;
  EXPECT_EQ(compareImages(a, filled(8, 8, 101, 100, 100), exact).diffPixels, 64);
}

// By default semi-transparent pixels are blended over pixelmatch 7's checkerboard, so that
// transparent is not white; Blend::White is pixelmatch 6's rule, under which
// transparent black is white.
TEST(Diff, AlphaOverCheckerboardOrWhite) {
  const Image transparent = filled(4, 4, 0, 0, 0, 0);
  const Image white = filled(4, 4, 255, 255, 255);
  EXPECT_EQ(compareImages(transparent, white, {}).diffPixels, 16);
  DiffOptions old;
  old.blend = Blend::White;
  const DiffReport r = compareImages(transparent, white, old);
  EXPECT_EQ(r.diffPixels, 0);
  EXPECT_EQ(r.maxDelta, 255);  // the raw channels still differ
}

// An edge pixel with a darker and a brighter neighbour, both in flat areas of both images, is
// anti-aliasing: reported apart, counted only with includeAntialiased.
TEST(Diff, AntialiasedEdgePixels) {
  Image a = filled(9, 9, 255, 255, 255);
  for (int y = 0; y < 9; ++y) {
    for (int x = 5; x < 9; ++x) {
      set(a, x, y, 0, 0, 0);
    }
  }
  Image b = a;
  set(b, 4, 4, 128, 128, 128);  // a grey step on the edge
  const DiffReport r = compareImages(a, b, {});
  EXPECT_EQ(r.diffPixels, 0);
  EXPECT_EQ(r.aaPixels, 1);
  DiffOptions counted;
  counted.includeAntialiased = true;
  EXPECT_EQ(compareImages(a, b, counted).diffPixels, 1);
}

TEST(Diff, IgnoredRegionsAndMask) {
  const Image a = filled(10, 10, 255, 255, 255);
  Image b = a;
  set(b, 2, 2, 0, 0, 0);
  set(b, 7, 7, 0, 0, 0);
  DiffOptions options;
  options.ignore.push_back({0, 0, 5, 5});
  EXPECT_EQ(compareImages(a, b, options).diffPixels, 1);
  Image mask = filled(10, 10, 0, 0, 0, 255);
  set(mask, 7, 7, 255, 255, 255);
  options.mask = &mask;
  const DiffReport r = compareImages(a, b, options);
  EXPECT_EQ(r.diffPixels, 0);
  EXPECT_EQ(r.comparedPixels, 100 - 25 - 1);
}

// What a mask pixel means (DiffOptions::mask), at each corner of its colour cube: only an
// opaque (alpha above 0) pixel that is not black leaves its pixel out. Transparent white,
// transparent black and opaque black leave it in.
TEST(Diff, MaskCornerColours) {
  const Image a = filled(1, 1, 255, 255, 255);
  const Image b = filled(1, 1, 0, 0, 0);
  struct Corner {
    std::uint8_t r, g, b, alpha;
    bool leftOut;
  };
  for (const Corner c :
       {Corner{255, 255, 255, 255, true}, Corner{0, 0, 0, 255, false},
        Corner{255, 255, 255, 0, false}, Corner{0, 0, 0, 0, false}, Corner{0, 0, 255, 128, true}}) {
    const Image mask = filled(1, 1, c.r, c.g, c.b, c.alpha);
    DiffOptions options;
    options.mask = &mask;
    const DiffReport r = compareImages(a, b, options);
    EXPECT_EQ(r.comparedPixels, c.leftOut ? 0 : 1) << int(c.r) << " " << int(c.alpha);
    EXPECT_EQ(r.diffPixels, c.leftOut ? 0 : 1) << int(c.r) << " " << int(c.alpha);
  }
}

TEST(Diff, SizeMismatchIsReported) {
  const DiffReport r = compareImages(filled(4, 4, 0, 0, 0), filled(4, 5, 0, 0, 0), {});
  EXPECT_TRUE(r.sizeMismatch);
}

TEST(Diff, Ssim) {
  Image a = filled(32, 32, 0, 0, 0);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const auto v = static_cast<std::uint8_t>((x * 7 + y * 3) % 256);
      set(a, x, y, v, v, v);
    }
  }
  DiffOptions options;
  options.computeSsim = true;
  EXPECT_NEAR(*compareImages(a, a, options).ssim, 1.0, 1e-12);
  Image b = a;
  for (int y = 0; y < 32; y += 2) {
    for (int x = 0; x < 32; x += 3) {
      set(b, x, y, 255, 0, 0);
    }
  }
  const double ssim = *compareImages(a, b, options).ssim;
  EXPECT_LT(ssim, 0.9);
  EXPECT_GT(ssim, -1.0);
}

}  // namespace
}  // namespace rotviz::image
