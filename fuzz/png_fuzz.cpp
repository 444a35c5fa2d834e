// libFuzzer target: the PNG reader behind `rotviz diff` (chunk CRCs, the header's size limit,
// stb_image's decoder). A decoded image must have the size it claims.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "rotviz/image/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  rotviz::image::Image image;
  // A small pixel limit keeps each run fast; the limit's check is what matters here.
  const rotviz::image::Status status =
      rotviz::image::decodePng(bytes, "fuzz.png", &image, 4096LL * 4096LL);
  if (status.ok() &&
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    std::abort();
  }
  return 0;
}
