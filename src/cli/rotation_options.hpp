// The rotation options shared by `solve`, `render` and `animate` (DESIGN.md): one form of
// --axis/--angle, --from/--to, --matrix, --quat, --euler, or repeated --rotation SPECs, plus
// --tol and --orthonormalize for matrices. Nothing given means the default example.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rotviz/scene/rotation_spec.hpp"

namespace rotviz::cli {

class RotationOptions {
 public:
  // Registers the flags on a subcommand; values are read back by resolve() after parsing.
  void addTo(CLI::App& app);

  struct Resolved {
    Composition composition;
    bool isDefaultExample = false;
    bool isComposition = false;  // given with --rotation
  };
  // `fallback` (a scene file's rotations) is used when no rotation flag was given; the default
  // example when neither is.
  Result<Resolved> resolve(const std::vector<RotationSpec>& fallback = {}) const;

 private:
  Result<std::vector<RotationSpec>> specs() const;

  struct Flag {
    const char* key;   // the spec key it fills
    const char* name;  // "--axis"
    std::string value;
    CLI::Option* option = nullptr;
  };
  std::vector<Flag> flags_;
  bool improper_ = false;
  CLI::Option* improperOption_ = nullptr;
  std::vector<std::string> rotations_;
  CLI::Option* rotationOption_ = nullptr;
  std::string tol_;
  CLI::Option* tolOption_ = nullptr;
  bool orthonormalize_ = false;
};

}  // namespace rotviz::cli
