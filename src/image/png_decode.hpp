// The fast path of PNG reading, for the PNGs rotviz and most tools write: 8-bit grey,
// grey+alpha, RGB or RGBA, not interlaced, without a palette or a colour key. The image data is
// inflated by libdeflate (checked against its Adler-32) and unfiltered here, straight into
// RGBA8 rows: stb_image's per-byte unfiltering was three quarters of `rotviz diff`'s time on a
// 1920x1080 pair. Everything else (palette, 16-bit, interlaced, tRNS, a stream libdeflate
// refuses) is left to stb_image, so what reads and what is refused stays as it was. Private to
// rotviz::image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/image/image.hpp"

namespace rotviz::image {

enum class FastDecode {
  Decoded,     // `out` holds the pixels
  NotHandled,  // not a PNG of the kind above, or its data did not inflate: use stb_image
};

// `png` has passed checkChunks (signature, chunk lengths and CRCs, IEND). For every PNG, also
// those it leaves to stb_image, the image data is inflated at most to the size the header
// implies (so a bomb stops there); for those, `stbInput` may receive a copy of the bytes with
// the palette padded to 256 entries (opaque black beyond the file's, as libpng reads an index
// past the palette), so that no index reads memory stb_image never wrote. Empty when the
// bytes can go to stb_image as they are. An error (without the file's name) refuses the PNG:
// more than maxPixels pixels in the header, or image data that inflates to more than the
// header's size needs (a decompression bomb).
Result<FastDecode> decodeCommonPng(const std::vector<std::uint8_t>& png, long long maxPixels,
                                   Image* out, std::vector<std::uint8_t>* stbInput = nullptr);

}  // namespace rotviz::image
