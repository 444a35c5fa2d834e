// PNG files: encoding through stb_image_write (stb_backend.cpp) with libdeflate as its deflate
// and one filter chosen per image, rotviz's tEXt chunks, atomic writes, and reading.
#include <fcntl.h>
#include <libdeflate.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>

#include "png_decode.hpp"
#include "png_filter.hpp"
#include "rotviz/image/image.hpp"
#include "rotviz/image/temporaries.hpp"
#include "stb_backend.hpp"

namespace rotviz::image {
namespace {

// The PNG filter (0 none, 1 sub, 2 up, 3 average, 4 Paeth) with the smallest sum of absolute
// residuals over a sample of rows: the usual heuristic, applied once per image rather than on
// every row as stb does. `filters` of them are tried (the first two, three, ...).
int chooseFilter(const Image& image, int filters) {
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
      if (filters > 3) {
        cost[3] += residual(x - (a + b) / 2);
        cost[4] += residual(x - paeth(a, b, c));
      }
    }
  }
  int best = 0;
  for (int f = 1; f < filters; ++f) {
    if (cost[f] < cost[best]) {
      best = f;
    }
  }
  return best;
}

std::string errnoText() {
  return std::strerror(errno);
}

// An error about the file `path`: "PATH: WHAT", with the file named for a caller that wants it
// (which of a set of files failed).
Error fileError(const std::string& path, const std::string& what) {
  return errorAt(path, "", what);
}

void putBigEndian32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>(value >> shift));
  }
}

std::uint32_t bigEndian32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

// A tEXt chunk: length, type, key NUL value, CRC-32 of type and data.
std::vector<std::uint8_t> textChunk(const std::string& key, const std::string& value) {
  std::vector<std::uint8_t> data = {'t', 'E', 'X', 't'};
  data.insert(data.end(), key.begin(), key.end());
  data.push_back(0);
  data.insert(data.end(), value.begin(), value.end());
  std::vector<std::uint8_t> chunk;
  putBigEndian32(chunk, static_cast<std::uint32_t>(data.size() - 4));
  chunk.insert(chunk.end(), data.begin(), data.end());
  putBigEndian32(chunk, libdeflate_crc32(0, data.data(), data.size()));
  return chunk;
}

// A pHYs chunk: the pixels per metre on both axes (from `dpi`, pixels per inch), unit metre.
std::vector<std::uint8_t> physicalChunk(double dpi) {
  const auto perMetre = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::array<std::uint8_t, 4 + 4 + 13 + 4> chunk{};  // length, type, data, CRC
  chunk[3] = 9;
  const char type[] = "pHYs";
  std::copy(type, type + 4, chunk.begin() + 4);
  for (std::size_t axis = 0; axis < 2; ++axis) {
    for (std::size_t b = 0; b < 4; ++b) {
      chunk[8 + 4 * axis + b] = static_cast<std::uint8_t>(perMetre >> (24 - 8 * b));
    }
  }
  chunk[16] = 1;  // the unit is the metre
  const std::uint32_t crc = libdeflate_crc32(0, chunk.data() + 4, 13);
  for (std::size_t b = 0; b < 4; ++b) {
    chunk[17 + b] = static_cast<std::uint8_t>(crc >> (24 - 8 * b));
  }
  return {chunk.begin(), chunk.begin() + 21};
}

// The tEXt chunks of a PNG file's bytes (the pixels are stb_image's business), and its pHYs
// chunk's pixels per inch into `dpi` when it has one in metres.
std::vector<std::pair<std::string, std::string>> textChunks(const std::vector<std::uint8_t>& png,
                                                            double* dpi) {
  std::vector<std::pair<std::string, std::string>> text;
  std::size_t at = 8;  // after the signature
  while (at + 12 <= png.size()) {
    const std::uint32_t length = bigEndian32(png.data() + at);
    if (length > png.size() - at - 12) {
      break;
    }
    const std::string type(reinterpret_cast<const char*>(png.data() + at + 4), 4);
    if (type == "tEXt") {
      const std::uint8_t* begin = png.data() + at + 8;
      const std::uint8_t* end = begin + length;
      const std::uint8_t* nul = std::find(begin, end, std::uint8_t{0});
      if (nul != end) {
        text.emplace_back(std::string(begin, nul), std::string(nul + 1, end));
      }
    } else if (type == "pHYs" && length == 9 && png[at + 16] == 1) {
      *dpi = std::round(bigEndian32(png.data() + at + 8) * 0.0254 * 1000.0) / 1000.0;
    } else if (type == "IDAT" || type == "IEND") {
      break;  // rotviz writes its text before the pixels
    }
    at += 12 + length;
  }
  return text;
}

// Copies the PNG without its zero-length IDAT chunks into `out`; false (and nothing copied)
// when it has none. Chunks are assumed well-formed up to the end (checkChunks says whether).
bool withoutEmptyIdat(const std::vector<std::uint8_t>& png, std::vector<std::uint8_t>& out) {
  bool found = false;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = bigEndian32(png.data() + at);
    if (length > png.size() - at - 12) {
      break;
    }
    found = found ||
            (length == 0 && std::equal(png.begin() + static_cast<std::ptrdiff_t>(at) + 4,
                                       png.begin() + static_cast<std::ptrdiff_t>(at) + 8, "IDAT"));
    at += 12 + length;
  }
  if (!found || png.size() < 8) {
    return false;
  }
  out.assign(png.begin(), png.begin() + 8);
  std::size_t at = 8;
  for (; at + 12 <= png.size();) {
    const std::uint32_t length = bigEndian32(png.data() + at);
    if (length > png.size() - at - 12) {
      break;
    }
    const bool emptyIdat =
        length == 0 && std::equal(png.begin() + static_cast<std::ptrdiff_t>(at) + 4,
                                  png.begin() + static_cast<std::ptrdiff_t>(at) + 8, "IDAT");
    if (!emptyIdat) {
      out.insert(out.end(), png.begin() + static_cast<std::ptrdiff_t>(at),
                 png.begin() + static_cast<std::ptrdiff_t>(at + 12 + length));
    }
    at += 12 + length;
  }
  out.insert(out.end(), png.begin() + static_cast<std::ptrdiff_t>(at), png.end());
  return true;
}

// Walks the chunks and checks each one's CRC-32 (stb_image does not): a corrupt file is refused
// rather than decoded into wrong pixels. Empty when sound.
std::string checkChunks(const std::vector<std::uint8_t>& png) {
  static constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (png.size() < 8 || !std::equal(kSignature, kSignature + 8, png.begin())) {
    return "not a PNG (no PNG signature)";
  }
  std::size_t at = 8;
  while (true) {
    if (png.size() - at < 12) {
      return "truncated: the file ends inside a chunk, before IEND";
    }
    const std::uint32_t length = bigEndian32(png.data() + at);
    if (length > png.size() - at - 12) {
      return "truncated: a chunk runs past the end of the file";
    }
    const std::string type(reinterpret_cast<const char*>(png.data() + at + 4), 4);
    const std::uint32_t stored = bigEndian32(png.data() + at + 8 + length);
    const std::uint32_t computed = libdeflate_crc32(0, png.data() + at + 4, length + 4);
    if (stored != computed) {
      return "corrupt: the " + type + " chunk's CRC does not match its data";
    }
    at += 12 + length;
    if (type == "IEND") {
      return {};
    }
  }
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, PngCompression compression) {
  // Fast leaves out the average and Paeth filters, which cost more to apply than the bytes
  // they save are worth when encoding competes with rendering.
  const int filter = chooseFilter(image, compression == PngCompression::Fast ? 3 : 5);
  const int level = compression == PngCompression::Fast      ? 2
                    : compression == PngCompression::Default ? 6
                                                             : 12;
  int length = 0;
  unsigned char* bytes =
      stb::writePngToMemory(image.rgba.data(), image.width, image.height, level, filter, &length);
  std::vector<std::uint8_t> png;
  if (bytes == nullptr) {
    return png;
  }
  // Signature (8) and IHDR (25) first, then the physical size and the text, then the rest.
  constexpr int kAfterHeader = 33;
  png.assign(bytes, bytes + std::min(length, kAfterHeader));
  if (image.dpi > 0.0) {
    const std::vector<std::uint8_t> chunk = physicalChunk(image.dpi);
    png.insert(png.end(), chunk.begin(), chunk.end());
  }
  for (const auto& [key, value] : image.text) {
    const std::vector<std::uint8_t> chunk = textChunk(key, value);
    png.insert(png.end(), chunk.begin(), chunk.end());
  }
  if (length > kAfterHeader) {
    png.insert(png.end(), bytes + kAfterHeader, bytes + length);
  }
  stb::release(bytes);
  return png;
}

namespace {

// Writes `bytes` to a new temporary beside `path`; its name, or an error (nothing left).
Result<std::string> writeTemporary(const FileBytes& file) {
  const std::string& path = file.path;
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash);
  // NAME.tmp-XXXXXX, with NAME cut short where the whole would pass the 255-byte limit of a
  // file name (a legal 254-byte name must still be writable).
  constexpr std::size_t kMaxName = 255;
  constexpr std::string_view kSuffix = ".tmp-XXXXXX";
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string kept = name.substr(0, std::min(name.size(), kMaxName - kSuffix.size()));
  std::string temporary =
      (slash == std::string::npos ? "" : path.substr(0, slash + 1)) + kept + std::string(kSuffix);
  // mkstemp creates the temporary in the target folder, so the rename cannot cross devices.
  const Result<int> created = createTemporary(temporary);
  if (!created) {
    return fileError(path, "cannot create a file in " + folder + ": " + created.error().message());
  }
  const int fd = *created;
  const auto fail = [&](const std::string& reason) {
    ::unlink(temporary.c_str());
    dropTemporary(temporary);
    return fileError(path, "write failed: " + reason);
  };
  std::size_t done = 0;
  while (done < file.size) {
    const ssize_t n = ::write(fd, file.data + done, file.size - done);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      const std::string reason = errnoText();
      ::close(fd);
      return fail(reason);
    }
    done += static_cast<std::size_t>(n);
  }
  // Readable like any file the user creates (mkstemp makes it 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0) {
    return fail(errnoText());
  }
  return temporary;
}

}  // namespace

Result<void> makeFolderOf(const std::string& path) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (folder.empty() || std::filesystem::is_directory(folder, error)) {
    return {};
  }
  std::filesystem::create_directories(folder, error);
  if (!std::filesystem::is_directory(folder)) {
    return fileError(
        path, "cannot make the folder " + folder.string() + ": " +
                  (error ? error.message() : std::string("a file of that name is in the way")));
  }
  return {};
}

Result<void> writeFilesAtomically(const std::vector<FileBytes>& files) {
  for (const FileBytes& file : files) {
    if (Result<void> made = makeFolderOf(file.path); !made) {
      return made;
    }
  }
  std::vector<std::string> temporaries;
  const auto removeAll = [&] {
    for (const std::string& t : temporaries) {
      ::unlink(t.c_str());
      dropTemporary(t);
    }
  };
  for (const FileBytes& file : files) {
    Result<std::string> temporary = writeTemporary(file);
    if (!temporary) {
      removeAll();
      return temporary.error();
    }
    temporaries.push_back(std::move(temporary).value());
  }
  // The files a set replaces are kept (a hard link beside each) until the whole set is in
  // place: when one rename fails, those renamed before are put back as they were, so that a
  // failed run leaves the previous set, not a mixed one nor none.
  if (!beginCommit()) {
    removeAll();
    return fileError(files.front().path, "not written: the run is being stopped");
  }
  std::vector<std::string> kept(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    struct stat existing {};
    if (::lstat(files[i].path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) {
      std::string backup = temporaries[i] + ".old";
      if (::link(files[i].path.c_str(), backup.c_str()) == 0) {
        addTemporary(backup);
        kept[i] = std::move(backup);
      }
    }
  }
  const auto dropKept = [&] {
    for (const std::string& k : kept) {
      if (!k.empty()) {
        ::unlink(k.c_str());
        dropTemporary(k);
      }
    }
  };
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
      const std::string reason = errnoText();
      for (std::size_t j = 0; j < i; ++j) {
        if (kept[j].empty() || std::rename(kept[j].c_str(), files[j].path.c_str()) != 0) {
          ::unlink(files[j].path.c_str());  // it was not there before
        } else {
          dropTemporary(kept[j]);
          kept[j].clear();
        }
      }
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<long>(i));
      removeAll();
      dropKept();
      endCommit();
      return fileError(files[i].path, "cannot rename the finished file into place: " + reason);
    }
    dropTemporary(temporaries[i]);
  }
  dropKept();
  endCommit();
  return {};
}

Result<void> writeFileAtomically(const std::string& path, const void* data, std::size_t size) {
  return writeFilesAtomically({FileBytes{path, static_cast<const std::uint8_t*>(data), size}});
}

Result<void> checkImageFileName(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const std::size_t dot = name.rfind('.');
  std::string extension = dot == std::string::npos || dot == 0 ? "" : name.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png") {
    return {};
  }
  const std::string what = extension.empty()
                               ? "has no extension"
                               : "is a " + extension + " file, a format rotviz does not write";
  return fileError(path, what + " (it writes .png images)");
}

Result<void> writePng(const Image& image, const std::string& path, PngCompression compression) {
  return writePngAndFile(image, path, compression, nullptr);
}

Result<void> writePngAndFile(const Image& image, const std::string& path,
                             PngCompression compression, const FileBytes* also) {
  if (Result<void> name = checkImageFileName(path); !name) {
    return name;
  }
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    return fileError(path, "cannot write an empty or inconsistent image");
  }
  const std::vector<std::uint8_t> png = encodePng(image, compression);
  if (png.empty()) {
    return fileError(path, "PNG encoding failed");
  }
  std::vector<FileBytes> files = {FileBytes{path, png.data(), png.size()}};
  if (also != nullptr) {
    files.push_back(*also);
  }
  return writeFilesAtomically(files);
}

Result<Image> readPng(const std::string& path, long long maxPixels) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return fileError(path, "cannot open: " + errnoText());
  }
  if (!S_ISREG(info.st_mode)) {
    return fileError(path,
                     "not a regular file" +
                         (S_ISDIR(info.st_mode) ? std::string(" (a folder)") : std::string()));
  }
  if (info.st_size > kMaxPngFileBytes) {
    return fileError(path, std::to_string(info.st_size) +
                               " bytes, more than the PNG file limit of " +
                               std::to_string(kMaxPngFileBytes));
  }
  FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    return fileError(path, "cannot open: " + errnoText());
  }
  std::vector<std::uint8_t> bytes;
  std::uint8_t buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  const bool readError = std::ferror(file) != 0;
  std::fclose(file);
  if (readError) {
    return fileError(path, "read failed");
  }
  return decodePng(bytes, path, maxPixels);
}

namespace {

Result<Image> decodeWithin(const std::vector<std::uint8_t>& input, const std::string& path,
                           long long maxPixels);

}  // namespace

// What decoding allocates (the inflated rows, the pixels) is found only as it goes: out of
// memory names the image and what it needed, not std::bad_alloc.
Result<Image> decodePng(const std::vector<std::uint8_t>& input, const std::string& path,
                        long long maxPixels) {
  try {
    return decodeWithin(input, path, maxPixels);
  } catch (const std::bad_alloc&) {
    constexpr std::size_t kHeaderEnd = 24;  // signature, IHDR's length and type, width, height
    std::string size = "its pixels";
    long long bytes = 0;
    if (input.size() >= kHeaderEnd) {
      const auto at = [&](std::size_t k) {
        return (static_cast<std::uint32_t>(input[k]) << 24) | (input[k + 1] << 16) |
               (input[k + 2] << 8) | input[k + 3];
      };
      const long long w = at(16);
      const long long h = at(20);
      size = "its " + std::to_string(w) + "x" + std::to_string(h) + " pixels";
      bytes = 2 * w * h * 4;  // the inflated rows and the RGBA pixels
    }
    return fileError(
        path, "not enough memory to decode " + size +
                  (bytes > 0 ? " (about " + std::to_string(bytes >> 20) + " MiB)" : std::string()));
  }
}

namespace {

Result<Image> decodeWithin(const std::vector<std::uint8_t>& input, const std::string& path,
                           long long maxPixels) {
  // Empty IDAT chunks are legal, but stb_image copies a first empty one to a null buffer
  // (undefined behaviour, found by fuzz/png_fuzz): leave them out, they hold no data.
  std::vector<std::uint8_t> stripped;
  const std::vector<std::uint8_t>& bytes = withoutEmptyIdat(input, stripped) ? stripped : input;
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
    return fileError(path, "too large for a PNG rotviz reads");
  }
  if (const std::string problem = checkChunks(bytes); !problem.empty()) {
    return fileError(path, problem);
  }
  Image out;
  std::vector<std::uint8_t> safePalette;
  const Result<FastDecode> fast = decodeCommonPng(bytes, maxPixels, &out, &safePalette);
  if (!fast) {
    return fileError(path, fast.error().message());
  }
  if (*fast == FastDecode::Decoded) {
    out.text = textChunks(bytes, &out.dpi);
    return out;
  }
  const std::vector<std::uint8_t>& forStb = safePalette.empty() ? bytes : safePalette;
  const auto size = static_cast<int>(forStb.size());
  int width = 0;
  int height = 0;
  // The header first: refuse absurd dimensions before any pixel memory is allocated.
  if (stb::info(forStb.data(), size, &width, &height) == 0) {
    return fileError(path, std::string("not a readable PNG: ") + stb::failureReason());
  }
  if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > maxPixels) {
    return fileError(path, "PNG declares " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixels, more than the limit of " + std::to_string(maxPixels));
  }
  unsigned char* pixels = stb::loadRgba(forStb.data(), size, &width, &height);
  if (pixels == nullptr) {
    return fileError(path, std::string("cannot decode PNG: ") + stb::failureReason());
  }
  out.width = width;
  out.height = height;
  out.rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
  stb::release(pixels);
  out.text = textChunks(bytes, &out.dpi);
  return out;
}

}  // namespace

}  // namespace rotviz::image
