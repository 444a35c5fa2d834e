// rotviz::image — RGBA8 images and their PNG files. Depends on nothing else in rotviz but its base
// (Result and Error).
//
// Pixels are rows top-down, each pixel R, G, B, A with straight (not premultiplied) alpha.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rotviz/base/limits.hpp"
#include "rotviz/base/result.hpp"

namespace rotviz::image {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width · height · 4 bytes

  // PNG tEXt chunks (key, value): rotviz writes its fingerprint there (Software, the GL
  // stack, a hash of the inputs), so that a diff can tell a changed scene from a changed stack.
  std::vector<std::pair<std::string, std::string>> text;
  // Pixels per inch, written as the PNG's pHYs chunk (so that a document places the image at
  // its intended size); 0: none.
  double dpi = 0.0;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  [[nodiscard]] std::uint8_t* pixel(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  [[nodiscard]] const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

// The filter is chosen once per image from a sample of rows (stb's own search tries five on
// every row); the level is libdeflate's. The decoded pixels are the same in every mode.
enum class PngCompression {
  Fast,     // level 2: for animations, where encoding competes with rendering
  Default,  // level 6: single figures
  Small,    // level 12, libdeflate's best
};

// Encodes to PNG bytes (stb_image_write, with libdeflate as its deflate), with the image's
// text as tEXt chunks after the header (keys 1–79 Latin-1 characters, no NUL in values).
std::vector<std::uint8_t> encodePng(const Image& image, PngCompression compression);

// The image formats rotviz writes, each chosen by a file name's extension (any case): today
// only ".png". A name with another extension or none is refused, so that PNG bytes never land
// under a foreign name ("fig.pdf"). The error names the extension and the formats written.
Result<void> checkImageFileName(const std::string& path);

// Writes a PNG to `path` atomically: the bytes go to a temporary file in the same folder,
// which is renamed over `path` only when complete, so a reader never sees a partial file.
// `path` must pass checkImageFileName.
Result<void> writePng(const Image& image, const std::string& path,
                      PngCompression compression = PngCompression::Default);

// Makes the folder `path` lies in, and the folders above it, where they are missing (as other
// tools make their outputs' folders); nothing when it exists. The files of one set are written
// only once the set is finished, so a run that fails before then leaves no empty folder.
Result<void> makeFolderOf(const std::string& path);

// Writes bytes to `path` the same way (temporary file in the folder, then rename).
Result<void> writeFileAtomically(const std::string& path, const void* data, std::size_t size);

// Bytes to write to a file.
struct FileBytes {
  std::string path;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};
// `text`'s bytes, to write to `path` (kept by `text`, which must outlive them).
inline FileBytes bytesOf(const std::string& path, const std::string& text) {
  return {path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}
// Writes every file to a temporary beside it, and renames them into place only once all are
// written: all or none (a manifest that cannot be written leaves no PNG either).
Result<void> writeFilesAtomically(const std::vector<FileBytes>& files);
// writePng, and `also` (when not null) with it, all or none.
Result<void> writePngAndFile(const Image& image, const std::string& path,
                             PngCompression compression, const FileBytes* also);

// Reads any PNG stb_image reads (8/16-bit, grey, grey+alpha, RGB, RGBA, palette) as RGBA8,
// and its tEXt chunks into `text`.
// Images whose header declares more than `maxPixels` pixels are refused before decoding. The
// path must name a regular file (not a device, a FIFO or a folder) of at most kMaxPngFileBytes,
// checked before it is opened, so that /dev/zero or a huge sparse file is refused at once.
inline constexpr long long kDefaultMaxPixels =
    static_cast<long long>(kMaxImageSide) * kMaxImageSide;
inline constexpr long long kMaxPngFileBytes = 1LL << 30;
Result<Image> readPng(const std::string& path, long long maxPixels = kDefaultMaxPixels);

// The same from the bytes of a PNG file; `name` names it in messages.
Result<Image> decodePng(const std::vector<std::uint8_t>& bytes, const std::string& name,
                        long long maxPixels = kDefaultMaxPixels);

}  // namespace rotviz::image
