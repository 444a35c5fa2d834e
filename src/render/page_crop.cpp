#include "page_crop.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz::render {

PageCrop cropPage(const Eigen::AlignedBox2d& ink, const Eigen::Vector2d& pageSize, double scale,
                  double marginPt, std::optional<int> widthPx) {
  Eigen::AlignedBox2d box(Eigen::Vector2d::Zero(), pageSize);
  if (!ink.isEmpty()) {
    // Whole pixels of the figure's grid, so that the manifest's and the labels' pixels stay on
    // it (a side on a pixel's edge but for rounding stays there).
    constexpr double kRounding = 1e-9;
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(marginPt);
    const Eigen::Vector2d low = ((ink.min() - margin) / scale).array().unaryExpr([](double v) {
      return std::floor(v + kRounding);
    }) * scale;
    const Eigen::Vector2d high = ((ink.max() + margin) / scale).array().unaryExpr([](double v) {
      return std::ceil(v - kRounding);
    }) * scale;
    box = box.intersection(Eigen::AlignedBox2d(low, high));
  }
  PageCrop out{box, box};
  if (!widthPx) {
    return out;
  }
  const double wanted = *widthPx * scale;
  const auto wholePixels = [&](double points) { return std::round(points / scale) * scale; };
  if (box.sizes().x() < wanted) {
    const double extra = wanted - box.sizes().x();
    double left = std::min(box.min().x(), wholePixels(0.5 * extra));
    const double right = std::min(pageSize.x() - box.max().x(), extra - left);
    left = std::min(box.min().x(), extra - right);
    out.page.min().x() -= left;
    out.page.max().x() += right;
  } else if (box.sizes().x() > wanted && !ink.isEmpty()) {
    // The margin each side, in whole pixels that leave the ink inside.
    const double roomLeft =
        std::max(0.0, std::floor((ink.min().x() - box.min().x()) / scale + 1e-9) * scale);
    const double roomRight =
        std::max(0.0, std::floor((box.max().x() - ink.max().x()) / scale + 1e-9) * scale);
    const double excess = box.sizes().x() - wanted;
    double left = std::min(roomLeft, wholePixels(0.5 * excess));
    const double right = std::min(roomRight, excess - left);
    left = std::min(roomLeft, excess - right);
    out.page.min().x() += left;
    out.page.max().x() -= right;
    out.content = out.page;
  }
  return out;
}

}  // namespace rotviz::render
