// Checks on the files a run will write, made before any work is done, so that nothing is
// rendered for an output that cannot be written or that would overwrite an input. `flag` names
// the output in the message ("-o", "--manifest", a batch line).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "rotviz/base/result.hpp"
#include "rotviz/pipeline/unique_fd.hpp"

namespace rotviz {

// The folder of an output path must exist and be writable, and the path must not be a folder.
Result<void> checkOutputFolder(const std::string& flag, const std::string& path);

// Whether two paths name one file: the same device and inode when both exist, else the same
// path once made absolute and normal (symlinks of existing folders followed).
bool sameFile(const std::string& a, const std::string& b);

// Files by identity, each with what it is ("list.jsonl:3: scene"): found again under another
// name, through a symbolic or a hard link. An existing file is its device and inode; one not yet
// made, its normal absolute path (symbolic links of existing folders followed).
class FileSet {
 public:
  void add(const std::string& path, const std::string& what);
  // What the file `path` was added as; nullptr when it was not.
  [[nodiscard]] const std::string* find(const std::string& path) const;

 private:
  std::map<std::pair<std::uintmax_t, std::uintmax_t>, std::string> byInode_;
  std::map<std::string, std::string> byPath_;
};

// An output's folder inside `root`, opened from root one folder at a time without following a
// symbolic link (made where missing), and held open while its files are written: path() names
// the open folder itself (/proc/self/fd/N), so that a folder swapped for a symbolic link after
// the checks cannot redirect the write out of root. Move-only; closes the folder when it goes.
class HeldFolder {
 public:
  // `folder`: relative to root, without ".." (the caller checked); empty: root itself. Errors
  // name `flag` and the folder as root/folder.
  static Result<HeldFolder> open(const std::string& flag, const std::string& root,
                                 const std::string& folder);

  // The open folder as a path to write in, and the name the user knows it by.
  [[nodiscard]] std::string path() const;
  [[nodiscard]] const std::string& shownAs() const { return shown_; }
  // `message` with path() put back as shownAs(); an error with it put back wherever it names it.
  [[nodiscard]] std::string shown(std::string message) const;
  [[nodiscard]] Error shown(Error error) const;

 private:
  HeldFolder(UniqueFd fd, std::string shown) : fd_(std::move(fd)), shown_(std::move(shown)) {}
  UniqueFd fd_;
  std::string shown_;
};

// An output must not overwrite an input or another output: the error names both.
Result<void> checkNotSame(const std::string& outputFlag, const std::string& output,
                          const std::string& otherFlag, const std::string& other);

// The same as checkOutputFolder for an image: also its name must be of a format rotviz writes
// (image::checkImageFileName).
Result<void> checkImageOutput(const std::string& flag, const std::string& path);
// Whether a figure written to `output` is drawn through GL (a PNG), not GL-free (PDF, SVG, HTML,
// glTF).
bool drawsWithGl(const std::string& output);

// A figure's name must be a .png image's, a .pdf or .svg vector file's, or a .html page's or a
// .glb glTF file's.
// A frame of a sequence (`frame`) must be a .png, .pdf or .svg file's: a web page holds a whole
// motion, a glTF file a still.
Result<void> checkFigureName(const std::string& flag, const std::string& path, bool frame = false);
// checkOutputFolder for a figure: also its name must pass checkFigureName.
Result<void> checkFigureOutput(const std::string& flag, const std::string& path,
                               bool frame = false);
// checkOutputFolder for a TeX file: also its name must end in `extension` (".tikz").
Result<void> checkTexOutput(const std::string& flag, const std::string& path,
                            const std::string& extension);

}  // namespace rotviz
