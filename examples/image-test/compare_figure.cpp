// compare_figure GOLDEN ACTUAL DIFF_OUT: rotviz's image comparison from C++ (rotviz::image),
// as a test of one's own would call it. Exit 0 when equal within 60 pixels, 1 when not (the
// diff image written), 2 when a file cannot be read.
#include <cstdio>

#include "rotviz/image/diff.hpp"
#include "rotviz/image/image.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: compare_figure GOLDEN ACTUAL DIFF_OUT\n");
    return 2;
  }
  rotviz::image::Image golden;
  rotviz::image::Image actual;
  for (const auto& [path, image] : {std::pair{argv[1], &golden}, std::pair{argv[2], &actual}}) {
    rotviz::Result<rotviz::image::Image> read = rotviz::image::readPng(path);
    if (!read) {
      std::fprintf(stderr, "%s\n", read.error().message().c_str());
      return 2;
    }
    *image = std::move(read).value();
  }
  rotviz::image::DiffOptions options;
  options.threshold = 0.1;
  options.makeDiffImage = true;
  const rotviz::image::DiffReport report = rotviz::image::compareImages(golden, actual, options);
  std::printf("%lld differing pixels (%.4f%%), %lld anti-aliased, max delta %d\n",
              report.diffPixels, report.diffRatio * 100.0, report.aaPixels, report.maxDelta);
  if (report.sizeMismatch || report.diffPixels > 60) {
    (void)rotviz::image::writePng(report.diffImage, argv[3]);
    std::printf("diff image: %s\n", argv[3]);
    return 1;
  }
  return 0;
}
