#include "rotviz/pipeline/outputs.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "rotviz/image/image.hpp"
#include "rotviz/render/vector.hpp"

namespace rotviz {

Result<void> checkOutputFolder(const std::string& flag, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::filesystem::path folder = parent.empty() ? std::filesystem::path(".") : parent;
  std::error_code error;
  // A folder that is missing is made when the files are written: here, the nearest folder above
  // it that exists must be one, and writable.
  while (!folder.empty() && !std::filesystem::exists(folder, error)) {
    folder = folder.parent_path();
  }
  if (folder.empty()) {
    folder = ".";
  }
  if (!std::filesystem::is_directory(folder, error)) {
    return Error{flag + ": " + path + ": " + folder.string() +
                 " is not a folder, so the file cannot be made in it"};
  }
  if (std::filesystem::is_directory(path, error)) {
    return Error{flag + ": " + path + " is a folder, not a file name"};
  }
  // Found before anything renders (a batch rendered every figure, then failed each).
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    return Error{flag + ": " + path + ": the folder " + folder.string() +
                 " is not writable: " + std::strerror(errno)};
  }
  return {};
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  std::error_code error;
  const std::filesystem::path pa = std::filesystem::weakly_canonical(a, error);
  const std::filesystem::path pb = std::filesystem::weakly_canonical(b, error);
  return !error && pa == pb;
}

namespace {

std::string normalPath(const std::string& path) {
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(path, error);
  const std::filesystem::path normal = std::filesystem::weakly_canonical(absolute, error);
  return (error ? absolute.lexically_normal() : normal).string();
}

}  // namespace

void FileSet::add(const std::string& path, const std::string& what) {
  struct stat s {};
  if (::stat(path.c_str(), &s) == 0) {
    byInode_.emplace(std::pair<std::uintmax_t, std::uintmax_t>(s.st_dev, s.st_ino), what);
  }
  byPath_.emplace(normalPath(path), what);
}

const std::string* FileSet::find(const std::string& path) const {
  struct stat s {};
  if (::stat(path.c_str(), &s) == 0) {
    const auto at = byInode_.find({s.st_dev, s.st_ino});
    if (at != byInode_.end()) {
      return &at->second;
    }
  }
  const auto at = byPath_.find(normalPath(path));
  return at == byPath_.end() ? nullptr : &at->second;
}

Result<void> checkNotSame(const std::string& outputFlag, const std::string& output,
                          const std::string& otherFlag, const std::string& other) {
  if (!output.empty() && !other.empty() && sameFile(output, other)) {
    return Error{outputFlag + ": " + output + " is the file of " + otherFlag + " (" + other +
                 "): it would be overwritten; give another name"};
  }
  return {};
}

Result<void> checkImageOutput(const std::string& flag, const std::string& path) {
  if (const image::Status name = image::checkImageFileName(path); !name) {
    return Error{flag + ": " + name.error};
  }
  return checkOutputFolder(flag, path);
}

Result<void> checkFigureName(const std::string& flag, const std::string& path) {
  if (!render::vectorFormatOf(path)) {
    if (const image::Status name = image::checkImageFileName(path); !name) {
      return Error{flag + ": " + name.error.substr(0, name.error.rfind(" (")) +
                   " (it writes .png, .pdf and .svg figures)"};
    }
  }
  return {};
}

Result<void> checkFigureOutput(const std::string& flag, const std::string& path) {
  if (Result<void> name = checkFigureName(flag, path); !name) {
    return name;
  }
  return checkOutputFolder(flag, path);
}

Result<void> checkTexOutput(const std::string& flag, const std::string& path,
                            const std::string& extension) {
  if (std::filesystem::path(path).extension() != extension) {
    return Error{flag + ": " + path + ": the name must end in " + extension};
  }
  return checkOutputFolder(flag, path);
}

}  // namespace rotviz
