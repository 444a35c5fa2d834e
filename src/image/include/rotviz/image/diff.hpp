// Image comparison for golden-image tests: pixelmatch 7.2.0's per-pixel test (a perceptual
// colour distance in YIQ space; semi-transparent pixels blended over pixelmatch's
// checkerboard, so that an alpha change counts, or over white as pixelmatch 6 did; anti-aliased
// pixels detected and not counted unless asked), plus the usual whole-image metrics and a diff
// image. Its counts and diff images equal pixelmatch 7.2.0's on that project's own test
// fixtures (tests/image/pixelmatch_test.cpp), with its arithmetic done in the same order.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/image/image.hpp"

namespace rotviz::image {

struct Region {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

// What semi-transparent pixels are blended over before they are compared.
enum class Blend {
  Checkerboard,  // pixelmatch 7's default: a dark pattern, so transparent ≠ opaque white
  White,         // pixelmatch 6's rule (7's checkerboard: false)
};

struct Rgb {
  std::uint8_t r, g, b;
};

struct DiffOptions {
  // Per-pixel threshold on pixelmatch's scale: 0 exact, 1 anything goes; 0.1 by default.
  double threshold = 0.1;
  bool includeAntialiased = false;  // count anti-aliased pixels as differences
  Blend blend = Blend::Checkerboard;
  std::vector<Region> ignore;  // regions left out of the comparison
  // A mask image: a pixel is left out where the mask's pixel is opaque or partly so (alpha
  // above 0) and not black (any of R, G, B above 0). Transparent mask pixels, whatever their
  // colour, and black ones leave their pixel in. Pixels beyond the mask's size are compared.
  const Image* mask = nullptr;
  bool computeSsim = false;
  bool makeDiffImage = false;
  // The diff image, as pixelmatch draws it: the first image faded to grey (alpha: its opacity),
  // differing pixels in diffColor (diffColorAlt where the second image is the darker),
  // anti-aliased ones in aaColor; with diffMask only the differing pixels, on transparent.
  double alpha = 0.1;
  Rgb aaColor{255, 255, 0};
  Rgb diffColor{255, 0, 0};
  std::optional<Rgb> diffColorAlt;
  bool diffMask = false;
};

struct DiffReport {
  bool sizeMismatch = false;
  int width = 0;
  int height = 0;
  long long diffPixels = 0;  // differing pixels, anti-aliased ones excluded unless included
  long long aaPixels = 0;    // pixels over the threshold judged anti-aliasing
  long long comparedPixels = 0;
  double diffRatio = 0.0;      // diffPixels / comparedPixels
  int maxDelta = 0;            // largest difference of one channel, 0..255
  double mae = 0.0;            // mean absolute difference per channel (RGBA), 0..255
  double rmse = 0.0;           // root mean square difference per channel, 0..255
  std::optional<double> psnr;  // dB; none when the images are identical (infinite)
  std::optional<double> ssim;  // mean SSIM of the luminance, 8×8 windows, when asked
  Image diffImage;  // as DiffOptions describes; left-out pixels pale blue-grey (not with diffMask)
};

// Compares two images of the same size (a size mismatch is reported, not compared).
DiffReport compareImages(const Image& a, const Image& b, const DiffOptions& options);

}  // namespace rotviz::image
