// A cropped vector page (page_crop.hpp): the ink with its margin in whole pixels of the figure,
// within the page; at a physical width, exactly that width, widened into the page's room or
// narrowed by the margin alone, never into the ink. Worked by hand on a 0.24-point pixel (300
// dpi): a 10-pixel margin is 2.4 points.
#include "page_crop.hpp"  // private to rotviz::render

#include <gtest/gtest.h>

#include <cmath>

namespace rotviz::render {
namespace {

constexpr double kScale = 0.24;             // points a pixel at 300 dpi
const Eigen::Vector2d kPage(240.0, 180.0);  // 1000 x 750 pixels

Eigen::AlignedBox2d pixels(double x0, double y0, double x1, double y1) {
  return {Eigen::Vector2d(x0, y0) * kScale, Eigen::Vector2d(x1, y1) * kScale};
}

void expectPixels(const Eigen::AlignedBox2d& box, double x0, double y0, double x1, double y1) {
  EXPECT_NEAR(box.min().x() / kScale, x0, 1e-6);
  EXPECT_NEAR(box.min().y() / kScale, y0, 1e-6);
  EXPECT_NEAR(box.max().x() / kScale, x1, 1e-6);
  EXPECT_NEAR(box.max().y() / kScale, y1, 1e-6);
}

TEST(PageCrop, TheInkAndItsMarginInWholePixels) {
  // Ink from 100.5 to 599.2 pixels across: 10 pixels of margin, out to whole pixels.
  const PageCrop crop =
      cropPage(pixels(100.5, 50.0, 599.2, 400.0), kPage, kScale, 10 * kScale, std::nullopt);
  expectPixels(crop.page, 90, 40, 610, 410);
  expectPixels(crop.content, 90, 40, 610, 410);
  // Within the page.
  const PageCrop edge =
      cropPage(pixels(3.0, 0.0, 995.0, 750.0), kPage, kScale, 10 * kScale, std::nullopt);
  expectPixels(edge.page, 0, 0, 1000, 750);
  // Nothing drawn: the whole page.
  expectPixels(cropPage({}, kPage, kScale, 10 * kScale, std::nullopt).page, 0, 0, 1000, 750);
}

TEST(PageCrop, ANarrowerContentIsWidenedIntoTheRoom) {
  // 520 pixels of content made 600: 40 each side.
  const PageCrop crop =
      cropPage(pixels(100.0, 50.0, 600.0, 400.0), kPage, kScale, 10 * kScale, 600);
  expectPixels(crop.page, 50, 40, 650, 410);
  expectPixels(crop.content, 90, 40, 610, 410);
  // Against the left edge: what does not fit there goes right.
  const PageCrop left = cropPage(pixels(25.0, 50.0, 525.0, 400.0), kPage, kScale, 10 * kScale, 600);
  expectPixels(left.page, 0, 40, 600, 410);
}

TEST(PageCrop, AWiderContentLosesMarginNotInk) {
  // 520 pixels of content made 510: 5 pixels of margin off each side.
  const PageCrop crop =
      cropPage(pixels(100.0, 50.0, 600.0, 400.0), kPage, kScale, 10 * kScale, 510);
  expectPixels(crop.page, 95, 40, 605, 410);
  expectPixels(crop.content, 95, 40, 605, 410);
  // Ink at the left edge of the page has no margin there: the right side gives it all.
  const PageCrop edge = cropPage(pixels(0.0, 50.0, 500.0, 400.0), kPage, kScale, 10 * kScale, 505);
  expectPixels(edge.page, 0, 40, 505, 410);
  // More than the margins: the margins go, the ink stays, the crop stays wider than asked.
  const PageCrop over =
      cropPage(pixels(100.0, 50.0, 600.0, 400.0), kPage, kScale, 10 * kScale, 450);
  expectPixels(over.page, 100, 40, 600, 410);
  EXPECT_GT(over.page.sizes().x() / kScale, 450.0);
}

TEST(PageCrop, AHeightIsMadeAsAWidthIs) {
  // 520 x 370 pixels of content made 600 x 450: 40 across each side, 40 down each side; and
  // made 520 x 360: 5 pixels of margin off the top and the bottom, nothing across.
  const PageCrop taller =
      cropPage(pixels(100.0, 50.0, 600.0, 400.0), kPage, kScale, 10 * kScale, 600, 450);
  expectPixels(taller.page, 50, 0, 650, 450);
  const PageCrop lower =
      cropPage(pixels(100.0, 50.0, 600.0, 400.0), kPage, kScale, 10 * kScale, std::nullopt, 360);
  expectPixels(lower.page, 90, 45, 610, 405);
  expectPixels(lower.content, 90, 45, 610, 405);
}

}  // namespace
}  // namespace rotviz::render
