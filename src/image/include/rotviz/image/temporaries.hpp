// The files and folders a run is writing, so that a run stopped by SIGTERM or SIGINT removes
// them before it dies (the CLI's signal thread calls removeTemporaries). After SIGKILL nothing
// runs: `rotviz animate` removes the stale temporaries of its own frames when it starts again
// (under its lock), and a still's writer those of its files (removeLeftTemporaries).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"

namespace rotviz::image {

// mkstemp on `pattern` (ending in XXXXXX, replaced by the name made), the file registered in
// the same step: the descriptor, or why none was made (the system's reason).
Result<int> createTemporary(std::string& pattern);
// Registers a file or folder that is not made by createTemporary (a folder of frames, a video
// that ffmpeg writes), and a child process to kill (SIGKILL) before the files are removed.
void addTemporary(const std::string& path);
void addChild(pid_t child);
// No longer to remove (renamed into place, removed, or the child reaped).
void dropTemporary(const std::string& path);
void dropChild(pid_t child);

// Something else to do then (after the files are removed): release a lock and remove its
// file. The id is for dropCleanup.
std::uint64_t addCleanup(std::function<void()> cleanup);
void dropCleanup(std::uint64_t id);

// A set of finished files is renamed into place inside a commit: removeTemporaries waits until
// it ends, so that a stop leaves the whole set or none of it. beginCommit is false (and holds
// nothing) when the run is being stopped: nothing more may land then.
[[nodiscard]] bool beginCommit();
void endCommit();

// The signal thread says so the moment a stop signal arrives; the CLI checks it before it exits,
// so that a run stopped while it wrote never ends with status 0.
void markStopping();
[[nodiscard]] bool stopping();

// Removes what a run killed while it wrote (SIGKILL) left beside `paths`: each PATH.tmp-XXXXXX
// (createTemporary's name for PATH, cut short as it cuts it) that is a regular file last written
// more than `age` ago, so that no live writer's temporary goes (they are written in one go). Each
// folder is read once a process. Returns how many were removed.
int removeLeftTemporaries(const std::vector<std::string>& paths,
                          std::chrono::seconds age = std::chrono::minutes(10));

// Kills the registered children, then removes every registered path (a folder with what it
// holds). A createTemporary that comes later fails (ECANCELED): the run is being stopped.
void removeTemporaries();

}  // namespace rotviz::image
