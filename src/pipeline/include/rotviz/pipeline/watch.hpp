// Files watched for changes, for `rotviz render --watch`: inotify on the folders that hold them,
// filtered by name, so that an editor that saves by writing a new file and renaming it over the
// old one is seen as well as one that writes in place.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/pipeline/unique_fd.hpp"

namespace rotviz {

class FileWatch {
 public:
  static Result<FileWatch> create();

  // Watches exactly these files from now on (what was watched before is dropped). A file need
  // not exist: its folder must.
  Result<void> watch(const std::vector<std::string>& files);
  // Waits until a watched file is written, created, moved in or removed, and then until
  // `settleMs` pass with no more of that (an editor saves in steps). The path of the first file
  // that changed, as given to watch; nullopt when `timeoutMs` (negative: none) passed first.
  std::optional<std::string> wait(int timeoutMs, int settleMs = 100);

 private:
  explicit FileWatch(int fd);
  UniqueFd fd_;
  std::map<int, std::string> folders_;  // watch descriptor → folder
  // (folder, file name) → the path as given
  std::map<std::pair<std::string, std::string>, std::string> files_;
};

// The files a resolved scene was made from: the scene file, the body's mesh and each mesh
// object's file, its panels' too; each once.
std::vector<std::string> sceneInputs(const ResolvedScene& in);

}  // namespace rotviz
