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

// A channel blended over white with alpha a in [0, 1].
double overWhite(double channel, double alpha) {
  return 255.0 + (channel - 255.0) * alpha;
}

double luma(double r, double g, double b) {
  return r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
}
double inPhase(double r, double g, double b) {
  return r * 0.59597799 - g * 0.27417610 - b * 0.32180189;
}
double quadrature(double r, double g, double b) {
  return r * 0.21147017 - g * 0.52261711 + b * 0.31114694;
}

struct Blended {
  double r, g, b;
};

Blended blended(const std::uint8_t* p) {
  if (p[3] == 255) {
    return {double(p[0]), double(p[1]), double(p[2])};
  }
  const double a = p[3] / 255.0;
  return {overWhite(p[0], a), overWhite(p[1], a), overWhite(p[2], a)};
}

bool samePixel(const std::uint8_t* p, const std::uint8_t* q) {
  return std::memcmp(p, q, 4) == 0;
}

// The squared YIQ distance of two pixels, negative when the first is brighter (pixelmatch's
// sign convention); with lumaOnly, the signed luma difference instead.
double colorDelta(const std::uint8_t* p, const std::uint8_t* q, bool lumaOnly) {
  if (samePixel(p, q)) {
    return 0.0;
  }
  const Blended c1 = blended(p);
  const Blended c2 = blended(q);
  const double y1 = luma(c1.r, c1.g, c1.b);
  const double y2 = luma(c2.r, c2.g, c2.b);
  const double y = y1 - y2;
  if (lumaOnly) {
    return y;
  }
  const double i = inPhase(c1.r, c1.g, c1.b) - inPhase(c2.r, c2.g, c2.b);
  const double q2 = quadrature(c1.r, c1.g, c1.b) - quadrature(c2.r, c2.g, c2.b);
  const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q2 * q2;
  return y1 > y2 ? -delta : delta;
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
bool antialiased(const Image& image, int x1, int y1, const Image& other) {
  const int x0 = std::max(x1 - 1, 0);
  const int y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, image.width - 1);
  const int y2 = std::min(y1 + 1, image.height - 1);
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
      const double delta = colorDelta(center, image.pixel(x, y), true);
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

std::vector<float> lumaPlane(const Image& image) {
  std::vector<float> plane(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Blended c = blended(image.pixel(x, y));
      plane[static_cast<std::size_t>(y) * image.width + x] =
          static_cast<float>(luma(c.r, c.g, c.b));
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
    report.diffImage = Image(a.width, a.height);
  }
  double absolute = 0.0;
  double squared = 0.0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      const std::uint8_t* q = b.pixel(x, y);
      std::uint8_t* out = options.makeDiffImage ? report.diffImage.pixel(x, y) : nullptr;
      const auto paint = [&](std::uint8_t r, std::uint8_t g, std::uint8_t bl) {
        if (out != nullptr) {
          out[0] = r;
          out[1] = g;
          out[2] = bl;
          out[3] = 255;
        }
      };
      if (ignored(options, x, y)) {
        paint(235, 235, 245);  // left out: a pale tint
        continue;
      }
      ++report.comparedPixels;
      const bool same = samePixel(p, q);
      if (!same) {
        for (int k = 0; k < 4; ++k) {
          const int d = std::abs(int(p[k]) - int(q[k]));
          report.maxDelta = std::max(report.maxDelta, d);
          absolute += d;
          squared += double(d) * d;
        }
      }
      const double delta = same ? 0.0 : colorDelta(p, q, false);
      if (std::abs(delta) > maxDelta) {
        if (!options.includeAntialiased && (antialiased(a, x, y, b) || antialiased(b, x, y, a))) {
          ++report.aaPixels;
          paint(255, 255, 0);
        } else {
          ++report.diffPixels;
          paint(255, 0, 0);
        }
      } else if (out != nullptr) {
        // The first image faded to grey (pixelmatch's alpha 0.1).
        const Blended c = blended(p);
        const auto grey =
            static_cast<std::uint8_t>(std::lround(overWhite(luma(c.r, c.g, c.b), 0.1)));
        paint(grey, grey, grey);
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
