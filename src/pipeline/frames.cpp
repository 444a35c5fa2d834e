#include "rotviz/pipeline/frames.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <string_view>

#include "rotviz/image/image.hpp"
#include "rotviz/image/temporaries.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz {
namespace {

// A whole number, all digits, no sign: what a frame index or count must be.
Result<long long> parseCount(const std::string& text, const std::string& what) {
  if (text.empty() || text.size() > 12 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    return Error{"expected " + what + " as a whole number, got " + rotviz::quoted(text)};
  }
  return std::stoll(text);
}

}  // namespace

Result<FramePattern> FramePattern::parse(const std::string& pattern, int frameCount) {
  FramePattern out;
  out.text_ = pattern;
  int placeholders = 0;
  std::string* part = &out.prefix_;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    if (c == '%') {
      if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        *part += '%';
        ++i;
        continue;
      }
      // %d or %0Nd
      std::size_t j = i + 1;
      std::string digits;
      while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') {
        digits += pattern[j++];
      }
      if (j >= pattern.size() || pattern[j] != 'd' || (!digits.empty() && digits[0] != '0')) {
        return Error{rotviz::quoted(pattern) +
                     ": a frame number is written %d, %04d (zero-padded) or ####; a literal % "
                     "is %%"};
      }
      if (digits.size() > 3) {
        return Error{rotviz::quoted(pattern) + ": the frame number's width is out of range"};
      }
      out.width_ = digits.empty() ? 0 : std::stoi(digits);
      ++placeholders;
      part = &out.suffix_;
      i = j;
    } else if (c == '#') {
      std::size_t j = i;
      while (j < pattern.size() && pattern[j] == '#') {
        ++j;
      }
      out.width_ = static_cast<int>(j - i);
      ++placeholders;
      part = &out.suffix_;
      i = j - 1;
    } else {
      *part += c;
    }
  }
  if (placeholders > 1) {
    return Error{rotviz::quoted(pattern) + ": more than one frame-number placeholder"};
  }
  if (out.width_ > 12) {
    return Error{rotviz::quoted(pattern) + ": the frame number's width is out of range"};
  }
  out.numbered_ = placeholders == 1;
  if (!out.numbered_ && frameCount > 1) {
    return Error{rotviz::quoted(pattern) + " has no frame number (%04d or ####), so all " +
                 std::to_string(frameCount) + " frames would overwrite one file"};
  }
  if (out.prefix_.empty() && out.suffix_.empty() && !out.numbered_) {
    return Error{"the output pattern is empty"};
  }
  return out;
}

std::string FramePattern::name(int index) const {
  if (!numbered_) {
    return prefix_;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%0*d", width_, index);
  return prefix_ + buffer + suffix_;
}

std::string FramePattern::ffmpegPattern() const {
  const auto escape = [](const std::string& text) {
    std::string out;
    for (const char c : text) {
      out += c == '%' ? std::string("%%") : std::string(1, c);
    }
    return out;
  };
  if (!numbered_) {
    return escape(prefix_);
  }
  return escape(prefix_) + "%0" + std::to_string(width_ == 0 ? 1 : width_) + "d" + escape(suffix_);
}

Result<Shard> parseShard(const std::string& shard, const char* (*environment)(const char*)) {
  if (shard.empty()) {
    return Shard{};
  }
  const std::size_t slash = shard.find('/');
  const std::string first = shard.substr(0, slash);
  if (slash == std::string::npos && first != "auto") {
    return withContext("--shard", Error{"expected I/N (every N-th from I), auto or auto/N, got " +
                                        rotviz::quoted(shard)});
  }
  std::optional<long long> given;  // N, when the flag says it
  if (slash != std::string::npos) {
    Result<long long> n = parseCount(shard.substr(slash + 1), "the shard count N");
    if (!n) {
      return withContext("--shard", n.error());
    }
    given = *n;
  }
  if (first != "auto") {
    Result<long long> i = parseCount(first, "the shard index I");
    if (!i) {
      return withContext("--shard", i.error());
    }
    if (*given < 1 || *i >= *given) {
      return withContext("--shard", Error{shard + " needs 0 <= I < N"});
    }
    return Shard{*i, *given};
  }
  // A Slurm job array's task (its index counted from the array's first, which need not be 0:
  // --array=1-8), or a Kubernetes Indexed Job's, which says no count.
  const char* slurm = environment("SLURM_ARRAY_TASK_ID");
  const char* kubernetes = environment("JOB_COMPLETION_INDEX");
  if (slurm == nullptr && kubernetes == nullptr) {
    return Error{"--shard " + shard +
                 ": neither SLURM_ARRAY_TASK_ID (a Slurm job array) nor JOB_COMPLETION_INDEX (a "
                 "Kubernetes Indexed Job) is set; give --shard I/N instead"};
  }
  const char* name = slurm != nullptr ? "SLURM_ARRAY_TASK_ID" : "JOB_COMPLETION_INDEX";
  Result<long long> id = parseCount(slurm != nullptr ? slurm : kubernetes, name);
  if (!id) {
    return withContext("--shard " + shard, id.error());
  }
  long long index = *id;
  std::optional<long long> count = given;
  if (slurm != nullptr) {
    if (const char* min = environment("SLURM_ARRAY_TASK_MIN"); min != nullptr) {
      Result<long long> m = parseCount(min, "SLURM_ARRAY_TASK_MIN");
      if (!m) {
        return withContext("--shard " + shard, m.error());
      }
      index -= *m;
    }
    const char* tasks = environment("SLURM_ARRAY_TASK_COUNT");
    if (tasks == nullptr && !given) {
      return Error{"--shard auto: SLURM_ARRAY_TASK_COUNT is not set; give --shard auto/N"};
    }
    if (tasks != nullptr) {
      Result<long long> n = parseCount(tasks, "SLURM_ARRAY_TASK_COUNT");
      if (!n) {
        return withContext("--shard " + shard, n.error());
      }
      if (given && *given != *n) {
        return Error{"--shard " + shard + ": the job array has " + std::to_string(*n) +
                     " tasks (SLURM_ARRAY_TASK_COUNT), not " + std::to_string(*given)};
      }
      count = *n;
    }
  } else if (!given) {
    return Error{
        "--shard auto: a Kubernetes Indexed Job says its index (JOB_COMPLETION_INDEX) "
        "but not how many there are; give --shard auto/N, N the Job's completions"};
  }
  if (*count < 1 || index < 0 || index >= *count) {
    return Error{"--shard " + shard + ": task " + std::to_string(index) + " of " +
                 std::to_string(*count) + " (from " + name +
                 ") is not a shard I/N with 0 <= I < N"};
  }
  return Shard{index, *count};
}

Result<FrameSelection> selectFrames(int total, const std::string& range, const std::string& shard,
                                    const char* (*environment)(const char*)) {
  FrameSelection out;
  long long begin = 0;
  long long end = total;
  if (!range.empty()) {
    const std::size_t colon = range.find(':');
    if (colon == std::string::npos) {
      return withContext("--range",
                         Error{"expected A:B (frames A to B-1), got " + rotviz::quoted(range)});
    }
    Result<long long> a = parseCount(range.substr(0, colon), "the first frame");
    Result<long long> b = parseCount(range.substr(colon + 1), "the end frame");
    if (!a || !b) {
      return withContext("--range", a ? b.error() : a.error());
    }
    if (*a >= *b || *b > total) {
      return withContext(
          "--range", Error{range + " is not within the sequence's frames 0:" +
                           std::to_string(total) + " (A < B <= " + std::to_string(total) + ")"});
    }
    begin = *a;
    end = *b;
    out.whole = begin == 0 && end == total;
  }
  ROTVIZ_TRY_ASSIGN(const Shard part, parseShard(shard, environment));
  const long long index = part.index;
  const long long count = part.count;
  out.whole = out.whole && count == 1;
  // Shards count from frame 0 of the sequence, not of the range, so that a frame's shard does
  // not depend on the range.
  for (long long k = begin; k < end; ++k) {
    if (k % count == index) {
      out.frames.push_back(static_cast<int>(k));
    }
  }
  if (out.frames.empty()) {
    return Error{"--shard " + shard + (range.empty() ? "" : " --range " + range) +
                 ": selects no frame of the sequence's " + std::to_string(total)};
  }
  out.begin = static_cast<int>(begin);
  out.end = static_cast<int>(end);
  out.shardIndex = static_cast<int>(index);
  out.shardCount = static_cast<int>(count);
  return out;
}

namespace {

// Byte offsets of the lock file: frames at their index; a shard I/N's own byte beyond them.
constexpr off_t kShardBytes = off_t{1} << 40;

bool lockBytes(int fd, short type, off_t start, off_t length) {
  struct flock range {};
  range.l_type = type;
  range.l_whence = SEEK_SET;
  range.l_start = start;
  range.l_len = length;
  return ::fcntl(fd, F_OFD_SETLK, &range) == 0;
}

std::string folderOf(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

}  // namespace

Result<PatternLock> PatternLock::take(const FramePattern& pattern,
                                      const FrameSelection& selection) {
  const std::filesystem::path folder = std::filesystem::path(pattern.name(0)).parent_path();
  const std::string name = std::filesystem::path(pattern.text()).filename().string();
  constexpr std::size_t kRoom = 255 - std::string_view(". .rotviz-lock").size() + 1;
  const std::string path =
      (folder / ("." + name.substr(0, std::min(name.size(), kRoom)) + ".rotviz-lock")).string();
  if (const Result<void> made = image::makeFolderOf(path); !made) {
    return withContext("-o", made.error());
  }
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) {
      return withContext("-o", Error{pattern.text() + ": cannot make the lock file " + path + ": " +
                                     std::strerror(errno)});
    }
    const off_t begin = selection.begin;
    const off_t length = selection.end - selection.begin;
    const bool sharded = selection.shardCount > 1;
    // A whole run or a range holds its frames alone; a shard shares them with the other shards
    // of its count and holds its own byte alone.
    const bool locked =
        lockBytes(fd, sharded ? F_RDLCK : F_WRLCK, begin, length) &&
        (!sharded || lockBytes(fd, F_WRLCK,
                               kShardBytes + off_t{selection.shardCount} * (off_t{1} << 20) +
                                   selection.shardIndex,
                               1));
    if (!locked) {
      const int error = errno;
      ::close(fd);
      if (error == EAGAIN || error == EACCES) {
        return withContext(
            "-o", Error{pattern.text() + ": another rotviz animate is writing these frames now (" +
                        path + " is locked); wait for it to finish, or give another pattern"});
      }
      return withContext(
          "-o", Error{pattern.text() + ": cannot lock " + path + ": " + std::strerror(error)});
    }
    // The last holder of the file before us may have removed it meanwhile: then lock anew.
    struct stat held {};
    struct stat named {};
    if (::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      return PatternLock(fd, path);
    }
    ::close(fd);
  }
  return withContext("-o", Error{pattern.text() + ": cannot hold the lock file " + path});
}

namespace {

// The last run holding the file removes it: no other holds any byte of it.
void release(int fd, const std::string& path) {
  if (lockBytes(fd, F_WRLCK, 0, 0)) {
    ::unlink(path.c_str());
  }
  ::close(fd);
}

}  // namespace

PatternLock::PatternLock(int fd, std::string path)
    : fd_(fd),
      path_(std::move(path)),
      cleanup_(image::addCleanup([fd, p = path_] { release(fd, p); })) {}

PatternLock::PatternLock(PatternLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      cleanup_(std::exchange(other.cleanup_, 0)) {}

PatternLock::~PatternLock() {
  if (fd_ < 0) {
    return;
  }
  image::dropCleanup(cleanup_);
  release(fd_, path_);
}

int removeStaleTemporaries(const FramePattern& pattern, const FrameSelection& selection) {
  std::set<std::string> ours;
  for (const int k : selection.frames) {
    const std::string name = std::filesystem::path(pattern.name(k)).filename().string();
    ours.insert(name);
    ours.insert(name + "_tex");  // a PDF frame's LaTeX labels (--latex)
  }
  constexpr std::string_view kTemporary = ".tmp-";
  constexpr std::size_t kSuffix = 6;  // mkstemp's XXXXXX
  int removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folderOf(pattern.name(0)), error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= kTemporary.size() + kSuffix) {
      continue;
    }
    const std::size_t at = name.size() - kSuffix - kTemporary.size();
    if (name.compare(at, kTemporary.size(), kTemporary) == 0 && ours.contains(name.substr(0, at)) &&
        entry.is_regular_file(error)) {
      removed += std::filesystem::remove(entry.path(), error) ? 1 : 0;
    }
  }
  return removed;
}

}  // namespace rotviz
