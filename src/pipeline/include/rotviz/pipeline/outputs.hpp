// Checks on the files a run will write, made before any work is done, so that nothing is
// rendered for an output that cannot be written or that would overwrite an input. `flag` names
// the output in the message ("-o", "--manifest", a batch line).
#pragma once

#include <string>

#include "rotviz/core/result.hpp"

namespace rotviz {

// The folder of an output path must exist and be writable, and the path must not be a folder.
Result<void> checkOutputFolder(const std::string& flag, const std::string& path);

// Whether two paths name one file: the same device and inode when both exist, else the same
// path once made absolute and normal (symlinks of existing folders followed).
bool sameFile(const std::string& a, const std::string& b);

// An output must not overwrite an input or another output: the error names both.
Result<void> checkNotSame(const std::string& outputFlag, const std::string& output,
                          const std::string& otherFlag, const std::string& other);

// The same as checkOutputFolder for an image: also its name must be of a format rotviz writes
// (image::checkImageFileName).
Result<void> checkImageOutput(const std::string& flag, const std::string& path);
// A figure's name must be a .png image's, or a .pdf or .svg vector file's.
Result<void> checkFigureName(const std::string& flag, const std::string& path);
// checkOutputFolder for a figure: also its name must pass checkFigureName.
Result<void> checkFigureOutput(const std::string& flag, const std::string& path);
// checkOutputFolder for a TeX file: also its name must end in `extension` (".tikz").
Result<void> checkTexOutput(const std::string& flag, const std::string& path,
                            const std::string& extension);

}  // namespace rotviz
