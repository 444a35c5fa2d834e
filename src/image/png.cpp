// The one translation unit holding the stb_image and stb_image_write implementations. stb's
// own deflate is replaced by libdeflate (STBIW_ZLIB_COMPRESS) and its per-row filter search by
// one filter chosen per image.
#include <fcntl.h>
#include <libdeflate.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "rotviz/image/image.hpp"

namespace {

// The libdeflate level used by the next stbi_write_png_to_mem call (set under kEncodeMutex).
int gDeflateLevel = 9;

unsigned char* deflateWithLibdeflate(unsigned char* data, int length, int* outLength,
                                     int /*stbQuality*/) {
  libdeflate_compressor* compressor = libdeflate_alloc_compressor(gDeflateLevel);
  if (compressor == nullptr) {
    return nullptr;
  }
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor, length);
  auto* out = static_cast<unsigned char*>(std::malloc(bound));
  std::size_t written = 0;
  if (out != nullptr) {
    written = libdeflate_zlib_compress(compressor, data, length, out, bound);
  }
  libdeflate_free_compressor(compressor);
  if (written == 0 || written > INT_MAX) {
    std::free(out);
    return nullptr;
  }
  *outLength = static_cast<int>(written);
  return out;
}

}  // namespace

#define STBIW_ZLIB_COMPRESS deflateWithLibdeflate
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO_WRITE
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace rotviz::image {
namespace {

// stb_image_write keeps its deflate level and forced filter in globals; one encode at a time.
std::mutex kEncodeMutex;

int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a);
  const int pb = std::abs(p - b);
  const int pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// The PNG filter (0 none, 1 sub, 2 up, 3 average, 4 Paeth) with the smallest sum of absolute
// residuals over a sample of rows: the usual heuristic, applied once per image rather than on
// every row as stb does.
int chooseFilter(const Image& image) {
  const int stride = image.width * 4;
  std::array<long long, 5> cost{};
  const int step = std::max(1, image.height / 64);
  for (int y = 1; y < image.height; y += step) {
    const std::uint8_t* row = image.rgba.data() + static_cast<std::size_t>(y) * stride;
    const std::uint8_t* up = row - stride;
    for (int i = 0; i < stride; ++i) {
      const int a = i >= 4 ? row[i - 4] : 0;
      const int b = up[i];
      const int c = i >= 4 ? up[i - 4] : 0;
      const int x = row[i];
      const auto residual = [](int r) { return std::abs(static_cast<signed char>(r & 0xff)); };
      cost[0] += residual(x);
      cost[1] += residual(x - a);
      cost[2] += residual(x - b);
      cost[3] += residual(x - (a + b) / 2);
      cost[4] += residual(x - paeth(a, b, c));
    }
  }
  int best = 0;
  for (int f = 1; f < 5; ++f) {
    if (cost[f] < cost[best]) {
      best = f;
    }
  }
  return best;
}

std::string errnoText() {
  return std::strerror(errno);
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, PngCompression compression) {
  const int filter = chooseFilter(image);
  const std::lock_guard<std::mutex> lock(kEncodeMutex);
  gDeflateLevel = compression == PngCompression::Fast      ? 2
                  : compression == PngCompression::Default ? 6
                                                           : 12;
  stbi_write_force_png_filter = filter;
  int length = 0;
  unsigned char* bytes = stbi_write_png_to_mem(image.rgba.data(), image.width * 4, image.width,
                                               image.height, 4, &length);
  std::vector<std::uint8_t> png;
  if (bytes != nullptr) {
    png.assign(bytes, bytes + length);
    STBIW_FREE(bytes);
  }
  return png;
}

Status writeFileAtomically(const std::string& path, const void* data, std::size_t size) {
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash);
  std::string temporary = path + ".tmp-XXXXXX";
  // mkstemp creates the temporary in the target folder, so the rename cannot cross devices.
  const int fd = mkstemp(temporary.data());
  if (fd < 0) {
    return Status{path + ": cannot create a file in " + folder + ": " + errnoText()};
  }
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      const std::string reason = errnoText();
      ::close(fd);
      ::unlink(temporary.c_str());
      return Status{path + ": write failed: " + reason};
    }
    done += static_cast<std::size_t>(n);
  }
  // Readable like any file the user creates (mkstemp makes it 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0) {
    const std::string reason = errnoText();
    ::unlink(temporary.c_str());
    return Status{path + ": write failed: " + reason};
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = errnoText();
    ::unlink(temporary.c_str());
    return Status{path + ": cannot rename the finished file into place: " + reason};
  }
  return Status{};
}

Status writePng(const Image& image, const std::string& path, PngCompression compression) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    return Status{path + ": cannot write an empty or inconsistent image"};
  }
  const std::vector<std::uint8_t> png = encodePng(image, compression);
  if (png.empty()) {
    return Status{path + ": PNG encoding failed"};
  }
  return writeFileAtomically(path, png.data(), png.size());
}

Status readPng(const std::string& path, Image* out, long long maxPixels) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    return Status{path + ": cannot open: " + errnoText()};
  }
  int width = 0;
  int height = 0;
  int channels = 0;
  // The header first: refuse absurd dimensions before any pixel memory is allocated.
  if (stbi_info_from_file(file, &width, &height, &channels) == 0) {
    std::fclose(file);
    return Status{path + ": not a readable PNG: " + stbi_failure_reason()};
  }
  if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > maxPixels) {
    std::fclose(file);
    return Status{path + ": PNG declares " + std::to_string(width) + "x" + std::to_string(height) +
                  " pixels, more than the limit of " + std::to_string(maxPixels)};
  }
  unsigned char* pixels = stbi_load_from_file(file, &width, &height, &channels, 4);
  std::fclose(file);
  if (pixels == nullptr) {
    return Status{path + ": cannot decode PNG: " + stbi_failure_reason()};
  }
  out->width = width;
  out->height = height;
  out->rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
  stbi_image_free(pixels);
  return Status{};
}

}  // namespace rotviz::image
