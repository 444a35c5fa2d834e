#include "rotviz/pipeline/watch.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <utility>

namespace rotviz {
namespace {

constexpr std::uint32_t kChanges =
    IN_CLOSE_WRITE | IN_MODIFY | IN_CREATE | IN_MOVED_TO | IN_DELETE | IN_MOVED_FROM | IN_ATTRIB;

}  // namespace

FileWatch::FileWatch(int fd) : fd_(fd) {}

Result<FileWatch> FileWatch::create() {
  const int fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) {
    return Error{std::string("--watch: cannot watch files (inotify: ") + std::strerror(errno) +
                 ")"};
  }
  return FileWatch(fd);
}

Result<void> FileWatch::watch(const std::vector<std::string>& files) {
  for (const auto& [descriptor, folder] : folders_) {
    ::inotify_rm_watch(fd_.get(), descriptor);
  }
  folders_.clear();
  files_.clear();
  std::map<std::string, int> byFolder;
  for (const std::string& file : files) {
    const std::filesystem::path path = std::filesystem::absolute(file).lexically_normal();
    const std::string folder = path.parent_path().string();
    if (byFolder.count(folder) == 0) {
      const int descriptor = ::inotify_add_watch(fd_.get(), folder.c_str(), kChanges);
      if (descriptor < 0) {
        return withContext("--watch", Error{"cannot watch " + file + " (" + folder + ": " +
                                            std::strerror(errno) + ")"});
      }
      byFolder[folder] = descriptor;
      folders_[descriptor] = folder;
    }
    files_.emplace(std::pair{folder, path.filename().string()}, file);
  }
  return {};
}

std::optional<std::string> FileWatch::wait(int timeoutMs, int settleMs) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::optional<std::string> changed;
  Clock::time_point last{};
  alignas(inotify_event) char buffer[16384];
  for (;;) {
    int wait = -1;
    const auto now = Clock::now();
    if (changed) {
      wait = static_cast<int>(std::max<long long>(
          0, settleMs - std::chrono::duration_cast<std::chrono::milliseconds>(now - last).count()));
    } else if (timeoutMs >= 0) {
      wait = static_cast<int>(std::max<long long>(
          0,
          timeoutMs - std::chrono::duration_cast<std::chrono::milliseconds>(now - start).count()));
    }
    pollfd p{fd_.get(), POLLIN, 0};
    const int ready = ::poll(&p, 1, wait);
    if (ready < 0 && errno == EINTR) {
      continue;
    }
    if (ready <= 0) {
      return changed;  // settled, or timed out with nothing
    }
    for (;;) {
      const ssize_t n = ::read(fd_.get(), buffer, sizeof buffer);
      if (n <= 0) {
        break;
      }
      for (ssize_t at = 0; at < n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
        at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        const auto folder = folders_.find(event->wd);
        if (folder == folders_.end() || event->len == 0) {
          continue;
        }
        const auto file = files_.find(std::pair{folder->second, std::string(event->name)});
        if (file != files_.end()) {
          if (!changed) {
            changed = file->second;
          }
          last = Clock::now();
        }
      }
    }
  }
}

std::vector<std::string> sceneInputs(const ResolvedScene& in) {
  std::set<std::string> seen;
  std::vector<std::string> out;
  const auto add = [&](const std::string& path) {
    if (!path.empty() && seen.insert(path).second) {
      out.push_back(path);
    }
  };
  const auto addScene = [&](const ResolvedScene& scene, const auto& self) -> void {
    if (scene.scene) {
      add(scene.scene->name);
      for (const SceneObject& object : scene.scene->objects) {
        if (const auto* mesh = std::get_if<SceneObject::Mesh>(&object.shape); mesh && mesh->data) {
          add(mesh->data->source);
        }
      }
    }
    if (scene.figure.mesh) {
      add(scene.figure.mesh->source);
    }
    for (const ResolvedScene& panel : scene.panels) {
      self(panel, self);
    }
  };
  addScene(in, addScene);
  return out;
}

}  // namespace rotviz
