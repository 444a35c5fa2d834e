// The child-process mesh import (see mesh_import.hpp): fork, run assimp there under a time and
// an address-space limit, read the mesh back through a pipe, and turn every way the child can
// end into a result.
#include "rotviz/scene/mesh_import.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define ROTVIZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROTVIZ_ASAN 1
#endif
#endif

namespace rotviz {
namespace {

constexpr char kMagic[8] = {'R', 'V', 'M', 'E', 'S', 'H', '1', '\n'};
constexpr char kErrorReply = 'E';
constexpr char kMeshReply = 'M';
// A message longer than this is not one the importer writes.
constexpr std::uint32_t kMaxReplyMessage = 1u << 16;
constexpr std::size_t kHeaderBytes = sizeof kMagic + 1 + 2 * sizeof(std::uint64_t);
constexpr std::size_t kBytesPerVertex = 6 * sizeof(float);

// Exit statuses of the child besides 0 (a reply was sent).
constexpr int kExitOutOfMemory = 3;
constexpr int kExitWriteFailed = 4;
constexpr int kExitOrphaned = 5;

std::string megabytes(std::uint64_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", value);
  return text;
}

// Reads a T from `reply` at `*offset`, advancing it; false when too few bytes are left.
template <typename T>
bool take(std::string_view reply, std::size_t* offset, T* value) {
  if (reply.size() - *offset < sizeof(T)) {
    return false;
  }
  std::memcpy(value, reply.data() + *offset, sizeof(T));
  *offset += sizeof(T);
  return true;
}

bool writeAll(int fd, const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t written = ::write(fd, bytes, size);
    if (written < 0) {
      if (errno == EINTR) {
        continue;
      }
      return false;
    }
    bytes += written;
    size -= static_cast<std::size_t>(written);
  }
  return true;
}

// The address space mapped now, from /proc/self/statm (pages); 0 if unknown.
std::uint64_t mappedBytes() {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (statm == nullptr) {
    return 0;
  }
  unsigned long long pages = 0;
  const int read = std::fscanf(statm, "%llu", &pages);
  std::fclose(statm);
  return read == 1 ? pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

void limitAddressSpace(std::uint64_t extraBytes) {
  if (!meshImportMemoryLimitApplies()) {
    return;
  }
  const std::uint64_t mapped = mappedBytes();
  if (mapped == 0) {
    return;
  }
  const rlimit limit{mapped + extraBytes, mapped + extraBytes};
  ::setrlimit(RLIMIT_AS, &limit);
}

// The child: quiet, limited, runs the import, sends the reply, and leaves with _exit so that
// nothing of the parent's (atexit handlers, static destructors, stdio buffers) runs twice.
[[noreturn]] void runChild(int replyFd, const std::function<MeshResult()>& import,
                           const std::string& name, const MeshLimits& limits, pid_t parent) {
  // Dies with the parent (a killed rotviz, or `timeout`, leaves no import running on), also
  // when the parent died before this was set; and keeps to the time limit on its own.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) {
    ::_exit(kExitOrphaned);
  }
  sigset_t none;  // the signals rotviz's threads block (its signal thread takes them)
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  const auto cpuSeconds = static_cast<rlim_t>(std::ceil(limits.maxImportSeconds));
  const rlimit cpu{cpuSeconds, cpuSeconds + 1};  // SIGXCPU, then SIGKILL a second later
  ::setrlimit(RLIMIT_CPU, &cpu);
  if (!limits.importOutput) {
    const int devNull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (devNull >= 0) {
      ::dup2(devNull, STDOUT_FILENO);
      ::dup2(devNull, STDERR_FILENO);
    }
  }
  limitAddressSpace(limits.maxImportMemoryBytes);
  std::set_new_handler([] { ::_exit(kExitOutOfMemory); });
  bool sent = false;
  try {
    const MeshResult result = import();
    sent = writeMeshReply(result, [replyFd](const void* data, std::size_t size) {
      return writeAll(replyFd, data, size);
    });
  } catch (const std::bad_alloc&) {
    ::_exit(kExitOutOfMemory);
  } catch (const std::exception& error) {
    sent = writeMeshReply(
        Error{name + ": the mesh importer failed: " + error.what()},
        [replyFd](const void* data, std::size_t size) { return writeAll(replyFd, data, size); });
  }
  ::_exit(sent ? 0 : kExitWriteFailed);
}

struct ChildEnd {
  std::string reply;
  bool timedOut = false;
  bool replyTooLarge = false;
  int readErrno = 0;
};

// Reads the child's reply until end of file, the deadline or the size cap.
ChildEnd readReply(int fd, const MeshLimits& limits) {
  ChildEnd end;
  const std::size_t cap = maxMeshReplyBytes(limits);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limits.maxImportSeconds));
  std::string chunk(1 << 16, '\0');
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      end.timedOut = true;
      return end;
    }
    pollfd poller{fd, POLLIN, 0};
    const int ready =
        ::poll(&poller, 1, static_cast<int>(std::min<std::int64_t>(left.count(), 1 << 30)));
    if (ready < 0 && errno != EINTR) {
      end.readErrno = errno;
      return end;
    }
    if (ready <= 0) {
      continue;
    }
    const ssize_t got = ::read(fd, chunk.data(), chunk.size());
    if (got < 0) {
      if (errno == EINTR || errno == EAGAIN) {
        continue;
      }
      end.readErrno = errno;
      return end;
    }
    if (got == 0) {
      return end;
    }
    if (end.reply.size() + static_cast<std::size_t>(got) > cap) {
      end.replyTooLarge = true;
      return end;
    }
    end.reply.append(chunk.data(), static_cast<std::size_t>(got));
  }
}

}  // namespace

bool meshImportMemoryLimitApplies() {
#ifdef ROTVIZ_ASAN
  return false;
#else
  return true;
#endif
}

std::size_t maxMeshReplyBytes(const MeshLimits& limits) {
  const std::size_t triangles = std::min<std::size_t>(limits.maxTriangles, SIZE_MAX / 64);
  return kHeaderBytes + triangles * (3 * kBytesPerVertex + 3 * sizeof(std::uint32_t)) +
         sizeof(std::uint32_t) + kMaxReplyMessage;
}

bool writeMeshReply(const MeshResult& result,
                    const std::function<bool(const void*, std::size_t)>& sink) {
  if (!sink(kMagic, sizeof kMagic)) {
    return false;
  }
  if (!result.ok()) {
    const std::string message = result.error().message();
    const auto length =
        static_cast<std::uint32_t>(std::min<std::size_t>(message.size(), kMaxReplyMessage));
    return sink(&kErrorReply, 1) && sink(&length, sizeof length) && sink(message.data(), length);
  }
  const MeshData& mesh = **result;
  const std::uint64_t vertices = mesh.positions.size();
  const std::uint64_t indices = mesh.indices.size();
  // Eigen::Vector3f is three packed floats, so a vector of them is one float array.
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
  return sink(&kMeshReply, 1) && sink(&vertices, sizeof vertices) &&
         sink(&indices, sizeof indices) &&
         sink(mesh.positions.data(), vertices * sizeof(Eigen::Vector3f)) &&
         sink(mesh.normals.data(), vertices * sizeof(Eigen::Vector3f)) &&
         sink(mesh.indices.data(), indices * sizeof(std::uint32_t));
}

std::string encodeMeshReply(const MeshResult& result) {
  std::string reply;
  writeMeshReply(result, [&reply](const void* data, std::size_t size) {
    reply.append(static_cast<const char*>(data), size);
    return true;
  });
  return reply;
}

MeshResult decodeMeshReply(std::string_view reply, const std::string& name,
                           const MeshLimits& limits) {
  const auto corrupt = [&name](const std::string& what) {
    return Error{name + ": the mesh importer's reply is corrupt: " + what};
  };
  if (reply.size() < sizeof kMagic + 1 || std::memcmp(reply.data(), kMagic, sizeof kMagic) != 0) {
    return corrupt("it does not start with the reply header");
  }
  std::size_t offset = sizeof kMagic;
  const char kind = reply[offset++];
  if (kind == kErrorReply) {
    std::uint32_t length = 0;
    if (!take(reply, &offset, &length) || length > kMaxReplyMessage ||
        reply.size() - offset != length) {
      return corrupt("the error message's length does not match");
    }
    return Error{std::string(reply.substr(offset))};
  }
  if (kind != kMeshReply) {
    return corrupt("unknown reply kind");
  }
  std::uint64_t vertices = 0;
  std::uint64_t indices = 0;
  if (!take(reply, &offset, &vertices) || !take(reply, &offset, &indices)) {
    return corrupt("the counts are missing");
  }
  const std::size_t left = reply.size() - offset;
  if (vertices > left / kBytesPerVertex || indices > left / sizeof(std::uint32_t) ||
      vertices * kBytesPerVertex + indices * sizeof(std::uint32_t) != left) {
    return corrupt("its size does not match its counts");
  }
  if (vertices == 0 || indices == 0 || indices % 3 != 0) {
    return corrupt("no vertices, or an index count that is not a positive multiple of 3");
  }
  if (indices / 3 > limits.maxTriangles) {
    return Error{name + ": has " + std::to_string(indices / 3) +
                 " triangles, more than the limit of " + std::to_string(limits.maxTriangles)};
  }
  auto mesh = std::make_shared<MeshData>();
  mesh->source = name;
  mesh->positions.resize(vertices);
  mesh->normals.resize(vertices);
  mesh->indices.resize(indices);
  std::memcpy(mesh->positions.front().data(), reply.data() + offset,
              vertices * sizeof(Eigen::Vector3f));
  offset += vertices * sizeof(Eigen::Vector3f);
  std::memcpy(mesh->normals.front().data(), reply.data() + offset,
              vertices * sizeof(Eigen::Vector3f));
  offset += vertices * sizeof(Eigen::Vector3f);
  std::memcpy(mesh->indices.data(), reply.data() + offset, indices * sizeof(std::uint32_t));
  for (std::size_t v = 0; v < vertices; ++v) {
    if (!mesh->positions[v].allFinite() || !mesh->normals[v].allFinite()) {
      return corrupt("vertex " + std::to_string(v) + " is not finite");
    }
  }
  for (const std::uint32_t index : mesh->indices) {
    if (index >= vertices) {
      return corrupt("an index refers to a missing vertex");
    }
  }
  mesh->keepBounds();
  return std::shared_ptr<const MeshData>(std::move(mesh));
}

MeshResult importInChildProcess(const std::function<MeshResult()>& import, const std::string& name,
                                const MeshLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    return Error{name + ": cannot start the mesh importer: " + std::strerror(errno)};
  }
  // Flush stdio first so that the child, which leaves with _exit, cannot lose or repeat it.
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    return Error{name + ": cannot start the mesh importer: " + std::strerror(error)};
  }
  if (child == 0) {
    ::close(fds[0]);
    runChild(fds[1], import, name, limits, parent);
  }
  ::close(fds[1]);
  ChildEnd end = readReply(fds[0], limits);
  ::close(fds[0]);
  if (end.timedOut || end.replyTooLarge || end.readErrno != 0) {
    ::kill(child, SIGKILL);
  }
  int status = 0;
  rusage usage{};
  while (::wait4(child, &status, 0, &usage) < 0) {
    if (errno != EINTR) {
      return Error{name + ": lost the mesh importer: " + std::strerror(errno)};
    }
  }
  // The child's own time limit (RLIMIT_CPU): SIGXCPU, or the SIGKILL that follows it.
  const double cpuUsed =
      static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
      1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  const bool cpuLimit =
      WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU ||
                              (WTERMSIG(status) == SIGKILL && cpuUsed >= limits.maxImportSeconds));
  if (end.timedOut || cpuLimit) {
    return Error{name + ": reading the mesh took longer than the limit of " +
                 seconds(limits.maxImportSeconds) + "; stopped"};
  }
  if (end.replyTooLarge) {
    return Error{name + ": the mesh importer's reply is larger than a mesh within the limits"};
  }
  if (end.readErrno != 0) {
    return Error{name + ": cannot read the mesh importer's reply: " + std::strerror(end.readErrno)};
  }
  if (WIFSIGNALED(status)) {
    return Error{name + ": the mesh importer (assimp) crashed on this file (" +
                 strsignal(WTERMSIG(status)) + "): it is malformed or uses a feature assimp " +
                 "cannot read"};
  }
  const int exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (exitStatus == kExitOutOfMemory) {
    return Error{name + ": reading the mesh needs more memory than the limit of " +
                 megabytes(limits.maxImportMemoryBytes)};
  }
  if (exitStatus != 0) {
    // A sanitizer's report ends the child with status 1 (ASan builds).
    return Error{name + ": the mesh importer (assimp) failed on this file (exit status " +
                 std::to_string(exitStatus) + "): it is malformed or uses a feature assimp " +
                 "cannot read"};
  }
  return decodeMeshReply(end.reply, name, limits);
}

}  // namespace rotviz
