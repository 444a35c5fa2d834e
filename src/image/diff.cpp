#include "rotviz/image/diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rotviz::image {
namespace {

// pixelmatch's scale: the largest possible YIQ distance is 35215, and the threshold applies to
// its square root, so a pixel differs when delta > 35215 · t².
constexpr double kMaxYiqDelta = 35215.0;

// pixelmatch 7.2.0 (index.js, ISC licence), written again: every expression in the order it
// evaluates them, so that its doubles, and so its counts, come out the same.

double luma(double r, double g, double b) {
  return r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
}
double inPhase(double r, double g, double b) {
  return r * 0.59597799 - g * 0.27417610 - b * 0.32180189;
}
double quadrature(double r, double g, double b) {
  return r * 0.21147017 - g * 0.52261711 + b * 0.31114694;
}

bool samePixel(const std::uint8_t* p, const std::uint8_t* q) {
  return std::memcmp(p, q, 4) == 0;
}

// The per-channel differences of two pixels, blended over the background where either is not
// opaque: (c1·a1 − c2·a2 − bg·Δa)/255, zero when both blend to the same colour. The
// checkerboard is pixelmatch's, keyed by the byte offset `k` of the (centre) pixel.
struct ChannelDelta {
  double r, g, b;
};

ChannelDelta channelDelta(const std::uint8_t* p, const std::uint8_t* q, long long k, Blend blend) {
  const int da = int(p[3]) - int(q[3]);
  if (p[3] == 255 && q[3] == 255) {
    return {double(int(p[0]) - int(q[0])), double(int(p[1]) - int(q[1])),
            double(int(p[2]) - int(q[2]))};
  }
  double rb = 255.0;
  double gb = 255.0;
  double bb = 255.0;
  if (blend == Blend::Checkerboard) {
    const double kd = static_cast<double>(k);
    rb = 48.0 + 159.0 * double(k % 2);
    gb = 48.0 + 159.0 * double(static_cast<long long>(kd / 1.618033988749895) % 2);
    bb = 48.0 + 159.0 * double(static_cast<long long>(kd / 2.618033988749895) % 2);
  }
  const auto channel = [&](int c, double background) {
    return (double(int(p[c]) * int(p[3]) - int(q[c]) * int(q[3])) - background * da) / 255.0;
  };
  return {channel(0, rb), channel(1, gb), channel(2, bb)};
}

// The squared YIQ distance of two different pixels, negative when the first is the brighter
// (the second the darker: pixelmatch's sign, which picks diffColorAlt).
double colorDelta(const std::uint8_t* p, const std::uint8_t* q, long long k, Blend blend) {
  const ChannelDelta d = channelDelta(p, q, k, blend);
  const double y = luma(d.r, d.g, d.b);
  const double i = inPhase(d.r, d.g, d.b);
  const double qd = quadrature(d.r, d.g, d.b);
  const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * qd * qd;
  return y > 0 ? -delta : delta;
}

// The signed brightness difference of the centre pixel and a neighbour, for the detector.
double brightnessDelta(const std::uint8_t* center, const std::uint8_t* neighbour, long long k,
                       Blend blend) {
  if (samePixel(center, neighbour)) {
    return 0.0;
  }
  const ChannelDelta d = channelDelta(center, neighbour, k, blend);
  return luma(d.r, d.g, d.b);
}

// True when at least 3 of the pixel's neighbours equal it exactly (edge pixels count the
// missing outside as one): a flat area, not an anti-aliased edge.
bool hasManySiblings(const Image& image, int x1, int y1) {
  const int x0 = std::max(x1 - 1, 0);
  const int y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, image.width - 1);
  const int y2 = std::min(y1 + 1, image.height - 1);
  int zeroes = x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2 ? 1 : 0;
  const std::uint8_t* center = image.pixel(x1, y1);
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) {
        continue;
      }
      zeroes += samePixel(center, image.pixel(x, y)) ? 1 : 0;
      if (zeroes > 2) {
        return true;
      }
    }
  }
  return false;
}

// pixelmatch's anti-aliasing detector (after Vysniauskas, "Anti-aliased pixel and intensity
// slope detector", 2009): the pixel lies between a darker and a brighter neighbour, and one of
// those sits in a flat area of both images.
bool antialiased(const Image& image, int x1, int y1, const Image& other, Blend blend) {
  const int x0 = std::max(x1 - 1, 0);
  const int y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, image.width - 1);
  const int y2 = std::min(y1 + 1, image.height - 1);
  const long long k = (static_cast<long long>(y1) * image.width + x1) * 4;
  int zeroes = x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2 ? 1 : 0;
  double darkest = 0.0;
  double brightest = 0.0;
  int minX = 0;
  int minY = 0;
  int maxX = 0;
  int maxY = 0;
  const std::uint8_t* center = image.pixel(x1, y1);
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) {
        continue;
      }
      const double delta = brightnessDelta(center, image.pixel(x, y), k, blend);
      if (delta == 0.0) {
        ++zeroes;
        if (zeroes > 2) {
          return false;  // more than two equal neighbours: not an edge
        }
      } else if (delta < darkest) {
        darkest = delta;
        minX = x;
        minY = y;
      } else if (delta > brightest) {
        brightest = delta;
        maxX = x;
        maxY = y;
      }
    }
  }
  if (darkest == 0.0 || brightest == 0.0) {
    return false;  // not between a darker and a brighter neighbour
  }
  return (hasManySiblings(image, minX, minY) && hasManySiblings(other, minX, minY)) ||
         (hasManySiblings(image, maxX, maxY) && hasManySiblings(other, maxX, maxY));
}

// pixelmatch's faded grey of a pixel of the first image (drawGrayPixel), stored as its
// Uint8Array stores a number: truncated.
std::uint8_t fadedGrey(const std::uint8_t* p, double alpha) {
  const double value = 255.0 + (luma(p[0], p[1], p[2]) - 255.0) * alpha * double(p[3]) / 255.0;
  return static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0));
}

bool ignored(const DiffOptions& options, int x, int y) {
  for (const Region& r : options.ignore) {
    if (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height) {
      return true;
    }
  }
  if (options.mask != nullptr && x < options.mask->width && y < options.mask->height) {
    const std::uint8_t* m = options.mask->pixel(x, y);
    return m[3] != 0 && (m[0] | m[1] | m[2]) != 0;
  }
  return false;
}

// The luminance of each pixel blended over white, for SSIM.
std::vector<float> lumaPlane(const Image& image) {
  std::vector<float> plane(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const double a = p[3] / 255.0;
      const auto over = [a](double c) { return 255.0 + (c - 255.0) * a; };
      plane[static_cast<std::size_t>(y) * image.width + x] =
          static_cast<float>(luma(over(p[0]), over(p[1]), over(p[2])));
    }
  }
  return plane;
}

// Mean SSIM (Wang et al. 2004) of the luminance over 8×8 windows every 4 pixels.
double meanSsim(const Image& a, const Image& b) {
  const std::vector<float> pa = lumaPlane(a);
  const std::vector<float> pb = lumaPlane(b);
  constexpr int kWindow = 8;
  constexpr int kStep = 4;
  constexpr double c1 = (0.01 * 255) * (0.01 * 255);
  constexpr double c2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0.0;
  long long windows = 0;
  const int w = std::min(kWindow, a.width);
  const int h = std::min(kWindow, a.height);
  for (int y0 = 0; y0 + h <= a.height; y0 += kStep) {
    for (int x0 = 0; x0 + w <= a.width; x0 += kStep) {
      double ma = 0;
      double mb = 0;
      for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x) {
          ma += pa[static_cast<std::size_t>(y) * a.width + x];
          mb += pb[static_cast<std::size_t>(y) * a.width + x];
        }
      }
      const double n = double(w) * h;
      ma /= n;
      mb /= n;
      double va = 0;
      double vb = 0;
      double cov = 0;
      for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x) {
          const double da = pa[static_cast<std::size_t>(y) * a.width + x] - ma;
          const double db = pb[static_cast<std::size_t>(y) * a.width + x] - mb;
          va += da * da;
          vb += db * db;
          cov += da * db;
        }
      }
      va /= n - 1;
      vb /= n - 1;
      cov /= n - 1;
      sum += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  }
  return windows == 0 ? 1.0 : sum / static_cast<double>(windows);
}

}  // namespace

DiffReport compareImages(const Image& a, const Image& b, const DiffOptions& options) {
  DiffReport report;
  report.width = a.width;
  report.height = a.height;
  if (a.width != b.width || a.height != b.height) {
    report.sizeMismatch = true;
    return report;
  }
  const double maxDelta = kMaxYiqDelta * options.threshold * options.threshold;
  if (options.makeDiffImage) {
    report.diffImage = Image(a.width, a.height);  // transparent black: diffMask's background
  }
  const Rgb alt = options.diffColorAlt.value_or(options.diffColor);
  const bool leavesOut = !options.ignore.empty() || options.mask != nullptr;
  double absolute = 0.0;
  double squared = 0.0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      const std::uint8_t* q = b.pixel(x, y);
      // Most pixels of a golden test are equal: nothing to do for them without a diff image.
      if (!options.makeDiffImage && !leavesOut && samePixel(p, q)) {
        ++report.comparedPixels;
        continue;
      }
      std::uint8_t* out = options.makeDiffImage ? report.diffImage.pixel(x, y) : nullptr;
      const auto paint = [&](Rgb colour) {
        if (out != nullptr) {
          out[0] = colour.r;
          out[1] = colour.g;
          out[2] = colour.b;
          out[3] = 255;
        }
      };
      if (leavesOut && ignored(options, x, y)) {
        if (!options.diffMask) {
          paint(Rgb{235, 235, 245});  // left out: a pale tint
        }
        continue;
      }
      ++report.comparedPixels;
      const bool same = samePixel(p, q);
      if (!same) {
        for (int c = 0; c < 4; ++c) {
          const int d = std::abs(int(p[c]) - int(q[c]));
          report.maxDelta = std::max(report.maxDelta, d);
          absolute += d;
          squared += double(d) * d;
        }
      }
      const long long k = (static_cast<long long>(y) * a.width + x) * 4;
      const double delta = same ? 0.0 : colorDelta(p, q, k, options.blend);
      if (std::abs(delta) > maxDelta) {
        if (!options.includeAntialiased &&
            (antialiased(a, x, y, b, options.blend) || antialiased(b, x, y, a, options.blend))) {
          ++report.aaPixels;
          if (!options.diffMask) {
            paint(options.aaColor);  // not part of a mask, as in pixelmatch
          }
        } else {
          ++report.diffPixels;
          paint(delta < 0 ? alt : options.diffColor);
        }
      } else if (out != nullptr && !options.diffMask) {
        const std::uint8_t grey = fadedGrey(p, options.alpha);
        paint(Rgb{grey, grey, grey});
      }
    }
  }
  const double channels = 4.0 * static_cast<double>(std::max(report.comparedPixels, 1LL));
  report.mae = absolute / channels;
  report.rmse = std::sqrt(squared / channels);
  if (report.rmse > 0.0) {
    report.psnr = 20.0 * std::log10(255.0 / report.rmse);
  }
  report.diffRatio = report.comparedPixels == 0 ? 0.0
                                                : static_cast<double>(report.diffPixels) /
                                                      static_cast<double>(report.comparedPixels);
  if (options.computeSsim) {
    report.ssim = meanSsim(a, b);
  }
  return report;
}

}  // namespace rotviz::image
