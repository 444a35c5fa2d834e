#include "rotviz/image/temporaries.hpp"

#include <sys/wait.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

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

int createTemporary(std::string& pattern) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (r.closed) {
    errno = ECANCELED;  // the run is being stopped
    return -1;
  }
  const int fd = ::mkstemp(pattern.data());
  if (fd >= 0) {
    r.paths.insert(pattern);
  }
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

}  // namespace rotviz::image
