#include "rotviz/image/temporaries.hpp"

#include <sys/wait.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string_view>

namespace rotviz::image {
namespace {

struct Registry {
  std::mutex commit;  // held by a commit, and by removeTemporaries before `mutex`
  std::atomic<bool> stopping{false};
  std::mutex mutex;
  std::set<std::string> paths;
  std::set<pid_t> children;
  std::map<std::uint64_t, std::function<void()>> cleanups;
  std::uint64_t nextCleanup = 1;
  bool closed = false;  // removeTemporaries ran: the process is about to die
};

Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: threads may use it until the end
  return *r;
}

}  // namespace

Result<int> createTemporary(std::string& pattern) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (r.closed) {
    return Error{std::strerror(ECANCELED)};  // the run is being stopped
  }
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    return Error{std::strerror(errno)};
  }
  r.paths.insert(pattern);
  return fd;
}

void addTemporary(const std::string& path) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (!r.closed) {
    r.paths.insert(path);
  }
}

void addChild(pid_t child) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (!r.closed) {
    r.children.insert(child);
  }
}

void dropTemporary(const std::string& path) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.paths.erase(path);
}

void dropChild(pid_t child) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.children.erase(child);
}

std::uint64_t addCleanup(std::function<void()> cleanup) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const std::uint64_t id = r.nextCleanup++;
  r.cleanups.emplace(id, std::move(cleanup));
  return id;
}

void dropCleanup(std::uint64_t id) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.cleanups.erase(id);
}

bool beginCommit() {
  Registry& r = registry();
  r.commit.lock();
  bool closed = false;
  {
    const std::lock_guard<std::mutex> lock(r.mutex);
    closed = r.closed;
  }
  if (closed) {
    r.commit.unlock();
    return false;
  }
  return true;
}

void endCommit() {
  registry().commit.unlock();
}

void markStopping() {
  registry().stopping = true;
}

bool stopping() {
  return registry().stopping;
}

void removeTemporaries() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> committed(r.commit);
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.closed = true;
  for (const pid_t child : r.children) {
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
  }
  r.children.clear();
  for (const std::string& path : r.paths) {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  r.paths.clear();
  for (const auto& [id, cleanup] : r.cleanups) {
    cleanup();
  }
  r.cleanups.clear();
}

int removeLeftTemporaries(const std::vector<std::string>& paths, std::chrono::seconds age) {
  namespace fs = std::filesystem;
  // NAME.tmp-XXXXXX, NAME cut short to keep the whole within 255 bytes, as png.cpp makes it.
  constexpr std::size_t kMaxName = 255;
  constexpr std::string_view kSuffix = ".tmp-XXXXXX";
  static std::mutex mutex;
  static std::set<std::string> read;  // the folders already cleaned
  std::map<std::string, std::set<std::string>> byFolder;
  for (const std::string& path : paths) {
    const fs::path p(path);
    const std::string name = p.filename().string();
    byFolder[p.parent_path().empty() ? std::string(".") : p.parent_path().string()].insert(
        name.substr(0, std::min(name.size(), kMaxName - kSuffix.size())) + ".tmp-");
  }
  const auto oldest = fs::file_time_type::clock::now() - age;
  int removed = 0;
  const std::lock_guard<std::mutex> lock(mutex);
  for (const auto& [folder, prefixes] : byFolder) {
    std::error_code error;
    const std::string key = fs::weakly_canonical(fs::absolute(folder, error), error).string();
    if (!read.insert(key).second) {
      continue;
    }
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      const std::string name = it->path().filename().string();
      if (name.size() < kSuffix.size() + 1) {
        continue;
      }
      const std::string prefix = name.substr(0, name.size() - (kSuffix.size() - 5));
      std::error_code ignored;
      if (prefixes.contains(prefix) &&
          it->symlink_status(ignored).type() == fs::file_type::regular &&
          it->last_write_time(ignored) < oldest && fs::remove(it->path(), ignored)) {
        ++removed;
      }
    }
  }
  return removed;
}

}  // namespace rotviz::image
