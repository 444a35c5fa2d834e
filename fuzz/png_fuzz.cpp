// libFuzzer target: the PNG reader behind `rotviz diff` (chunk CRCs, the header's size limit,
// stb_image's decoder). Inputs whose first byte is odd get every chunk's CRC recomputed first,
// so that mutations reach the decoder instead of stopping at the CRC check; the others test
// the check itself. A decoded image must have the size it claims.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "rotviz/image/image.hpp"

namespace {

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

void fixCrcs(std::vector<std::uint8_t>& png) {
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = (std::uint32_t(png[at]) << 24) |
                                 (std::uint32_t(png[at + 1]) << 16) |
                                 (std::uint32_t(png[at + 2]) << 8) | std::uint32_t(png[at + 3]);
    if (length > png.size() - at - 12) {
      return;
    }
    const std::uint32_t crc = crc32(png.data() + at + 4, length + 4);
    for (int k = 0; k < 4; ++k) {
      png[at + 8 + length + k] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
    }
    at += 12 + length;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  std::vector<std::uint8_t> bytes(data + 1, data + size);
  if ((data[0] & 1) != 0) {
    fixCrcs(bytes);
  }
  // A small pixel limit keeps each run fast; the limit's check is what matters here.
  const rotviz::Result<rotviz::image::Image> image =
      rotviz::image::decodePng(bytes, "fuzz.png", 4096LL * 4096LL);
  if (image.ok() &&
      image->rgba.size() != static_cast<std::size_t>(image->width) * image->height * 4) {
    std::abort();
  }
  return 0;
}
