#include "readback.hpp"

#include <algorithm>
#include <cstring>

namespace rotviz::render {

void toStraightAlpha(const std::uint8_t* readback, int gw, int gh, int ss, image::Image& target,
                     int x0, int y0) {
  const int w = gw / ss;
  const int h = gh / ss;
  for (int y = 0; y < h && ss == 1; ++y) {
    // One sample per pixel: a row copy, and the division only where coverage is partial.
    const std::uint8_t* from = readback + static_cast<std::size_t>(gh - 1 - y) * gw * 4;
    std::uint8_t* to = target.pixel(x0, y0 + y);
    std::memcpy(to, from, static_cast<std::size_t>(w) * 4);
    for (int x = 0; x < w; ++x) {
      std::uint8_t* q = to + static_cast<std::size_t>(x) * 4;
      const unsigned alpha = q[3];
      if (alpha == 255) {
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        const unsigned value = alpha == 0 ? 0 : (q[c] * 255u + alpha / 2) / alpha;
        q[c] = static_cast<std::uint8_t>(std::min(255u, value));
      }
    }
  }
  for (int y = 0; y < h && ss > 1; ++y) {
    for (int x = 0; x < w; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < ss; ++dy) {
        const std::size_t row = static_cast<std::size_t>(gh - 1 - (y * ss + dy));
        const std::uint8_t* p = readback + (row * gw + static_cast<std::size_t>(x * ss)) * 4;
        for (int dx = 0; dx < ss; ++dx) {
          for (int c = 0; c < 4; ++c) {
            sum[c] += p[dx * 4 + c];
          }
        }
      }
      const unsigned n = static_cast<unsigned>(ss * ss);
      const unsigned alpha = (sum[3] + n / 2) / n;
      std::uint8_t* q = target.pixel(x0 + x, y0 + y);
      q[3] = static_cast<std::uint8_t>(alpha);
      for (int c = 0; c < 3; ++c) {
        const unsigned value = sum[3] == 0 ? 0 : (sum[c] * 255 + sum[3] / 2) / sum[3];
        q[c] = static_cast<std::uint8_t>(std::min(255u, value));
      }
    }
  }
}

std::vector<Eigen::AlignedBox2i> mergeRects(const std::vector<Eigen::AlignedBox2d>& boxes,
                                            int width, int height) {
  std::vector<Eigen::AlignedBox2i> rects;
  const Eigen::AlignedBox2i image(Eigen::Vector2i(0, 0), Eigen::Vector2i(width, height));
  for (const Eigen::AlignedBox2d& b : boxes) {
    if (b.isEmpty()) {
      continue;
    }
    const auto clampTo = [](double v, int hi) {
      return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi)));
    };
    Eigen::AlignedBox2i r(Eigen::Vector2i(clampTo(std::floor(b.min().x()), width),
                                          clampTo(std::floor(b.min().y()), height)),
                          Eigen::Vector2i(clampTo(std::ceil(b.max().x()), width),
                                          clampTo(std::ceil(b.max().y()), height)));
    if (r.sizes().x() > 0 && r.sizes().y() > 0) {
      rects.push_back(r.intersection(image));
    }
  }
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < rects.size() && !merged; ++j) {
        if (rects[i].intersects(rects[j])) {
          rects[i].extend(rects[j]);
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
    }
  }
  return rects;
}

}  // namespace rotviz::render
