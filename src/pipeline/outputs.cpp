#include "rotviz/pipeline/outputs.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "rotviz/image/image.hpp"
#include "rotviz/render/vector.hpp"
#include "rotviz/render/web.hpp"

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
    return withContext(flag, Error{path + ": " + folder.string() +
                                   " is not a folder, so the file cannot be made in it"});
  }
  if (std::filesystem::is_directory(path, error)) {
    return withContext(flag, Error{path + " is a folder, not a file name"});
  }
  // Found before anything renders (a batch rendered every figure, then failed each).
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    return withContext(flag, Error{path + ": the folder " + folder.string() +
                                   " is not writable: " + std::strerror(errno)});
  }
  return {};
}

Result<HeldFolder> HeldFolder::open(const std::string& flag, const std::string& root,
                                    const std::string& folder) {
  const std::filesystem::path shown =
      folder.empty() ? std::filesystem::path(root) : std::filesystem::path(root) / folder;
  // The root as given (a symbolic link there is the user's own choice), then each folder below
  // it without following one.
  UniqueFd fd(::open(root.empty() ? "." : root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!fd.valid()) {
    return withContext(flag, Error{root + ": cannot open the folder: " + std::strerror(errno)});
  }
  std::filesystem::path walked = root;
  for (const std::filesystem::path& part : std::filesystem::path(folder)) {
    const std::string name = part.string();
    if (name.empty() || name == ".") {
      continue;
    }
    walked /= part;
    if (name == "..") {
      return withContext(flag, Error{shown.string() + " goes up with \"..\""});
    }
    int next = ::openat(fd.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0 && errno == ENOENT) {
      if (::mkdirat(fd.get(), name.c_str(), 0777) != 0 && errno != EEXIST) {
        const std::string reason = std::strerror(errno);
        return Error{flag + ": cannot make the folder " + walked.string() + ": " + reason};
      }
      next = ::openat(fd.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    }
    if (next < 0) {
      const int why = errno;
      if (why == ELOOP || why == ENOTDIR) {
        return withContext(
            flag, Error{walked.string() +
                        " is not a folder (a symbolic link, or a file) now: outputs stay inside " +
                        root + " (--allow-outside lets a list write anywhere)"});
      }
      return Error{flag + ": cannot open the folder " + walked.string() + ": " +
                   std::strerror(why)};
    }
    fd.reset(next);
  }
  // The write goes through /proc/self/fd/N: where /proc is not mounted (a chroot, a bare
  // container) that is a path like any other, and the outputs would land under it.
  HeldFolder held(std::move(fd), shown.string());
  struct stat opened {};
  struct stat named {};
  if (::fstat(held.fd_.get(), &opened) != 0 || ::stat(held.path().c_str(), &named) != 0 ||
      opened.st_dev != named.st_dev || opened.st_ino != named.st_ino) {
    return Error{flag + ": cannot write inside " + shown.string() +
                 " through the folder opened for it: /proc is not mounted (mount it, or "
                 "--allow-outside writes by the folder's name)"};
  }
  return held;
}

std::string HeldFolder::path() const {
  return "/proc/self/fd/" + std::to_string(fd_.get());
}

std::string HeldFolder::shown(std::string message) const {
  const std::string held = path();
  std::size_t at = message.find(held);
  while (at != std::string::npos) {
    // Only the whole name: /proc/self/fd/5 in /proc/self/fd/57 is another folder.
    const std::size_t end = at + held.size();
    if (end < message.size() && std::isdigit(static_cast<unsigned char>(message[end])) != 0) {
      at = message.find(held, end);
      continue;
    }
    message.replace(at, held.size(), shown_);
    at = message.find(held, at + shown_.size());
  }
  return message;
}

Error HeldFolder::shown(Error error) const {
  for (std::string& part : error.where) {
    part = shown(std::move(part));
  }
  error.file = shown(std::move(error.file));
  error.what = shown(std::move(error.what));
  return error;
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
    return withContext(outputFlag, Error{output + " is the file of " + otherFlag + " (" + other +
                                         "): it would be overwritten; give another name"});
  }
  return {};
}

Result<void> checkImageOutput(const std::string& flag, const std::string& path) {
  if (const Result<void> name = image::checkImageFileName(path); !name) {
    return withContext(flag, name.error());
  }
  return checkOutputFolder(flag, path);
}

Result<void> checkFigureName(const std::string& flag, const std::string& path, bool frame) {
  if (frame && render::webFormatOf(path)) {
    return withContext(
        flag, Error{path +
                    ": animate writes PNG, PDF or SVG frames; a web page holds the whole motion on "
                    "its slider (rotviz render -o fig.html)"});
  }
  if (!render::vectorFormatOf(path) && !render::webFormatOf(path)) {
    if (const Result<void> name = image::checkImageFileName(path); !name) {
      // Its note of what a PNG file is named said of what this command writes.
      Error error = name.error();
      error.what = error.what.substr(0, error.what.rfind(" (")) +
                   (frame ? " (it writes .png, .pdf and .svg frames)"
                          : " (it writes .png, .pdf, .svg, .html and .glb figures)");
      return withContext(flag, error);
    }
  }
  return {};
}

Result<void> checkFigureOutput(const std::string& flag, const std::string& path, bool frame) {
  if (Result<void> name = checkFigureName(flag, path, frame); !name) {
    return name;
  }
  return checkOutputFolder(flag, path);
}

Result<void> checkTexOutput(const std::string& flag, const std::string& path,
                            const std::string& extension) {
  if (std::filesystem::path(path).extension() != extension) {
    return withContext(flag, Error{path + ": the name must end in " + extension});
  }
  return checkOutputFolder(flag, path);
}

}  // namespace rotviz
