// Image comparison for golden-image tests: pixelmatch's per-pixel test (a perceptual colour
// distance in YIQ space, alpha blended over white, anti-aliased pixels detected and not counted
// unless asked), plus the usual whole-image metrics and a diff image.
#pragma once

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

struct DiffOptions {
  // Per-pixel threshold on pixelmatch's scale: 0 exact, 1 anything goes; 0.1 by default.
  double threshold = 0.1;
  bool includeAntialiased = false;  // count anti-aliased pixels as differences
  std::vector<Region> ignore;       // regions left out of the comparison
  const Image* mask = nullptr;      // pixels where the mask is not transparent black are left out
  bool computeSsim = false;
  bool makeDiffImage = false;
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
  Image diffImage;  // the first image faded to grey, differing pixels red, anti-aliased yellow
};

// Compares two images of the same size (a size mismatch is reported, not compared).
DiffReport compareImages(const Image& a, const Image& b, const DiffOptions& options);

}  // namespace rotviz::image
