#include "frame_names.hpp"

#include <cstdio>

#include "rotviz/scene/values.hpp"

namespace rotviz::cli {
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

Result<FrameSelection> selectFrames(int total, const std::string& range, const std::string& shard,
                                    const char* (*environment)(const char*)) {
  FrameSelection out;
  long long begin = 0;
  long long end = total;
  if (!range.empty()) {
    const std::size_t colon = range.find(':');
    if (colon == std::string::npos) {
      return Error{"--range: expected A:B (frames A to B-1), got " + rotviz::quoted(range)};
    }
    Result<long long> a = parseCount(range.substr(0, colon), "the first frame");
    Result<long long> b = parseCount(range.substr(colon + 1), "the end frame");
    if (!a || !b) {
      return Error{"--range: " + (a ? b.error() : a.error()).message};
    }
    if (*a >= *b || *b > total) {
      return Error{"--range: " + range + " is not within the sequence's frames 0:" +
                   std::to_string(total) + " (A < B <= " + std::to_string(total) + ")"};
    }
    begin = *a;
    end = *b;
    out.whole = begin == 0 && end == total;
  }
  long long index = 0;
  long long count = 1;
  if (shard == "auto") {
    const char* id = environment("SLURM_ARRAY_TASK_ID");
    const char* tasks = environment("SLURM_ARRAY_TASK_COUNT");
    if (id == nullptr || tasks == nullptr) {
      return Error{std::string("--shard auto: ") +
                   (id == nullptr ? "SLURM_ARRAY_TASK_ID" : "SLURM_ARRAY_TASK_COUNT") +
                   " is not set (not inside a Slurm job array); give --shard I/N instead"};
    }
    Result<long long> i = parseCount(id, "SLURM_ARRAY_TASK_ID");
    Result<long long> n = parseCount(tasks, "SLURM_ARRAY_TASK_COUNT");
    if (!i || !n) {
      return Error{"--shard auto: " + (i ? n.error() : i.error()).message};
    }
    // Array indices need not start at 0 (--array=1-8): count from the array's first index.
    long long first = 0;
    if (const char* min = environment("SLURM_ARRAY_TASK_MIN"); min != nullptr) {
      Result<long long> m = parseCount(min, "SLURM_ARRAY_TASK_MIN");
      if (!m) {
        return Error{"--shard auto: " + m.error().message};
      }
      first = *m;
    }
    index = *i - first;
    count = *n;
    if (count < 1 || index < 0 || index >= count) {
      return Error{"--shard auto: task " + std::string(id) + " of " + tasks +
                   " (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT) is not a shard I/N with "
                   "0 <= I < N"};
    }
  } else if (!shard.empty()) {
    const std::size_t slash = shard.find('/');
    if (slash == std::string::npos) {
      return Error{"--shard: expected I/N (every N-th frame from I) or auto, got " +
                   rotviz::quoted(shard)};
    }
    Result<long long> i = parseCount(shard.substr(0, slash), "the shard index I");
    Result<long long> n = parseCount(shard.substr(slash + 1), "the shard count N");
    if (!i || !n) {
      return Error{"--shard: " + (i ? n.error() : i.error()).message};
    }
    if (*n < 1 || *i >= *n) {
      return Error{"--shard: " + shard + " needs 0 <= I < N"};
    }
    index = *i;
    count = *n;
  }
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
  return out;
}

}  // namespace rotviz::cli
