#include "png_decode.hpp"

#include <libdeflate.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <cstdlib>
#include <cstring>
#include <memory>

namespace rotviz::image {
namespace {

std::uint32_t bigEndian32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

// PNG's Paeth predictor (RFC 2083, 6.6), written without branches on the data.
inline std::uint8_t paeth(int a, int b, int c) {
  const int pa = std::abs(b - c);
  const int pb = std::abs(a - c);
  const int pc = std::abs(a + b - 2 * c);
  const int ab = pb < pa ? b : a;
  const int pab = pb < pa ? pb : pa;
  return static_cast<std::uint8_t>(pc < pab ? c : ab);
}

#if defined(__SSE2__)
// Paeth for 4-byte pixels, a pixel at a time in 16-bit lanes (the filter's dependency on the
// pixel to the left rules out wider steps): pa = |b − c|, pb = |a − c|, pc = |a + b − 2c|, and
// the predictor is a, b or c, whichever distance is smallest first in that order.
void paethRow4(const std::uint8_t* src, const std::uint8_t* prev, std::uint8_t* cur,
               std::size_t n) {
  const __m128i zero = _mm_setzero_si128();
  const auto load = [&](const std::uint8_t* p) {
    int v = 0;
    std::memcpy(&v, p, 4);
    return _mm_unpacklo_epi8(_mm_cvtsi32_si128(v), zero);
  };
  const auto absolute = [&](__m128i x) { return _mm_max_epi16(x, _mm_sub_epi16(zero, x)); };
  __m128i a = zero;
  __m128i c = zero;
  for (std::size_t i = 0; i + 4 <= n; i += 4) {
    const __m128i b = load(prev + i);
    const __m128i dpa = _mm_sub_epi16(b, c);
    const __m128i dpb = _mm_sub_epi16(a, c);
    const __m128i pa = absolute(dpa);
    const __m128i pb = absolute(dpb);
    const __m128i pc = absolute(_mm_add_epi16(dpa, dpb));
    const __m128i smallest = _mm_min_epi16(pc, _mm_min_epi16(pa, pb));
    const __m128i isA = _mm_cmpeq_epi16(pa, smallest);
    const __m128i isB = _mm_andnot_si128(isA, _mm_cmpeq_epi16(pb, smallest));
    const __m128i isC = _mm_andnot_si128(_mm_or_si128(isA, isB), _mm_set1_epi16(-1));
    const __m128i nearest = _mm_or_si128(_mm_or_si128(_mm_and_si128(isA, a), _mm_and_si128(isB, b)),
                                         _mm_and_si128(isC, c));
    int s = 0;
    std::memcpy(&s, src + i, 4);
    const __m128i sum = _mm_add_epi8(_mm_cvtsi32_si128(s), _mm_packus_epi16(nearest, zero));
    const int out = _mm_cvtsi128_si32(sum);
    std::memcpy(cur + i, &out, 4);
    a = _mm_unpacklo_epi8(sum, zero);
    c = b;
  }
}
#endif

// Unfilters one row of `n` bytes of `Bpp` bytes a pixel from `src` into `cur`, above `prev`
// (zeros for the first row). False for an unknown filter type.
template <int Bpp>
bool unfilterRow(int filter, const std::uint8_t* src, const std::uint8_t* prev, std::uint8_t* cur,
                 std::size_t n) {
  switch (filter) {
    case 0:
      std::memcpy(cur, src, n);
      return true;
    case 1:
      for (std::size_t i = 0; i < Bpp && i < n; ++i) {
        cur[i] = src[i];
      }
      for (std::size_t i = Bpp; i < n; ++i) {
        cur[i] = static_cast<std::uint8_t>(src[i] + cur[i - Bpp]);
      }
      return true;
    case 2:
      for (std::size_t i = 0; i < n; ++i) {
        cur[i] = static_cast<std::uint8_t>(src[i] + prev[i]);
      }
      return true;
    case 3:
      for (std::size_t i = 0; i < Bpp && i < n; ++i) {
        cur[i] = static_cast<std::uint8_t>(src[i] + (prev[i] >> 1));
      }
      for (std::size_t i = Bpp; i < n; ++i) {
        cur[i] = static_cast<std::uint8_t>(src[i] + ((cur[i - Bpp] + prev[i]) >> 1));
      }
      return true;
    case 4:
#if defined(__SSE2__)
      if constexpr (Bpp == 4) {
        paethRow4(src, prev, cur, n);
        return true;
      }
#endif
      for (std::size_t i = 0; i < Bpp && i < n; ++i) {
        cur[i] = static_cast<std::uint8_t>(src[i] + prev[i]);  // Paeth(0, b, 0) = b
      }
      for (std::size_t i = Bpp; i < n; ++i) {
        cur[i] = static_cast<std::uint8_t>(src[i] + paeth(cur[i - Bpp], prev[i], prev[i - Bpp]));
      }
      return true;
    default:
      return false;
  }
}

// Every row unfiltered and widened to RGBA8 rows of `out`.
template <int Bpp>
bool unfilterAll(const std::uint8_t* data, int width, int height, Image* out) {
  const std::size_t n = static_cast<std::size_t>(width) * Bpp;
  std::vector<std::uint8_t> rows(Bpp == 4 ? 0 : 2 * n, 0);
  std::vector<std::uint8_t> zeros(n, 0);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = data + static_cast<std::size_t>(y) * (n + 1);
    std::uint8_t* rgba = out->pixel(0, y);
    if constexpr (Bpp == 4) {
      const std::uint8_t* prev = y == 0 ? zeros.data() : out->pixel(0, y - 1);
      if (!unfilterRow<4>(src[0], src + 1, prev, rgba, n)) {
        return false;
      }
    } else {
      std::uint8_t* cur = rows.data() + (y % 2) * n;
      const std::uint8_t* prev = y == 0 ? zeros.data() : rows.data() + ((y + 1) % 2) * n;
      if (!unfilterRow<Bpp>(src[0], src + 1, prev, cur, n)) {
        return false;
      }
      for (int x = 0; x < width; ++x) {
        const std::uint8_t* p = cur + static_cast<std::size_t>(x) * Bpp;
        std::uint8_t* q = rgba + static_cast<std::size_t>(x) * 4;
        if constexpr (Bpp == 3) {
          q[0] = p[0];
          q[1] = p[1];
          q[2] = p[2];
          q[3] = 255;
        } else if constexpr (Bpp == 2) {
          q[0] = q[1] = q[2] = p[0];
          q[3] = p[1];
        } else {
          q[0] = q[1] = q[2] = p[0];
          q[3] = 255;
        }
      }
    }
  }
  return true;
}

struct DecompressorDeleter {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// The bytes of the image data once inflated, as the header implies: a filter byte and the packed
// samples of each row, for each of Adam7's seven passes when interlaced.
std::size_t rawSize(std::uint32_t width, std::uint32_t height, int bitsPerPixel, bool interlaced) {
  const auto rows = [&](std::size_t w, std::size_t h) {
    return w == 0 || h == 0 ? 0 : h * (1 + (w * bitsPerPixel + 7) / 8);
  };
  if (!interlaced) {
    return rows(width, height);
  }
  static constexpr int kStart[7][2] = {{0, 0}, {4, 0}, {0, 4}, {2, 0}, {0, 2}, {1, 0}, {0, 1}};
  static constexpr int kStep[7][2] = {{8, 8}, {8, 8}, {4, 8}, {4, 4}, {2, 4}, {2, 2}, {1, 2}};
  std::size_t total = 0;
  for (int p = 0; p < 7; ++p) {
    const std::size_t w = width > std::uint32_t(kStart[p][0])
                              ? (width - kStart[p][0] + kStep[p][0] - 1) / kStep[p][0]
                              : 0;
    const std::size_t h = height > std::uint32_t(kStart[p][1])
                              ? (height - kStart[p][1] + kStep[p][1] - 1) / kStep[p][1]
                              : 0;
    total += rows(w, h);
  }
  return total;
}

// The PNG with its PLTE chunk padded to 256 entries of black, CRC recomputed.
std::vector<std::uint8_t> withFullPalette(const std::vector<std::uint8_t>& png, std::size_t at) {
  const std::uint32_t length = bigEndian32(png.data() + at);
  std::vector<std::uint8_t> out(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(at));
  std::vector<std::uint8_t> chunk(png.begin() + static_cast<std::ptrdiff_t>(at) + 4,
                                  png.begin() + static_cast<std::ptrdiff_t>(at + 8 + length));
  chunk.resize(4 + 256 * 3, 0);
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>((chunk.size() - 4) >> shift));
  }
  out.insert(out.end(), chunk.begin(), chunk.end());
  const std::uint32_t crc = libdeflate_crc32(0, chunk.data(), chunk.size());
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>(crc >> shift));
  }
  out.insert(out.end(), png.begin() + static_cast<std::ptrdiff_t>(at + 12 + length), png.end());
  return out;
}

}  // namespace

Result<FastDecode> decodeCommonPng(const std::vector<std::uint8_t>& png, long long maxPixels,
                                   Image* out, std::vector<std::uint8_t>* stbInput) {
  // IHDR comes first (checkChunks has checked the chunk structure).
  if (png.size() < 33 || std::memcmp(png.data() + 12, "IHDR", 4) != 0 ||
      bigEndian32(png.data() + 8) != 13) {
    return FastDecode::NotHandled;
  }
  const std::uint8_t* header = png.data() + 16;
  const std::uint32_t width = bigEndian32(header);
  const std::uint32_t height = bigEndian32(header + 4);
  const int depth = header[8];
  const int colour = header[9];
  const bool interlaced = header[12] == 1;
  if (width == 0 || height == 0 || width > (1u << 24) || height > (1u << 24)) {
    return FastDecode::NotHandled;
  }
  if (static_cast<long long>(width) * height > maxPixels) {
    return Error{"PNG declares " + std::to_string(width) + "x" + std::to_string(height) +
                 " pixels, more than the limit of " + std::to_string(maxPixels)};
  }
  const int channels = colour == 0   ? 1
                       : colour == 2 ? 3
                       : colour == 3 ? 1
                       : colour == 4 ? 2
                       : colour == 6 ? 4
                                     : 0;
  if (channels == 0 || (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16)) {
    return FastDecode::NotHandled;  // stb_image names what is wrong
  }
  const bool fast = depth == 8 && colour != 3 && !interlaced && header[10] == 0 && header[11] == 0;
  // The image data: every IDAT chunk's bytes, in order. A colour key (tRNS) goes to stb_image;
  // so does a palette, made safe to index first.
  std::vector<std::uint8_t> compressed;
  std::size_t palette = 0;
  bool colourKey = false;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = bigEndian32(png.data() + at);
    const std::uint8_t* type = png.data() + at + 4;
    colourKey = colourKey || std::memcmp(type, "tRNS", 4) == 0;
    if (std::memcmp(type, "PLTE", 4) == 0 && length < 256 * 3) {
      palette = at;
    }
    if (std::memcmp(type, "IDAT", 4) == 0) {
      compressed.insert(compressed.end(), type + 4, type + 4 + length);
    }
    if (std::memcmp(type, "IEND", 4) == 0) {
      break;
    }
    at += 12 + static_cast<std::size_t>(length);
  }
  const std::size_t expected = rawSize(width, height, channels * depth, interlaced);
  std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> decompressor(
      libdeflate_alloc_decompressor());
  if (!decompressor || compressed.empty()) {
    return FastDecode::NotHandled;
  }
  // Uninitialised on purpose (8 MB at 1920x1080): libdeflate fills all of it or fails. One
  // byte more than the header implies, so that a longer stream is seen and refused there
  // instead of being inflated to its end.
  std::unique_ptr<std::uint8_t[]> data(new std::uint8_t[expected + 1]);
  std::size_t actual = 0;
  const libdeflate_result result = libdeflate_zlib_decompress(
      decompressor.get(), compressed.data(), compressed.size(), data.get(), expected + 1, &actual);
  if (result == LIBDEFLATE_INSUFFICIENT_SPACE ||
      (result == LIBDEFLATE_SUCCESS && actual > expected)) {
    return Error{"corrupt: the image data inflates to more than the " + std::to_string(expected) +
                 " bytes its " + std::to_string(width) + "x" + std::to_string(height) +
                 " header implies"};
  }
  if (!fast || colourKey || result != LIBDEFLATE_SUCCESS || actual != expected) {
    if (stbInput != nullptr && palette != 0) {
      *stbInput = withFullPalette(png, palette);
    }
    return FastDecode::NotHandled;
  }
  const int bpp = channels;
  Image image(static_cast<int>(width), static_cast<int>(height));
  const int w = static_cast<int>(width);
  const int h = static_cast<int>(height);
  const bool ok = bpp == 4   ? unfilterAll<4>(data.get(), w, h, &image)
                  : bpp == 3 ? unfilterAll<3>(data.get(), w, h, &image)
                  : bpp == 2 ? unfilterAll<2>(data.get(), w, h, &image)
                             : unfilterAll<1>(data.get(), w, h, &image);
  if (!ok) {
    return FastDecode::NotHandled;  // an unknown filter type: stb_image says what is wrong
  }
  out->width = image.width;
  out->height = image.height;
  out->rgba = std::move(image.rgba);
  return FastDecode::Decoded;
}

}  // namespace rotviz::image
