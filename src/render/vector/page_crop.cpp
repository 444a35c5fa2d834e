#include "page_crop.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz::render {

PageCrop cropPage(const Eigen::AlignedBox2d& ink, const Eigen::Vector2d& pageSize, double scale,
                  double marginPt, std::optional<int> widthPx, std::optional<int> heightPx) {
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
  const auto wholePixels = [&](double points) { return std::round(points / scale) * scale; };
  // One side (0 across, 1 down) made `px` pixels.
  const auto fit = [&](int axis, int px) {
    const double wanted = px * scale;
    const double size = box.sizes()[axis];
    if (size < wanted) {
      const double extra = wanted - size;
      double before = std::min(box.min()[axis], wholePixels(0.5 * extra));
      const double after = std::min(pageSize[axis] - box.max()[axis], extra - before);
      before = std::min(box.min()[axis], extra - after);
      out.page.min()[axis] -= before;
      out.page.max()[axis] += after;
    } else if (size > wanted && !ink.isEmpty()) {
      // The margin each side, in whole pixels that leave the ink inside.
      const double roomBefore =
          std::max(0.0, std::floor((ink.min()[axis] - box.min()[axis]) / scale + 1e-9) * scale);
      const double roomAfter =
          std::max(0.0, std::floor((box.max()[axis] - ink.max()[axis]) / scale + 1e-9) * scale);
      const double excess = size - wanted;
      double before = std::min(roomBefore, wholePixels(0.5 * excess));
      const double after = std::min(roomAfter, excess - before);
      before = std::min(roomBefore, excess - after);
      out.page.min()[axis] += before;
      out.page.max()[axis] -= after;
      out.content.min()[axis] = out.page.min()[axis];
      out.content.max()[axis] = out.page.max()[axis];
    }
  };
  if (widthPx) {
    fit(0, *widthPx);
  }
  if (heightPx) {
    fit(1, *heightPx);
  }
  return out;
}

}  // namespace rotviz::render
