// The page of a cropped vector figure (render -o fig.pdf): what is drawn, with a margin round it,
// in whole pixels of the figure; and, for a physical width (--width 3.3in), that width exactly,
// widened into the room about it or narrowed by its margin, and so for a physical height.
// GL-free and Cairo-free.
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace rotviz::render {

struct PageCrop {
  Eigen::AlignedBox2d page;     // the crop, in points of the uncropped page
  Eigen::AlignedBox2d content;  // what is drawn with its margin, within the crop
};

// `ink` is what the page draws (its ink and its labels' places), in points on a page of
// `pageSize` points where a pixel of the figure is `scale` points. The content is `ink` with
// `marginPt` round it, out to whole pixels, within the page. With `widthPx` the crop is that
// many pixels wide: a narrower content is widened into the page's room (half each side where
// there is room, the rest on the other), a wider one is narrowed by taking whole pixels off its
// margin (half each side, never into the ink), and then its content is the narrowed crop. With
// `heightPx` the crop is made that many pixels high in the same way.
PageCrop cropPage(const Eigen::AlignedBox2d& ink, const Eigen::Vector2d& pageSize, double scale,
                  double marginPt, std::optional<int> widthPx,
                  std::optional<int> heightPx = std::nullopt);

}  // namespace rotviz::render
