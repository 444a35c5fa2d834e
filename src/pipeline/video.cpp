#include "rotviz/pipeline/video.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "rotviz/image/temporaries.hpp"
#include "rotviz/scene/values.hpp"

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX, for posix_spawn

namespace rotviz {

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string list = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t colon = std::min(list.find(':', start), list.size());
    const std::string folder = list.substr(start, colon - start);
    std::string candidate = (folder.empty() ? "." : folder) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = colon + 1;
  }
  return {};
}

Result<VideoFormat> videoFormat(const std::string& file) {
  const std::string ext = std::filesystem::path(file).extension().string();
  // yuv420p (what ordinary players open) needs even sides: pad by one pixel when odd.
  const std::string even = "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  if (ext == ".mp4") {
    return VideoFormat{"mp4",
                       {"-vf", even, "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18",
                        "-movflags", "+faststart"}};
  }
  if (ext == ".webm") {
    return VideoFormat{
        "webm",
        {"-vf", even, "-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-b:v", "0", "-crf", "30"}};
  }
  if (ext == ".gif") {
    return VideoFormat{"gif", {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"}};
  }
  return withContext("--video", Error{file + ": expected a .mp4, .webm or .gif file"});
}

Result<void> assembleVideo(const std::string& ffmpeg, const FramePattern& pattern, double fps,
                           const std::string& file) {
  ROTVIZ_TRY_ASSIGN(VideoFormat format, videoFormat(file));
  // Beside the video, its name cut short where it would pass the 255-byte limit of a name.
  const std::filesystem::path target = file;
  const std::string suffix = ".tmp-" + std::to_string(::getpid());
  const std::string name = target.filename().string();
  const std::string temporary =
      (target.parent_path() / (name.substr(0, std::min(name.size(), 255 - suffix.size())) + suffix))
          .string();
  char fpsText[32];
  std::snprintf(fpsText, sizeof fpsText, "%.17g", fps);
  std::vector<std::string> args = {
      ffmpeg,       "-hide_banner", "-loglevel",     "error", "-nostdin", "-y",
      "-framerate", fpsText,        "-start_number", "0",     "-i",       pattern.ffmpegPattern()};
  args.insert(args.end(), format.codec.begin(), format.codec.end());
  args.insert(args.end(), {"-f", format.muxer, temporary});
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  // ffmpeg's messages come through a pipe: at -loglevel error any message is an error (a full
  // disk is reported, yet ffmpeg may exit 0 and leave a broken file).
  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0) {
    return withContext("--video", Error{"cannot run " + ffmpeg + ": " + std::strerror(errno)});
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDERR_FILENO);
  // ffmpeg gets the signals rotviz's threads block (its signal thread takes them).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  image::addTemporary(temporary);
  pid_t pid = 0;
  const int spawned =
      posix_spawn(&pid, ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(pipeFds[1]);
  if (spawned != 0) {
    ::close(pipeFds[0]);
    image::dropTemporary(temporary);
    return withContext("--video", Error{"cannot run " + ffmpeg});
  }
  image::addChild(pid);
  std::string said;
  char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(pipeFds[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) {
      continue;
    }
    if (got <= 0) {
      break;
    }
    if (said.size() < 65536) {
      said.append(buffer, static_cast<std::size_t>(got));
    }
  }
  ::close(pipeFds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  image::dropChild(pid);
  std::error_code sized;
  const bool written = std::filesystem::file_size(temporary, sized) > 0 && !sized;
  const bool exited = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!exited || !said.empty() || !written) {
    std::filesystem::remove(temporary, sized);
    image::dropTemporary(temporary);
    const std::string first = said.substr(0, said.find('\n'));
    const std::string why =
        !first.empty() ? "ffmpeg: " + std::string(leadingCharacters(first, 200))
        : !exited
            ? "ffmpeg failed (" +
                  (WIFSIGNALED(status) ? std::string(strsignal(WTERMSIG(status)))
                                       : "exit status " + std::to_string(WEXITSTATUS(status))) +
                  ")"
            : "ffmpeg wrote no video";
    return withContext("--video", Error{file + ": " + why + "; no video was written"});
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, sized);
  }
  image::dropTemporary(temporary);
  if (error) {
    return withContext(
        "--video",
        Error{file + ": cannot rename the finished file into place: " + error.message()});
  }
  return {};
}

}  // namespace rotviz
